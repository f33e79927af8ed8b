ps.1.1
tex t0
tex t1
mov r0, t1
