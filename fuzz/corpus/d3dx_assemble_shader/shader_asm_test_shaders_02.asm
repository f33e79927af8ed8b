vs_1_1          // version
dcl_position v0  // declare position register
dcl_texcoord v8  // declare texture-coordinate register
def c4, 1, 1, 1, 1 // initialise constant
m4x4 oPos, v0, c0 // transform vertex by view/projection
mov oD0, c4       // diffuse = white to output colour register
mov oT0, v8       // texture coordinate to texture output register
