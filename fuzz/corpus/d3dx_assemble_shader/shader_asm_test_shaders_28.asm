ps_1_1
def c0, 0.5, 0.25, -0.125, 1.0
tex t0
tex t1
mul r0, t0, v0
add r1, r0, t1_bias
mad r0.rgb, t0_bx2, v1, -c0
+mov r0.a, 1-t1
lrp r1, c0.a, r0, r1
cnd r0, r0.a, r1, v0
dp3_sat r1, t0_bx2, v0_bx2
sub_x2 r0, r1, -t1_bias
mov_d2 r0, r1
mov r0, r1_x2
nop
