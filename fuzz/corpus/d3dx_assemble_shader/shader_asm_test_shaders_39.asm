ps_2_0
dcl t0.xy
dcl t1
dcl_pp t2
dcl_centroid t3
dcl v0
dcl v1.rgb
dcl_2d s0
dcl_cube s1
dcl_volume s2
def c0, 0, 0.5, 1, 2
texld r0, t0, s0
texldp r1, t1, s1
texldb r2, t2, s2
texld_pp r3, r0, s0
texkill t3
rcp r4.x, r0.x
rsq r4.y, r0.y
exp r4.z, r0.z
log r4.w, r0.w
frc r5, r0
min r6, r0, r1
max r7, r0, r1
pow r8.x, r0.x, r1.y
crs r9.xyz, r0, r1
nrm r10.xyz, r0
abs r11, r0
sincos r1.xy, r0.x, c1, c2
dp2add r2.x, r0, r1, c0.x
cmp r3, r0, r1, r2
lrp r4, r0, r1, r2
m4x4 r5, r0, c4
m3x3 r6.xyz, r0, c8
mad_sat_pp r7, r0, c0.y, v1
mov oC0, r7
mov oC1, r0
mov oDepth, r0.x
