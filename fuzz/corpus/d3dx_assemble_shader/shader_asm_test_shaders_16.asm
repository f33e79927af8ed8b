vs_3_0
dcl_position v0
dcl_color v1
dcl_position o1
dcl_color o0
mov o1, v0
mov o0, v1
