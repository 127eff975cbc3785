Motors_dynamic:add_motor(0, 1)
