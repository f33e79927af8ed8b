vs_2_0
dcl_position v0
defi i0, 4, 0, 1, 0
defb b0, true
defb b1, FALSE
mov r0, c0
loop aL, i0
add r0, r0, c1[aL]
endloop
rep i1
add r0, r0, c2
endrep
if b0
mov r1, r0
else
mov r1, -r0
endif
call l0
callnz l1, b1
callnz l1, !b0
mov oPos, r1
ret
label l0
mov r2, c3
ret
label l1
mov r3, c4
ret
