vs_3_0
dcl_position v0
dcl_position o0
mov_sat r0, v0
add r1, r0_abs, -r0_abs
mul r1, r1, -v0
mov o0, r1
