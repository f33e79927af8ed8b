ps_1_4
texld r0, t0_db
texld r1, t1_da.xyz
add r0, r0, r1
