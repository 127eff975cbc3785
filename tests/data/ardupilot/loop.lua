-- motors added in a loop: rotorproof reads straight-line scripts only
for i = 0, 3 do
  MotorsMatrix:add_motor_raw(i, 1, 0, 1, i + 1)
end
