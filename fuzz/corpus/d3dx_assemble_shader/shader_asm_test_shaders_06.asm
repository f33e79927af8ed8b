ps_1_1          // version instruction
mov r0, v0
