vs_3_0
dcl_position v0
dcl_texcoord0 v1
dcl_color0 v2
dcl_position o0
dcl_color0 o1
mov r0, v1          // (one v# register per instruction)
mov o0, v0
add o0.xy, v0, r0
mov o1, v2
