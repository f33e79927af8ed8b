vs_3_0
dcl_position v0
dcl_texcoord0 v1
dcl_2d s0
dcl_cube s1
dcl_volume s2
dcl_position o0
dcl_texcoord0 o1.xy
dcl_psize o2.x
dcl_fog o3.x
dcl_color1 o4
texldl r0, v1, s0
texldl r1, v1, s1
texldl r2, v1, s2
mov o0, v0
mov o1.xy, r0
mov o2.x, r1.x
mov o3.x, r2.y
mov o4, r0
