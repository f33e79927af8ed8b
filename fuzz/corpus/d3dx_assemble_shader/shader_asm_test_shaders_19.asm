vs_1_1
dcl_position0 v0
dcl_positiont v1
dcl_psize v2
dcl_tangent v3
dcl_binormal v4
dcl_tessfactor v5
dcl_fog v6
dcl_depth v7
dcl_sample v8
dcl_texcoord15 v9
dcl_color1 v10
mov oPos, v0
