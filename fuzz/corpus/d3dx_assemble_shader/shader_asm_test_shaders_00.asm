vs_1_1           // version instruction
dcl_position v0   // position data is in register v0
m4x4 oPos, v0, c0 // transform vertex by the view/projection matrix
mov oD0, c4       // load the fixed colour
