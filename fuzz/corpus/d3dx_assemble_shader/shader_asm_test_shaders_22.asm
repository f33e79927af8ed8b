vs_2_0
dcl_position v0
dcl_normal v1
mova a0, v0
mova a0.yw, v1
mov r0, c4[a0.y]
add r0, r0, c[a0.w + 2]
pow r1.x, r0.x, r0.y
crs r2.xyz, v1, r0
sgn r3, r0, r4, r5
abs r4, -r0
nrm r5.xyz, v1
sincos r6.xy, r0.x, c10, c11
lrp r7, r0, r1, r2
mov oPos, v0
