ps_2_0
dcl v0
dcl t0.xy
dcl t1.xy
dcl t2.x
dcl_2d s0
dcl_2d s1
texld r0, t0, s0
texld r1, t1, s1
mul r0, r0, v0
mul r0, r0, r1
mov_sat r2.x, t2.x
lrp r0.rgb, r2.x, r0, c0
mov oC0, r0
