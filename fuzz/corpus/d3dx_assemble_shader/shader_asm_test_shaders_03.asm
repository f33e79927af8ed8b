// v7 vertex diffuse colour used for lighting
// v8 texture
// c4 view/projection matrix
// c12 light direction
vs_1_1 // version instruction
dcl_position v0 // declare register data
dcl_normal v4          // v0 = position, v4 = normal
dcl_color0 v7          // v7 = diffuse colour
dcl_texcoord0 v8       // v8 = texture coordinates
m4x4 oPos, v0, c4       // transform vertex by view/projection matrix
dp3 r0, v4, c12         // world-space lighting: N dot L
mul oD0, r0.x, v7       // final colour = light intensity * vertex diffuse
mov oT0.xy, v8          // texture coordinate to output
