ps_1_1
tex t0
texbeml t1, t0
texreg2ar t2, t1
texreg2gb t3, t1
mov r0, t3
