vs_1_1
dcl_position v0
dcl_blendindices v1
mov a0.x, v1.x
mov r0, c[a0.x]
add r1, r0, c[a0.x + 12]
m4x4 oPos, v0, c[a0.x + 20]
