ps_1_1
mov r0, v0          // the interpolated diffuse colour
