vs.1.1                ; version instruction
dcl_position v0
dcl_color v1
m4x4 oPos, v0, c0      ; transform vertex by view/projection matrix
mov oD0, v1            ; load colour from register 1 into the diffuse output
