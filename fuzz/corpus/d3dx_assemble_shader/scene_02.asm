ps_2_0
dcl v0
dcl t2.x
mov_sat r2.x, t2.x
mov r0, v0
lrp r0.rgb, r2.x, v0, c0
mov oC0, r0
