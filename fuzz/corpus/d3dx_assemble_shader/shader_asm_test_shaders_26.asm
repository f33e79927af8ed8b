vs_3_0
dcl_position v0
dcl_position o0
dcl_texcoord o1
defi i0, 3, 0, 1, 0
mov r0, v0
loop aL, i0
add r0, r0, c[aL + 2]
mov o[aL + 1], r0
endloop
sincos r1.xy, r0.x
sincos r2.x, r0.y
mov o0, r0
