ps_1_4
def c0, 1, 0.5, 0.25, 0
texld r0, t0
texcrd r1.rgb, t1
texld r2, t2_dz.xyz
texcrd r3.rgb, t3_dw.xyw
bem r4.rg, c0, r0
phase
texld r5, r4
texdepth r5
texkill t1
mov r0, r5
cmp r0, r1, r2, r3
cnd r0, r0, r1, r2
+mov r0.a, r1.b
