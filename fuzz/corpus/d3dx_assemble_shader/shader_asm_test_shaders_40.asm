ps_2_x
dcl t0
dcl_2d s0
defb b0, true
defi i0, 2, 0, 0, 0
texld r0, t0, s0
rep i0
add r0, r0, c0
break_lt r0.x, c1.x
endrep
if b0
mul r0, r0, c2
endif
setp_eq p0, r0, c3
(p0.x) mov r0, c4
dsx r1, t0
dsy r2, t0
texldd r3, t0, s0, r1, r2
call l2
mov oC0, r0
ret
label l2
mov r4, c5
ret
