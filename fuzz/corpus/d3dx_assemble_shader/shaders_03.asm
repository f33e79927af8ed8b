ps_2_0
dcl t0.xy
dcl t1.xyz
dcl_2d s0
def c1, 0.15, 0.15, 0.2, 0
texld r0, t0, s0
nrm r1.xyz, t1
dp3_sat r2.x, r1, c0    // N . L
mad r0.rgb, r0, r2.x, c1
mov oC0, r0
