ps_1_1      // the first line of the file must be the version instruction
tex t0      // declare texture register t0, loaded from texture stage 0
mov r0, t0  // copy texture register data (t0) to the output register (r0)
