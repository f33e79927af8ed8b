vs_1_1
dcl_position v0
mov r0, c2047
add r0, r0, c2048
add oPos, r0, c8191
