vs_2_0
dcl_position v0
mad r0, v0,
    c0,
    c1
mov oPos, r0
