ps_1_1          // version instruction
mov r0,v0       // copy the vertex diffuse colour to the output register
