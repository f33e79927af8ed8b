ps_1_1              // pixel shader version
tex t0              // texture register t0 loaded from stage 0
tex t1              // texture register t1 loaded from stage 1
mov r1, t1          // copy texture t1 to register r1
lrp r0, v0, t0, r1  // r0 = v0 * t0 + (1 - v0) * r1, per component
