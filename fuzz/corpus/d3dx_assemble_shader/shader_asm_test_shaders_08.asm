ps_1_1          // version instruction
tex t0           // declare texture register t0, loaded from texture stage 0
mul r0, v0, t0   // v0*t0, then copy to r0
