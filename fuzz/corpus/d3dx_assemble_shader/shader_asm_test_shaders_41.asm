ps_3_0
dcl_texcoord0 v0.xy
dcl_texcoord1_centroid v1
dcl_color0 v2
dcl_color1_pp v3
dcl vPos.xy
dcl vFace
dcl_2d s0
dcl_cube s15
defi i0, 4, 0, 1, 0
texld r0, v0, s0
texldl r1, v1, s15
mov r2, vPos.xy
if_lt vFace, c0.x
mov r2, -r2
endif
mov r3, c0
loop aL, i0
add r3, r3, v[aL]
endloop
mov oC0, r0
mov oC3, r3
mov oDepth, r1.z
