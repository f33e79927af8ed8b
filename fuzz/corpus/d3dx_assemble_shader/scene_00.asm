vs_2_0
dcl_position v0
dcl_normal v1
