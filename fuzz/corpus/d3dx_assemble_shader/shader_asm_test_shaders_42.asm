ps_3_0
dcl_texcoord v0
dcl_2d s0
texldp r0, v0, s0
texldb r1, v0, s0
texkill v0
sincos r2.xy, v0.x
sincos r3.x, v0.y
dsx_pp r4, v0
setp_ne p0.xyz, r0, c2
(!p0.x) texld r5, v0, s0
breakp p0.x
mov_sat oC0, r5
