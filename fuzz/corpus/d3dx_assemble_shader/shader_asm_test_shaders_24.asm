vs_2_x
dcl_position v0
if_gt v0.x, c0.x
endif
if_lt v0.x, c0.x
endif
if_ge v0.x, c0.x
endif
if_le v0.x, c0.x
endif
if_eq v0.x, c0.x
endif
if_ne v0.x, c0.x
endif
mov oPos, v0
