ps_1_1
tex t0
tex t1
mul r0, v0, t0
mad r0, v1, t1, r0
