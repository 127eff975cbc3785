{{ banner }}
//! The baked-in constants of `{{ crate_name }}`: every exact quantity of the design
//! rounded to the nearest f64 (round-trip literals), every zero-order-hold matrix
//! from nalgebra's f64 matrix exponential of the exact realisation. Each names its
//! source: the model file and the FNV-1a hash of its text, the operating condition
//! and the equation of the dissertation.
{%- for (doc, code) in codes %}

{% for line in doc -%}
/// {{ line }}
{% endfor -%}
{{ code }}
{%- endfor %}
