ps_1_1      // the first line must be the version instruction
tex t0      // texture register t0, loaded from texture stage 0
mov r0, t0  // copy the texel to the output register
