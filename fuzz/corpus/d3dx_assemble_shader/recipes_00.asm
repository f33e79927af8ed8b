vs_1_1
dcl_position v0
dcl_color0 v1
dcl_color1 v2
dcl_texcoord0 v3
dcl_texcoord1 v4
mov oPos, v0
mov oD0, v1
mov oD1, v2
mov oT0.xy, v3
mov oT1.xy, v4
