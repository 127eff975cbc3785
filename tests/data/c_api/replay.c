/* Replays a list of operations on one generated controller through its C API and prints
 * what the Rust crate's own API would return, for tests/c_api.rs to compare bit for bit.
 * Compiled as C11 and as C++17 with CTRL (e.g. quad_x_mrac), CTRL_UP (QUAD_X_MRAC) and
 * HEADER ("quad_x_mrac.h") defined on the command line.
 *
 * stdin, one operation a line: `init`, `reset`, or `step X1 … XN R1 … RM` with each value
 * the 16 hex digits of an IEEE-754 double. stdout, one line per step: the returned flag,
 * the command's OUT values as hex bits, the fault flag and the fault count; then one line
 * `guards A B C D E` of what the API returns for null pointers and an uninitialised state. */
#include <inttypes.h>
#include <stdio.h>
#include <string.h>
#include HEADER

#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)
#define F(name) CAT(CTRL, CAT(_, name))
#define D(name) CAT(CTRL_UP, CAT(_, name))

static double from_bits(uint64_t b) {
    double d;
    memcpy(&d, &b, sizeof d);
    return d;
}

static uint64_t to_bits(double d) {
    uint64_t b;
    memcpy(&b, &d, sizeof b);
    return b;
}

static int read_values(double *v, int n) {
    for (int i = 0; i < n; i++) {
        uint64_t b;
        if (scanf("%" SCNx64, &b) != 1) {
            return 0;
        }
        v[i] = from_bits(b);
    }
    return 1;
}

static F(state) ctrl;
static F(state) never_initialised;

int main(void) {
    F(input) in;
    F(output) out;
    char op[8];
    memset(&in, 0, sizeof in);
    memset(&out, 0, sizeof out);
    while (scanf("%7s", op) == 1) {
        if (strcmp(op, "init") == 0) {
            F(init)(&ctrl);
        } else if (strcmp(op, "reset") == 0) {
            F(reset)(&ctrl);
        } else if (strcmp(op, "step") == 0) {
            if (!read_values(in.x, D(N)) || !read_values(in.r, D(M))) {
                fprintf(stderr, "replay: a step has too few values\n");
                return 2;
            }
            bool ok = F(step)(&ctrl, &in, &out);
            printf("%d", ok ? 1 : 0);
            for (int i = 0; i < D(OUT); i++) {
                printf(" %016" PRIx64, to_bits(out.u[i]));
            }
            printf(" %d %" PRIu32 "\n", F(fault)(&ctrl) ? 1 : 0, F(fault_count)(&ctrl));
        } else {
            fprintf(stderr, "replay: unknown operation %s\n", op);
            return 2;
        }
    }
    F(init)(NULL);
    F(reset)(NULL);
    printf("guards %d %d %d %d %" PRIu32 "\n", F(step)(NULL, &in, &out) ? 1 : 0,
           F(step)(&ctrl, NULL, &out) ? 1 : 0, F(step)(&never_initialised, &in, &out) ? 1 : 0,
           F(fault)(&never_initialised) ? 1 : 0, F(fault_count)(NULL));
    return 0;
}
