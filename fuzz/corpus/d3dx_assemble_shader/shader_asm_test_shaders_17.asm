vs_1_1
dcl_position v0
dcl_normal v3
dcl_blendweight v1
dcl_blendindices v2
add r0, v0, c0
sub r1, r0, -c1
mad r2, r0, c2.x, c3.yzwx
mul r3.xz, r2, r1
rcp r4.x, r3.x
rsq r4.y, r3.z
dp3 r5, v3, c4
dp4 r5.w, v0, c5
min r6, r0, r1
max r7, r0, r1
slt r8, r0, r1
sge r9, r0, r1
exp r10, r0.x
log r11, r0.y
lit r0, r1
dst r1, r2, r3
frc r2, r3
expp r3, r4.z
logp r4, r5.w
m4x3 r5.xyz, v0, c10
m3x4 r6, v3, c14
m3x3 r7.xyz, v3, c18
m3x2 r8.xy, v3, c21
m4x4 oPos, v0, c0
mov oFog, r0.x
mov oPts, r1.x
mov oD0, r2
mov oT7, r3
nop
