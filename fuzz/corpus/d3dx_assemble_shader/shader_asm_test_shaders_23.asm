vs_2_x
dcl_position v0
def c0, 0, 1, 2, 3
setp_gt p0, v0, c0
setp_lt p0.xy, v0, c0.y
(p0) mov r0, c1
(!p0.y) add r0, r0, c2
(p0.z) mov oPos, r0
rep i0
break_ne r0.x, c0.y
breakp p0.x
breakp !p0.w
break
endrep
if_ge r0.x, c0.z
mov r1, r0
endif
if p0.x
mov r2, r1
endif
mov oD0, r0
