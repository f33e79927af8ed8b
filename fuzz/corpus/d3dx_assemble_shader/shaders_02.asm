vs_2_0
dcl_position v0
dcl_normal v1
dcl_texcoord v2
m4x4 oPos, v0, c0
m3x3 r0.xyz, v1, c4   // the normal, rotated
mov oT1.xyz, r0
mul oT0.xy, v2, c7.x  // repeat the checker
