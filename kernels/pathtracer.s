	REG	$HI
	REG	$LO
	REG	$zero
	REG	$at
	REG	$1
	REG	$2
	REG	$3
	REG	$4
	REG	$5
	REG	$6
	REG	$7
	REG	$8
	REG	$9
	REG	$10
	REG	$11
	REG	$12
	REG	$13
	REG	$14
	REG	$15
	REG	$16
	REG	$17
	REG	$18
	REG	$19
	REG	$20
	REG	$21
	REG	$22
	REG	$23
	REG	$24
	REG	$25
	REG	$26
	REG	$27
	REG	$gp
	REG	$sp
	REG	$fp
	REG	$ra
	REG	$f0
	REG	$f1
	REG	$f2
	REG	$f3
	REG	$f4
	REG	$f5
	REG	$f6
	REG	$f7
	REG	$f8
	REG	$f9
	REG	$f10
	REG	$f11
	REG	$f12
	REG	$f13
	REG	$f14
	REG	$f15
	REG	$f16
	REG	$f17
	REG	$f18
	REG	$f19
	REG	$f20
	REG	$f21
	REG	$f22
	REG	$f23
	REG	$f24
	REG	$f25
	REG	$f26
	REG	$f27
	REG	$f28
	REG	$f29
	REG	$f30
	REG	$f31
	REG	$fcc0
.TRaX_START_PREAMBLE:
	xor_m	$zero, $zero, $zero
	xor_m	$gp, $gp, $gp
	LOADIMM	$sp, 8192
	bal	$ra, .TRaX_INIT
	nop
.start:
	bal	$ra, main
	nop
	HALT
	.file	1 "kernels/pathtracer.c"
	.file	2 "runtime/trax.h"
	.file	3 "runtime/shade.h"
	.file	4 "runtime/scene.h"
	.file	5 "runtime/vec3.h"
	.file	6 "runtime/ray.h"
	.file	7 "runtime/triangle.h"
	.file	8 "runtime/bvh.h"
	.file	9 "runtime/rng.h"
	.file	10 "runtime/box.h"
	.file	11 "runtime/fmath.h"
	#@inline	1 GetCamera 1 47 37 0
	#@inline	2 lambert 1 73 78 0
	#@inline	3 light_position 4 83 65 2
	#@inline	4 GetLight 3 30 65 3
	#@inline	5 background 1 49 23 0
	#@inline	6 GetXRes 1 44 16 0
	#@inline	7 GetYRes 1 44 34 0
	#@inline	8 GetNumSamples 1 46 19 0
	#@inline	9 GetRayDepth 1 46 44 0
	#@inline	10 camera_load 1 47 25 0
	#@inline	11 v3_load 6 42 13 10
	#@inline	12 GetInvXRes 1 45 19 0
	#@inline	13 GetInvYRes 1 45 41 0
	#@inline	14 scene_load 1 48 22 0
	#@inline	15 GetBVH 4 20 13 14
	#@inline	16 v3_load 3 30 57 3
	#@inline	17 material_kd 1 72 34 0
	#@inline	18 GetMaterials 3 28 68 17
	#@inline	19 v3_load 3 32 53 5
	#@inline	20 GetFrameBuffer 1 44 50 0
	#@inline	21 spawn_origin 1 75 25 0
	#@inline	22 offset_coord 3 85 71 21
	#@inline	23 next_float_up 3 60 25 22
	#@inline	24 ray_frame_make 3 75 26 21
	#@inline	25 scene_occluded 4 87 12 2
	#@inline	26 bvh_any 4 53 16 25
	#@inline	27 tri_intersect_shadow 8 104 21 26
	#@inline	28 tri_test 7 255 12 27
	#@inline	29 tri_watertight 7 243 12 28
	#@inline	30 v3_load 6 43 14 10
	#@inline	31 v3_load 6 44 11 10
	#@inline	32 v3_load 6 45 11 10
	#@inline	33 scene_closest_from_surface 1 66 69 0
	#@inline	34 scene_closest_with 4 47 99 33
	#@inline	35 no_hit 4 29 20 34
	#@inline	36 camera_ray_jittered 1 61 28 0
	#@inline	37 rng_seed 1 59 28 0
	#@inline	38 rng_hash 9 28 11 37
	#@inline	39 rng_next 1 21 24 0
	#@inline	40 rng_next 1 21 24 0
	#@inline	41 v3_scale 6 74 48 36
	#@inline	42 v3_add 6 74 33 36
	#@inline	43 v3_scale 6 74 68 36
	#@inline	44 v3_add 6 74 26 36
	#@inline	45 v3_normalize 6 74 13 36
	#@inline	46 v3_dot 5 42 87 45
	#@inline	47 v3_scale 5 42 64 45
	#@inline	48 scene_closest 1 66 46 0
	#@inline	49 scene_closest_with 4 40 86 48
	#@inline	50 bvh_closest_with 4 31 9 49
	#@inline	51 ray_frame_make 8 27 26 50
	#@inline	52 v3_get 7 98 16 51
	#@inline	53 v3_get 7 104 21 51
	#@inline	54 v3_get 7 105 21 51
	#@inline	55 v3_get 7 107 12 51
	#@inline	56 v3_get 7 108 12 51
	#@inline	57 v3_get 7 109 12 51
	#@inline	58 box_accepts_ray 8 32 10 50
	#@inline	59 ray_valid 10 44 12 58
	#@inline	60 box_entry 8 32 43 50
	#@inline	61 trax_div 7 104 12 51
	#@inline	62 trax_div 7 105 12 51
	#@inline	63 box_entry 8 39 24 50
	#@inline	64 box_interval 10 86 25 63
	#@inline	65 tri_closest_with 8 59 13 50
	#@inline	66 tri_test 7 264 19 65
	#@inline	67 tri_watertight 7 243 12 66
	#@inline	68 tri_edge 7 201 15 67
	#@inline	69 tri_product_error 7 145 13 68
	#@inline	70 tri_product_error 7 145 39 68
	#@inline	71 tri_edge 7 202 15 67
	#@inline	72 tri_product_error 7 145 13 71
	#@inline	73 tri_product_error 7 145 39 71
	#@inline	74 tri_edge 7 203 15 67
	#@inline	75 tri_product_error 7 145 13 74
	#@inline	76 tri_product_error 7 145 39 74
	#@inline	77 bvh_closest_with 4 31 9 34
	#@inline	78 ray_frame_make 8 27 26 77
	#@inline	79 ray_frame_make 4 33 30 34
	#@inline	80 v3_get 7 98 16 78
	#@inline	81 v3_get 7 104 21 78
	#@inline	82 v3_get 7 105 21 78
	#@inline	83 v3_get 7 107 12 78
	#@inline	84 v3_get 7 108 12 78
	#@inline	85 v3_get 7 109 12 78
	#@inline	86 box_accepts_ray 8 32 10 77
	#@inline	87 ray_valid 10 44 12 86
	#@inline	88 box_entry 8 32 43 77
	#@inline	89 box_interval 10 86 25 88
	#@inline	90 trax_div 7 104 12 78
	#@inline	91 trax_div 7 105 12 78
	#@inline	92 box_entry 8 39 24 77
	#@inline	93 box_interval 10 86 25 92
	#@inline	94 tri_closest_with 8 59 13 77
	#@inline	95 tri_test 7 264 19 94
	#@inline	96 tri_watertight 7 243 12 95
	#@inline	97 v3_cross 7 191 25 96
	#@inline	98 v3_dot 7 192 13 96
	#@inline	99 tri_edge 7 201 15 96
	#@inline	100 tri_product_error 7 145 13 99
	#@inline	101 tri_product_error 7 145 39 99
	#@inline	102 tri_edge 7 202 15 96
	#@inline	103 tri_edge 7 203 15 96
	#@inline	104 tri_product_error 7 145 13 102
	#@inline	105 tri_product_error 7 145 39 102
	#@inline	106 tri_product_error 7 145 13 103
	#@inline	107 tri_product_error 7 145 39 103
	#@inline	108 v3_mul 1 68 49 0
	#@inline	109 v3_add 1 68 32 0
	#@inline	110 tri_normal 1 71 46 0
	#@inline	111 tri_load 7 75 25 110
	#@inline	112 v3_load 7 65 12 111
	#@inline	113 v3_load 7 64 12 111
	#@inline	114 v3_load 7 66 12 111
	#@inline	115 v3_sub 7 76 34 110
	#@inline	116 v3_sub 7 76 54 110
	#@inline	117 v3_cross 7 76 25 110
	#@inline	118 v3_normalize 7 76 12 110
	#@inline	119 v3_dot 5 42 87 118
	#@inline	120 v3_scale 5 42 64 118
	#@inline	121 face_forward 1 71 33 0
	#@inline	122 v3_dot 3 35 81 121
	#@inline	123 v3_neg 3 35 105 121
	#@inline	124 spawn_origin 4 83 42 2
	#@inline	125 ray_frame_make 3 75 26 124
	#@inline	126 v3_get 7 98 16 125
	#@inline	127 v3_get 7 104 21 125
	#@inline	128 v3_get 7 105 21 125
	#@inline	129 v3_get 7 107 12 125
	#@inline	130 v3_get 7 108 12 125
	#@inline	131 v3_get 7 109 12 125
	#@inline	132 trax_div 7 104 12 125
	#@inline	133 trax_div 7 105 12 125
	#@inline	134 tri_hit_again 3 76 24 124
	#@inline	135 tri_test 7 282 12 134
	#@inline	136 tri_watertight 7 243 12 135
	#@inline	137 tri_edge 7 201 15 136
	#@inline	138 tri_product_error 7 145 13 137
	#@inline	139 tri_product_error 7 145 39 137
	#@inline	140 tri_edge 7 202 15 136
	#@inline	141 tri_product_error 7 145 13 140
	#@inline	142 tri_product_error 7 145 39 140
	#@inline	143 tri_edge 7 203 15 136
	#@inline	144 tri_product_error 7 145 13 143
	#@inline	145 tri_product_error 7 145 39 143
	#@inline	146 v3_scale 3 78 22 124
	#@inline	147 v3_scale 3 78 49 124
	#@inline	148 v3_scale 3 78 76 124
	#@inline	149 offset_coord 3 85 15 124
	#@inline	150 next_float_up 3 60 25 149
	#@inline	151 next_float_down 3 60 58 149
	#@inline	152 next_float_up 3 54 56 151
	#@inline	153 offset_coord 3 85 43 124
	#@inline	154 next_float_up 3 60 25 153
	#@inline	155 next_float_down 3 60 58 153
	#@inline	156 next_float_up 3 54 56 155
	#@inline	157 offset_coord 3 85 71 124
	#@inline	158 next_float_up 3 60 25 157
	#@inline	159 next_float_down 3 60 58 157
	#@inline	160 next_float_up 3 54 56 159
	#@inline	161 shadow_ray_to 4 83 28 2
	#@inline	162 v3_sub 4 71 22 161
	#@inline	163 v3_length 4 72 14 161
	#@inline	164 v3_dot 5 44 65 163
	#@inline	165 trax_sqrt 5 44 55 163
	#@inline	166 v3_scale 4 74 15 161
	#@inline	167 v3_dot 4 84 17 2
	#@inline	168 ray_frame_make 4 54 26 25
	#@inline	169 ray_frame_make 8 80 26 26
	#@inline	170 v3_get 7 98 16 169
	#@inline	171 v3_get 7 104 21 169
	#@inline	172 v3_get 7 105 21 169
	#@inline	173 v3_get 7 107 12 169
	#@inline	174 v3_get 7 108 12 169
	#@inline	175 v3_get 7 109 12 169
	#@inline	176 box_accepts_ray 8 84 10 26
	#@inline	177 ray_valid 10 44 12 176
	#@inline	178 box_entry 8 84 44 26
	#@inline	179 box_interval 10 86 25 178
	#@inline	180 trax_div 7 104 12 169
	#@inline	181 trax_div 7 105 12 169
	#@inline	182 box_entry 8 91 23 26
	#@inline	183 box_interval 10 86 25 182
	#@inline	184 v3_cross 7 191 25 29
	#@inline	185 v3_dot 7 192 13 29
	#@inline	186 tri_edge 7 201 15 29
	#@inline	187 tri_product_error 7 145 13 186
	#@inline	188 tri_product_error 7 145 39 186
	#@inline	189 tri_edge 7 202 15 29
	#@inline	190 tri_edge 7 203 15 29
	#@inline	191 tri_product_error 7 145 13 189
	#@inline	192 tri_product_error 7 145 39 189
	#@inline	193 tri_product_error 7 145 13 190
	#@inline	194 tri_product_error 7 145 39 190
	#@inline	195 v3_get 7 98 16 24
	#@inline	196 v3_get 7 104 21 24
	#@inline	197 v3_get 7 105 21 24
	#@inline	198 v3_get 7 107 12 24
	#@inline	199 v3_get 7 108 12 24
	#@inline	200 v3_get 7 109 12 24
	#@inline	201 trax_div 7 104 12 24
	#@inline	202 trax_div 7 105 12 24
	#@inline	203 tri_hit_again 3 76 24 21
	#@inline	204 tri_test 7 282 12 203
	#@inline	205 tri_watertight 7 243 12 204
	#@inline	206 tri_edge 7 201 15 205
	#@inline	207 tri_product_error 7 145 13 206
	#@inline	208 tri_product_error 7 145 39 206
	#@inline	209 tri_edge 7 202 15 205
	#@inline	210 tri_product_error 7 145 13 209
	#@inline	211 tri_product_error 7 145 39 209
	#@inline	212 tri_edge 7 203 15 205
	#@inline	213 tri_product_error 7 145 13 212
	#@inline	214 tri_product_error 7 145 39 212
	#@inline	215 v3_scale 3 78 22 21
	#@inline	216 v3_scale 3 78 49 21
	#@inline	217 v3_scale 3 78 76 21
	#@inline	218 offset_coord 3 85 15 21
	#@inline	219 next_float_up 3 60 25 218
	#@inline	220 next_float_down 3 60 58 218
	#@inline	221 next_float_up 3 54 56 220
	#@inline	222 offset_coord 3 85 43 21
	#@inline	223 next_float_up 3 60 25 222
	#@inline	224 next_float_down 3 60 58 222
	#@inline	225 next_float_up 3 54 56 224
	#@inline	226 next_float_down 3 60 58 22
	#@inline	227 next_float_up 3 54 56 226
	#@inline	228 cosine_direction 1 76 25 0
	#@inline	229 rng_next 1 21 24 228
	#@inline	230 rng_next 1 21 24 228
	#@inline	231 v3_cross 1 37 34 228
	#@inline	232 v3_normalize 1 37 21 228
	#@inline	233 v3_dot 5 42 87 232
	#@inline	234 trax_sqrt 1 34 15 228
	#@inline	235 tri_material 1 72 46 0
	#@inline	236 v3_scale 5 42 64 232
	#@inline	237 v3_cross 1 38 21 228
	#@inline	238 v3_scale 1 39 39 228
	#@inline	239 v3_scale 1 39 55 228
	#@inline	240 v3_add 1 39 32 228
	#@inline	241 v3_scale 1 39 72 228
	#@inline	242 v3_add 1 39 25 228
	#@inline	243 v3_normalize 1 39 12 228
	#@inline	244 v3_dot 5 42 87 243
	#@inline	245 v3_load 3 28 60 17
	#@inline	246 v3_mul 1 73 54 0
	#@inline	247 v3_scale 1 73 45 0
	#@inline	248 v3_add 1 73 28 0
	#@inline	249 v3_scale 5 42 64 243
	#@inline	250 v3_add 1 78 19 0
	#@inline	251 write_pixel 1 80 9 0
	#@inline	252 v3_scale 1 80 41 0
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -1656
	.loc	1 51 20
	ATOMIC_INC	$8, $zero
	sw	$8, 64($sp)
	.loc	2 91 44	#@in 1
	LOAD	$24, $zero, 10
	.loc	2 92 43	#@in 4
	LOAD	$11, $zero, 12
	.loc	3 32 61	#@in 5
	LOAD	$10, $zero, 11
	.loc	2 84 42	#@in 6
	LOAD	$14, $zero, 1
	sw	$14, 368($sp)
	.loc	2 85 42	#@in 7
	LOAD	$14, $zero, 4
	.loc	2 95 48	#@in 8
	LOAD	$25, $zero, 17
	sw	$25, 100($sp)
	.loc	2 96 46	#@in 9
	LOAD	$19, $zero, 16
	sw	$19, 116($sp)
	.loc	5 53 57	#@in 11
	LOAD	$12, $24, 0
	sw	$12, 284($sp)
	.loc	5 53 73	#@in 11
	LOAD	$13, $24, 1
	sw	$13, 288($sp)
	.loc	5 53 89	#@in 11
	LOAD	$f5, $24, 2
	sw	$f5, 292($sp)
	sw	$24, 364($sp)
	.loc	2 86 47	#@in 12
	LOAD	$f4, $zero, 2
	sw	$f4, 340($sp)
	.loc	2 87 47	#@in 13
	LOAD	$21, $zero, 5
	sw	$21, 324($sp)
	.loc	2 89 41	#@in 15
	LOAD	$15, $zero, 8
	.loc	5 53 57	#@in 16
	LOAD	$26, $11, 0
	sw	$26, 272($sp)
	.loc	5 53 73	#@in 16
	LOAD	$27, $11, 1
	sw	$27, 268($sp)
	.loc	5 53 89	#@in 16
	LOAD	$1, $11, 2
	sw	$1, 264($sp)
	.loc	2 90 47	#@in 18
	LOAD	$2, $zero, 9
	sw	$2, 120($sp)
	.loc	5 53 57	#@in 19
	LOAD	$3, $10, 0
	sw	$3, 112($sp)
	.loc	5 53 73	#@in 19
	LOAD	$7, $10, 1
	sw	$7, 108($sp)
	.loc	5 53 89	#@in 19
	LOAD	$2, $10, 2
	sw	$2, 104($sp)
	.loc	2 88 49	#@in 20
	LOAD	$f27, $zero, 7
	lw	$8, 368($sp)
	sw	$f27, 88($sp)
	.loc	1 51 40
	mul	$9, $8, $14
	sw	$9, 80($sp)
	LOADIMM	$f2, 1065353216
	sw	$f2, 84($sp)
	LOADIMM	$6, 3
	sw	$6, 92($sp)
	LOADIMM	$5, 2139095040
	LOADIMM	$10, 25
	sw	$10, 124($sp)
	LOADIMM	$f17, 0
	sw	$f17, 128($sp)
	LOADIMM	$f3, 1056964608
	sw	$f3, 136($sp)
	LOADIMM	$f5, 1073741824
	sw	$f5, 140($sp)
	LOADIMM	$f12, 864026624
	sw	$f12, 144($sp)
	LOADIMM	$f8, 1
	sw	$f8, 148($sp)
	LOADIMM	$f12, 528482304
	sw	$f12, 152($sp)
	LOADIMM	$16, 864026625
	sw	$16, 156($sp)
	.loc	3 49 21	#@in 23
	LOADIMM	$f11, 2147483647
	LOADIMM	$f13, 1602224128
	sw	$f13, 160($sp)
	.loc	3 47 13	#@in 23
	LOADIMM	$f14, 226492416
	sw	$f14, 164($sp)
	.loc	3 45 13	#@in 23
	LOADIMM	$f9, 16777216
	sw	$f9, 168($sp)
	LOADIMM	$f10, 887095302
	sw	$f10, 176($sp)
	LOADIMM	$f16, 1166018560
	.loc	7 97 12	#@in 24
	LOADIMM	$f1, 2
	sw	$f1, 224($sp)
	LOADIMM	$f18, 1065353219
	.loc	7 227 25	#@in 29
	LOADIMM	$f25, 1077936128
	sw	$f25, 248($sp)
	.loc	7 53 21	#@in 29
	LOADIMM	$17, 876609538
	.loc	7 54 21	#@in 29
	LOADIMM	$18, 882900995
	.loc	7 52 21	#@in 29
	LOADIMM	$f6, 872415233
	lw	$11, 64($sp)
	sw	$f6, 252($sp)
	.loc	1 51 40
	slt	$8, $11, $9
	LOADIMM	$20, 4
	sw	$20, 256($sp)
	.loc	1 50 34
	cvt_s_w	$9, $25
	sw	$9, 96($sp)
	LOADIMM	$f15, 5
	sw	$f15, 260($sp)
	LOADIMM	$22, -2073254261
	sw	$22, 348($sp)
	LOADIMM	$23, 2146121005
	sw	$23, 352($sp)
	LOADIMM	$fp, 6271
	sw	$fp, 356($sp)
	LOADIMM	$f0, 9781
	.loc	1 51 40
	beqz	$8, .trax_main.551
	sw	$f0, 360($sp)
.trax_main.1:
	lw	$8, 64($sp)
	lw	$14, 368($sp)
.trax_main.3:
	.loc	1 52 17
	div	$zero, $8, $14
	lw	$24, 364($sp)
	.loc	5 53 57	#@in 30
	LOAD	$f21, $24, 12
	sw	$f21, 332($sp)
	.loc	5 53 57	#@in 31
	LOAD	$f22, $24, 15
	sw	$f22, 336($sp)
	.loc	5 53 57	#@in 32
	LOAD	$f23, $24, 18
	sw	$f23, 320($sp)
	.loc	5 53 73	#@in 30
	LOAD	$f24, $24, 13
	sw	$f24, 312($sp)
	.loc	5 53 73	#@in 31
	LOAD	$f26, $24, 16
	sw	$f26, 316($sp)
	.loc	5 53 73	#@in 32
	LOAD	$f28, $24, 19
	sw	$f28, 308($sp)
	.loc	5 53 89	#@in 30
	LOAD	$f31, $24, 14
	sw	$f31, 300($sp)
	.loc	5 53 89	#@in 31
	LOAD	$f30, $24, 17
	sw	$f30, 304($sp)
	.loc	5 53 89	#@in 32
	LOAD	$f0, $24, 20
	lw	$f8, 148($sp)
	sw	$f0, 296($sp)
	.loc	6 27 13	#@in 35
	negu	$f5, $f8
	sw	$f5, 276($sp)
	.loc	1 52 17
	mfhi	$8
	.loc	1 52 33
	mflo	$9
	.loc	6 70 17	#@in 36
	cvt_s_w	$f20, $8
	sw	$f20, 344($sp)
	.loc	6 71 17	#@in 36
	cvt_s_w	$13, $9
	lw	$25, 100($sp)
	.loc	1 58 29
	blez	$25, .trax_main.5
	sw	$13, 328($sp)
.trax_main.4:
	lw	$8, 64($sp)
	lw	$13, 360($sp)
	lw	$at, 128($sp)
	sw	$at, 60($sp)
	sw	$at, 68($sp)
	sw	$at, 72($sp)
	j	.trax_main.6
	sw	$at, 76($sp)
.trax_main.5:
	lw	$9, 96($sp)
	lw	$10, 124($sp)
	lw	$12, 128($sp)
	lw	$25, 128($sp)
	lw	$2, 120($sp)
	lw	$f3, 136($sp)
	lw	$f6, 252($sp)
	lw	$f9, 156($sp)
	lw	$21, 116($sp)
	lw	$f25, 248($sp)
	lw	$f26, 140($sp)
	j	.trax_main.548
	lw	$f29, 128($sp)
.trax_main.6:
	mul	$9, $8, $13
	lw	$10, 60($sp)
	lw	$fp, 356($sp)
	sw	$13, 360($sp)
	mul	$11, $10, $fp
	.loc	9 28 20	#@in 37
	addu	$10, $9, $11
	addiu	$9, $10, 1
	srl_m	$11, $9, 16
	.loc	9 17 5	#@in 38
	xor_m	$9, $9, $11
	lw	$23, 352($sp)
	mul	$8, $9, $23
	srl_m	$10, $8, 15
	.loc	9 19 5	#@in 38
	xor_m	$8, $8, $10
	lw	$22, 348($sp)
	mul	$8, $8, $22
	srl_m	$9, $8, 16
	.loc	9 21 5	#@in 38
	xor_m	$8, $8, $9
	ori	$8, $8, 1
	sll	$9, $8, 13
	.loc	9 36 5	#@in 39
	xor_m	$8, $8, $9
	srl_m	$9, $8, 17
	.loc	9 37 5	#@in 39
	xor_m	$8, $8, $9
	sll	$9, $8, 5
	.loc	9 38 5	#@in 39
	xor_m	$8, $8, $9
	sll	$9, $8, 13
	.loc	9 36 5	#@in 40
	xor_m	$9, $8, $9
	srl_m	$10, $9, 17
	.loc	9 37 5	#@in 40
	xor_m	$9, $9, $10
	srl_m	$13, $8, 8
	sll	$8, $9, 5
	.loc	9 40 12	#@in 39
	cvt_s_w	$14, $13
	.loc	9 38 5	#@in 40
	xor_m	$f2, $9, $8
	lw	$f12, 144($sp)
	sw	$f2, 44($sp)
	mul_s	$24, $14, $f12
	srl_m	$8, $f2, 8
	.loc	9 40 12	#@in 40
	cvt_s_w	$8, $8
	lw	$f20, 344($sp)
	.loc	6 70 17	#@in 36
	add_s	$24, $f20, $24
	mul_s	$8, $8, $f12
	lw	$f26, 140($sp)
	mul_s	$24, $24, $f26
	lw	$13, 328($sp)
	.loc	6 71 17	#@in 36
	add_s	$8, $13, $8
	lw	$f4, 340($sp)
	mul_s	$25, $24, $f4
	mul_s	$9, $8, $f26
	lw	$4, 84($sp)
	sub_s	$8, $25, $4
	lw	$21, 324($sp)
	.loc	6 71 16	#@in 36
	mul_s	$9, $9, $21
	lw	$f22, 336($sp)
	.loc	5 25 72	#@in 41
	mul_s	$27, $f22, $8
	sub_s	$10, $9, $4
	lw	$f26, 316($sp)
	.loc	5 25 81	#@in 41
	mul_s	$12, $f26, $8
	lw	$f21, 332($sp)
	.loc	5 22 76	#@in 42
	add_s	$9, $f21, $27
	lw	$f23, 320($sp)
	.loc	5 25 72	#@in 43
	mul_s	$11, $f23, $10
	lw	$f24, 312($sp)
	.loc	5 22 87	#@in 42
	add_s	$12, $f24, $12
	lw	$f28, 308($sp)
	.loc	5 25 81	#@in 43
	mul_s	$13, $f28, $10
	lw	$f30, 304($sp)
	.loc	5 25 90	#@in 41
	mul_s	$14, $f30, $8
	.loc	5 22 76	#@in 44
	add_s	$8, $9, $11
	.loc	5 22 87	#@in 44
	add_s	$9, $12, $13
	lw	$f31, 300($sp)
	.loc	5 22 98	#@in 42
	add_s	$11, $f31, $14
	lw	$f0, 296($sp)
	.loc	5 25 90	#@in 43
	mul_s	$10, $f0, $10
	.loc	5 27 67	#@in 46
	mul_s	$12, $8, $8
	.loc	5 27 79	#@in 46
	mul_s	$13, $9, $9
	.loc	5 22 98	#@in 44
	add_s	$10, $11, $10
	.loc	5 27 67	#@in 46
	add_s	$11, $12, $13
	.loc	5 27 91	#@in 46
	mul_s	$12, $10, $10
	c_ole_s	$zero, $5
	.loc	5 27 67	#@in 46
	add_s	$11, $11, $12
	lw	$f8, 148($sp)
	move	$19, $f8
	movf	$19, $zero, $fcc0
	sw	$19, 280($sp)
	FPINVSQRT	$11, $11
	.loc	5 25 72	#@in 47
	mul_s	$f17, $8, $11
	sw	$f17, 40($sp)
	.loc	5 25 81	#@in 47
	mul_s	$16, $9, $11
	sw	$16, 4($sp)
	.loc	5 25 90	#@in 47
	mul_s	$4, $10, $11
	lw	$21, 116($sp)
	.loc	1 64 43
	blez	$21, .trax_main.8
	sw	$4, 220($sp)
.trax_main.7:
	sw	$21, 116($sp)
	lw	$13, 284($sp)
	lw	$f20, 288($sp)
	lw	$f22, 292($sp)
	lw	$f23, 40($sp)
	lw	$at, 128($sp)
	sw	$at, 0($sp)
	lw	$at, 84($sp)
	sw	$at, 8($sp)
	sw	$at, 12($sp)
	sw	$at, 16($sp)
	lw	$at, 128($sp)
	sw	$at, 48($sp)
	sw	$at, 52($sp)
	j	.trax_main.9
	sw	$at, 56($sp)
.trax_main.8:
	sw	$21, 116($sp)
	lw	$10, 124($sp)
	lw	$2, 120($sp)
	lw	$3, 60($sp)
	lw	$f0, 128($sp)
	lw	$f3, 136($sp)
	lw	$f4, 128($sp)
	lw	$f6, 252($sp)
	lw	$f9, 156($sp)
	lw	$f15, 128($sp)
	lw	$f25, 248($sp)
	j	.trax_main.545
	lw	$f26, 140($sp)
.trax_main.9:
	and_m	$25, $f23, $f11
	lw	$16, 4($sp)
	lw	$22, 0($sp)
	.loc	1 66 32
	bnez	$22, .trax_main.109
	and_m	$27, $16, $f11
.trax_main.10:
	.loc	7 95 12	#@in 51
	c_ole_s	$27, $25
	bc1t	.trax_main.12
	sw	$22, 0($sp)
.trax_main.11:
	j	.trax_main.15
	lw	$14, 220($sp)
.trax_main.12:
	lw	$8, 220($sp)
	and_m	$9, $8, $f11
	c_ole_s	$9, $25
	bc1f	.trax_main.14
	nop
.trax_main.13:
	lw	$9, 128($sp)
	j	.trax_main.16
	lw	$f1, 224($sp)
.trax_main.14:
	lw	$14, 220($sp)
.trax_main.15:
	and_m	$8, $14, $f11
	c_ole_s	$8, $27
	lw	$f1, 224($sp)
	lw	$f8, 148($sp)
	move	$9, $f1
	movt	$9, $f8, $fcc0
.trax_main.16:
	.loc	7 96 12	#@in 51
	bne	$9, $f1, .trax_main.18.d
	addiu	$8, $9, 1
.trax_main.17:
	lw	$8, 128($sp)
	j	.trax_main.19
	lw	$f1, 224($sp)
.trax_main.18:
	addiu	$8, $9, 1
.trax_main.18.d:
	lw	$f1, 224($sp)
.trax_main.19:
	lw	$f1, 224($sp)
	.loc	7 97 12	#@in 51
	bne	$8, $f1, .trax_main.21
	nop
.trax_main.20:
	j	.trax_main.22
	lw	$10, 128($sp)
.trax_main.21:
	addiu	$10, $8, 1
.trax_main.22:
	.loc	7 89 59	#@in 52
	beqz	$9, .trax_main.25
	move	$4, $f23
.trax_main.24:
	xori	$11, $9, 1
	lw	$f2, 220($sp)
	lw	$16, 4($sp)
	move	$4, $f2
	movz	$4, $16, $11
.trax_main.25:
	c_olt_s	$4, $zero
	move	$11, $8
	movt	$11, $10, $fcc0
	.loc	7 89 59	#@in 53
	beqz	$11, .trax_main.28
	move	$6, $f23
.trax_main.27:
	xori	$12, $11, 1
	lw	$f10, 220($sp)
	lw	$16, 4($sp)
	move	$6, $f10
	movz	$6, $16, $12
.trax_main.28:
	c_olt_s	$4, $zero
	movt	$10, $8, $fcc0
	.loc	7 89 59	#@in 54
	beqz	$10, .trax_main.31
	move	$f1, $f23
.trax_main.30:
	xori	$8, $10, 1
	lw	$f19, 220($sp)
	lw	$16, 4($sp)
	move	$f1, $f19
	movz	$f1, $16, $8
.trax_main.31:
	.loc	7 89 59	#@in 55
	beqz	$11, .trax_main.34
	move	$f19, $13
.trax_main.33:
	xori	$12, $11, 1
	move	$f19, $f22
	movz	$f19, $f20, $12
.trax_main.34:
	.loc	7 89 59	#@in 56
	beqz	$10, .trax_main.37
	move	$12, $13
.trax_main.36:
	xori	$14, $10, 1
	move	$12, $f22
	movz	$12, $f20, $14
.trax_main.37:
	.loc	7 89 59	#@in 57
	beqz	$9, .trax_main.40
	move	$14, $13
.trax_main.39:
	xori	$24, $9, 1
	move	$14, $f22
	movz	$14, $f20, $24
.trax_main.40:
	sub_s	$24, $13, $13
	sub_s	$1, $f20, $f20
	sub_s	$26, $f22, $f22
	add_s	$2, $24, $1
	sub_s	$1, $f23, $f23
	add_s	$2, $2, $26
	lw	$f10, 4($sp)
	lw	$16, 4($sp)
	sub_s	$26, $16, $f10
	add_s	$1, $2, $1
	lw	$8, 220($sp)
	lw	$24, 220($sp)
	sub_s	$2, $24, $8
	add_s	$26, $1, $26
	add_s	$26, $26, $2
	.loc	10 32 12	#@in 59
	c_eq_s	$26, $zero
	bc1t	.trax_main.42
	sw	$f23, 40($sp)
.trax_main.41:
	lw	$8, 128($sp)
	lw	$f15, 280($sp)
	j	.trax_main.43
	lw	$f17, 128($sp)
.trax_main.42:
	add_s	$24, $25, $27
	lw	$25, 220($sp)
	and_m	$26, $25, $f11
	add_s	$25, $24, $26
	c_olt_s	$zero, $25
	lw	$f8, 148($sp)
	move	$8, $f8
	movf	$8, $zero, $fcc0
	lw	$f15, 280($sp)
	lw	$f17, 128($sp)
.trax_main.43:
	move	$26, $f15
	movz	$26, $f17, $8
	.loc	8 32 10	#@in 50
	bnez	$26, .trax_main.45
	sw	$f17, 128($sp)
.trax_main.44:
	move	$8, $5
	lw	$f6, 252($sp)
	lw	$f25, 248($sp)
	lw	$f26, 140($sp)
	lw	$f30, 276($sp)
	j	.trax_main.212
	sw	$f15, 280($sp)
.trax_main.45:
	lw	$7, 220($sp)
	FPINV	$24, $7
	lw	$16, 4($sp)
	FPINV	$25, $16
	lw	$f23, 40($sp)
	FPINV	$26, $f23
	c_olt_s	$24, $zero
	lw	$1, 92($sp)
	lw	$f17, 128($sp)
	move	$27, $f17
	movt	$27, $1, $fcc0
	c_olt_s	$25, $zero
	lw	$7, 92($sp)
	move	$1, $f17
	movt	$1, $7, $fcc0
	c_olt_s	$26, $zero
	move	$2, $f17
	movt	$2, $7, $fcc0
	lw	$f2, 92($sp)
	subu	$3, $f2, $2
	lw	$f5, 256($sp)
	subu	$7, $f5, $1
	addu	$f2, $15, $3
	lw	$20, 260($sp)
	subu	$f0, $20, $27
	addu	$f3, $15, $7
	LOAD	$f2, $f2, 0
	addu	$f4, $15, $2
	addu	$f6, $15, $f0
	LOAD	$f3, $f3, 0
	addu	$f8, $15, $1
	LOAD	$f5, $f4, 0
	LOAD	$f4, $f6, 0
	addu	$f14, $15, $27
	LOAD	$f12, $f8, 1
	LOAD	$f17, $f14, 2
	sub_s	$f2, $f2, $13
	sub_s	$f3, $f3, $f20
	sub_s	$f13, $f5, $13
	sub_s	$f4, $f4, $f22
	mul_s	$f5, $f2, $26
	sub_s	$f2, $f12, $f20
	mul_s	$f3, $f3, $25
	sub_s	$8, $f17, $f22
	mul_s	$f17, $f13, $26
	mul_s	$f9, $f4, $24
	mul_s	$f4, $f5, $f18
	mul_s	$f2, $f2, $25
	mul_s	$f3, $f3, $f18
	mul_s	$8, $8, $24
	FPMAX	$f6, $f17, $zero
	mul_s	$f5, $f9, $f18
	FPMIN	$f7, $f4, $5
	FPMAX	$f2, $f2, $f6
	FPMIN	$f6, $f3, $f7
	FPMAX	$f4, $8, $f2
	FPMIN	$f6, $f5, $f6
	.loc	10 87 12	#@in 60
	c_ole_s	$f4, $f6
	bc1t	.trax_main.47.d
	.loc	6 10 17	#@in 50
	c_ole_s	$5, $f4
.trax_main.46:
	move	$8, $5
	lw	$f6, 252($sp)
	lw	$f25, 248($sp)
	lw	$f26, 140($sp)
	lw	$f30, 276($sp)
	.loc	10 87 12	#@in 60
	j	.trax_main.212
	sw	$f15, 280($sp)
.trax_main.47:
	.loc	6 10 17	#@in 50
	c_ole_s	$5, $f4
.trax_main.47.d:
	bc1f	.trax_main.49
	move	$8, $5
.trax_main.48:
	lw	$f6, 252($sp)
	lw	$f25, 248($sp)
	lw	$f26, 140($sp)
	lw	$f30, 276($sp)
	j	.trax_main.212
	sw	$f15, 280($sp)
.trax_main.49:
	.loc	11 48 12	#@in 61
	div_s	$f3, $6, $4
	.loc	11 48 12	#@in 62
	div_s	$f10, $f1, $4
	FPINV	$f4, $4
	.loc	8 44 17	#@in 50
	addiu	$f5, $sp, 372
	.loc	8 45 17	#@in 50
	addiu	$19, $sp, 628
	move	$8, $5
	lw	$4, 128($sp)
	lw	$20, 128($sp)
	lw	$f30, 276($sp)
.trax_main.50:
	sll	$f14, $4, 3
	.loc	8 35 20	#@in 50
	addu	$f14, $15, $f14
	.loc	8 36 21	#@in 50
	LOAD	$f7, $f14, 6
	.loc	8 38 21	#@in 50
	bgez	$f7, .trax_main.58
	LOAD	$21, $f14, 7
.trax_main.51:
	sll	$4, $21, 3
	.loc	8 39 42	#@in 50
	addu	$f7, $15, $4
	.loc	10 71 59	#@in 64
	addu	$f1, $f7, $3
	.loc	10 72 63	#@in 64
	addu	$4, $f7, $7
	.loc	10 71 59	#@in 64
	LOAD	$f12, $f1, 0
	.loc	10 71 17	#@in 64
	addu	$6, $f7, $2
	.loc	10 73 63	#@in 64
	addu	$23, $f7, $f0
	.loc	10 72 63	#@in 64
	LOAD	$f17, $4, 0
	addu	$22, $f7, $1
	.loc	10 71 17	#@in 64
	LOAD	$f9, $6, 0
	.loc	10 73 63	#@in 64
	LOAD	$f13, $23, 0
	LOAD	$f2, $f1, 8
	addu	$f14, $f7, $27
	.loc	10 72 17	#@in 64
	LOAD	$f8, $22, 1
	LOAD	$f1, $4, 8
	.loc	10 73 17	#@in 64
	LOAD	$4, $f14, 2
	.loc	10 71 59	#@in 64
	sub_s	$16, $f12, $13
	LOAD	$f7, $6, 8
	LOAD	$6, $23, 8
	.loc	10 72 63	#@in 64
	sub_s	$23, $f17, $f20
	LOAD	$f12, $22, 9
	.loc	10 71 17	#@in 64
	sub_s	$f6, $f9, $13
	.loc	10 73 63	#@in 64
	sub_s	$f13, $f13, $f22
	.loc	10 71 58	#@in 64
	mul_s	$f21, $16, $26
	LOAD	$f17, $f14, 10
	sub_s	$fp, $f2, $13
	.loc	10 72 17	#@in 64
	sub_s	$f2, $f8, $f20
	.loc	10 72 62	#@in 64
	mul_s	$f28, $23, $25
	sub_s	$23, $f1, $f20
	.loc	10 73 17	#@in 64
	sub_s	$f9, $4, $f22
	.loc	10 71 16	#@in 64
	mul_s	$f14, $f6, $26
	.loc	10 73 62	#@in 64
	mul_s	$22, $f13, $24
	mul_s	$f27, $f21, $f18
	sub_s	$f7, $f7, $13
	sub_s	$f13, $6, $f22
	mul_s	$f8, $fp, $26
	.loc	10 72 16	#@in 64
	mul_s	$4, $f2, $25
	mul_s	$f1, $f28, $f18
	sub_s	$f2, $f12, $f20
	mul_s	$f12, $23, $25
	.loc	10 73 16	#@in 64
	mul_s	$6, $f9, $24
	FPMAX	$f6, $f14, $zero
	mul_s	$f9, $22, $f18
	.loc	10 76 28	#@in 64
	FPMIN	$16, $f27, $8
	sub_s	$f14, $f17, $f22
	mul_s	$f7, $f7, $26
	mul_s	$f13, $f13, $24
	mul_s	$f17, $f8, $f18
	.loc	10 75 20	#@in 64
	FPMAX	$f6, $4, $f6
	.loc	10 76 20	#@in 64
	FPMIN	$f8, $f1, $16
	mul_s	$4, $f2, $25
	mul_s	$f1, $f12, $f18
	.loc	10 75 12	#@in 64
	FPMAX	$6, $6, $f6
	.loc	10 76 12	#@in 64
	FPMIN	$f8, $f9, $f8
	mul_s	$f2, $f14, $24
	FPMAX	$f7, $f7, $zero
	mul_s	$f6, $f13, $f18
	FPMIN	$f9, $f17, $8
	c_ole_s	$6, $f8
	FPMAX	$4, $4, $f7
	FPMIN	$f1, $f1, $f9
	movf	$6, $5, $fcc0
	FPMAX	$f7, $f2, $4
	FPMIN	$4, $f6, $f1
	c_ole_s	$f7, $4
	movf	$f7, $5, $fcc0
	.loc	6 10 17	#@in 50
	c_olt_s	$6, $5
	bc1f	.trax_main.55
	addiu	$4, $21, 1
.trax_main.52:
	c_olt_s	$f7, $5
	bc1t	.trax_main.54.d
	c_ole_s	$6, $f7
.trax_main.53:
	j	.trax_main.50
	move	$4, $21
.trax_main.54:
	c_ole_s	$6, $f7
.trax_main.54.d:
	sll	$f1, $20, 2
	move	$f2, $21
	movt	$f2, $4, $fcc0
	.loc	8 44 17	#@in 50
	addu	$f6, $f5, $f1
	sw	$f2, 0($f6)
	movt	$6, $f7, $fcc0
	.loc	8 45 17	#@in 50
	addu	$f1, $19, $f1
	sw	$6, 0($f1)
	movt	$4, $21, $fcc0
	.loc	8 47 17	#@in 50
	j	.trax_main.50
	addiu	$20, $20, 1
.trax_main.55:
	.loc	6 10 17	#@in 50
	c_olt_s	$f7, $5
	bc1t	.trax_main.50
	nop
	j	.trax_main.104
	nop
.trax_main.58:
	.loc	7 262 25	#@in 65
	blez	$f7, .trax_main.104
	nop
.trax_main.59:
	lw	$f9, 128($sp)
.trax_main.61:
	.loc	7 184 46	#@in 67
	addu	$f2, $21, $9
	.loc	7 187 57	#@in 67
	LOAD	$6, $f2, 6
	.loc	7 186 57	#@in 67
	LOAD	$f1, $f2, 3
	.loc	7 184 14	#@in 67
	addu	$f13, $21, $11
	.loc	7 184 30	#@in 67
	addu	$23, $21, $10
	.loc	7 187 17	#@in 67
	LOAD	$f17, $f13, 6
	.loc	7 186 37	#@in 67
	LOAD	$f8, $23, 3
	.loc	7 187 37	#@in 67
	LOAD	$f6, $23, 6
	.loc	7 186 17	#@in 67
	LOAD	$4, $f13, 3
	.loc	7 197 52	#@in 67
	sub_s	$f14, $6, $14
	.loc	7 196 52	#@in 67
	sub_s	$f12, $f1, $14
	.loc	7 197 16	#@in 67
	sub_s	$6, $f17, $f19
	.loc	7 200 21	#@in 67
	mul_s	$f1, $f3, $f14
	.loc	7 196 34	#@in 67
	sub_s	$f8, $f8, $12
	.loc	7 199 43	#@in 67
	mul_s	$16, $f10, $f12
	.loc	7 197 34	#@in 67
	sub_s	$f6, $f6, $12
	.loc	7 200 43	#@in 67
	mul_s	$22, $f10, $f14
	.loc	7 196 16	#@in 67
	sub_s	$4, $4, $f19
	.loc	7 199 21	#@in 67
	mul_s	$fp, $f3, $f12
	.loc	7 200 16	#@in 67
	sub_s	$f17, $6, $f1
	.loc	7 199 38	#@in 67
	sub_s	$f1, $f8, $16
	.loc	7 200 38	#@in 67
	sub_s	$22, $f6, $22
	.loc	7 199 16	#@in 67
	sub_s	$6, $4, $fp
	.loc	7 143 15	#@in 68
	mul_s	$f21, $f17, $f1
	.loc	7 143 23	#@in 68
	mul_s	$fp, $22, $6
	.loc	7 143 15	#@in 68
	sub_s	$4, $f21, $fp
	.loc	7 144 23	#@in 68
	c_eq_s	$4, $zero
	bc1f	.trax_main.64
	nop
.trax_main.63:
	.loc	7 133 16	#@in 69
	mul_s	$4, $f16, $f17
	.loc	7 133 34	#@in 69
	mul_s	$f6, $f16, $f1
	.loc	7 133 16	#@in 70
	mul_s	$f8, $f16, $22
	.loc	7 133 34	#@in 70
	mul_s	$f27, $f16, $6
	.loc	7 134 22	#@in 69
	sub_s	$16, $4, $f17
	.loc	7 134 42	#@in 69
	sub_s	$f23, $f6, $f1
	.loc	7 134 22	#@in 70
	sub_s	$f24, $f8, $22
	.loc	7 134 42	#@in 70
	sub_s	$f25, $f27, $6
	.loc	7 134 16	#@in 69
	sub_s	$4, $4, $16
	.loc	7 134 36	#@in 69
	sub_s	$f6, $f6, $f23
	.loc	7 134 16	#@in 70
	sub_s	$f8, $f8, $f24
	.loc	7 134 36	#@in 70
	sub_s	$f29, $f27, $f25
	.loc	7 135 16	#@in 69
	sub_s	$f23, $f17, $4
	.loc	7 136 29	#@in 69
	mul_s	$16, $4, $f6
	.loc	7 135 16	#@in 70
	sub_s	$f27, $22, $f8
	.loc	7 136 29	#@in 70
	mul_s	$f24, $f8, $f29
	.loc	7 135 29	#@in 69
	sub_s	$f28, $f1, $f6
	.loc	7 136 25	#@in 69
	sub_s	$16, $f21, $16
	.loc	7 136 40	#@in 69
	mul_s	$f21, $f23, $f6
	.loc	7 135 29	#@in 70
	sub_s	$f6, $6, $f29
	.loc	7 136 25	#@in 70
	sub_s	$f24, $fp, $f24
	.loc	7 136 40	#@in 70
	mul_s	$f25, $f27, $f29
	.loc	7 136 24	#@in 69
	sub_s	$16, $16, $f21
	.loc	7 136 51	#@in 69
	mul_s	$fp, $4, $f28
	.loc	7 136 24	#@in 70
	sub_s	$4, $f24, $f25
	.loc	7 136 51	#@in 70
	mul_s	$f21, $f8, $f6
	.loc	7 136 12	#@in 69
	mul_s	$f8, $f23, $f28
	.loc	7 136 23	#@in 69
	sub_s	$16, $16, $fp
	.loc	7 136 12	#@in 70
	mul_s	$f6, $f27, $f6
	.loc	7 136 23	#@in 70
	sub_s	$4, $4, $f21
	.loc	7 136 12	#@in 69
	sub_s	$f8, $f8, $16
	.loc	7 136 12	#@in 70
	sub_s	$4, $f6, $4
	.loc	7 145 13	#@in 68
	sub_s	$4, $f8, $4
.trax_main.64:
	.loc	7 185 57	#@in 67
	LOAD	$f8, $f2, 0
	.loc	7 185 17	#@in 67
	LOAD	$f2, $f13, 0
	.loc	7 185 37	#@in 67
	LOAD	$f6, $23, 0
	.loc	7 195 52	#@in 67
	sub_s	$f13, $f8, $14
	.loc	7 195 16	#@in 67
	sub_s	$f2, $f2, $f19
	.loc	7 198 21	#@in 67
	mul_s	$f8, $f3, $f13
	.loc	7 195 34	#@in 67
	sub_s	$f6, $f6, $12
	.loc	7 198 43	#@in 67
	mul_s	$16, $f10, $f13
	.loc	7 198 16	#@in 67
	sub_s	$23, $f2, $f8
	.loc	7 198 38	#@in 67
	sub_s	$fp, $f6, $16
	.loc	7 143 15	#@in 71
	mul_s	$f23, $23, $22
	.loc	7 143 23	#@in 71
	mul_s	$f21, $fp, $f17
	.loc	7 143 15	#@in 71
	sub_s	$f2, $f23, $f21
	.loc	7 144 23	#@in 71
	c_eq_s	$f2, $zero
	bc1f	.trax_main.67
	nop
.trax_main.66:
	.loc	7 133 16	#@in 72
	mul_s	$f2, $f16, $23
	mul_s	$f6, $f16, $22
	.loc	7 133 16	#@in 73
	mul_s	$f8, $f16, $fp
	mul_s	$f27, $f16, $f17
	.loc	7 134 22	#@in 72
	sub_s	$16, $f2, $23
	sub_s	$f24, $f6, $22
	.loc	7 134 22	#@in 73
	sub_s	$f25, $f8, $fp
	sub_s	$f26, $f27, $f17
	.loc	7 134 16	#@in 72
	sub_s	$f2, $f2, $16
	sub_s	$f6, $f6, $f24
	.loc	7 134 16	#@in 73
	sub_s	$f8, $f8, $f25
	sub_s	$f31, $f27, $f26
	.loc	7 135 16	#@in 72
	sub_s	$f27, $23, $f2
	.loc	7 136 29	#@in 72
	mul_s	$16, $f2, $f6
	.loc	7 135 16	#@in 73
	sub_s	$f28, $fp, $f8
	.loc	7 136 29	#@in 73
	mul_s	$f24, $f8, $f31
	sub_s	$22, $22, $f6
	.loc	7 136 25	#@in 72
	sub_s	$16, $f23, $16
	.loc	7 136 40	#@in 72
	mul_s	$f23, $f27, $f6
	sub_s	$f6, $f17, $f31
	.loc	7 136 25	#@in 73
	sub_s	$f21, $f21, $f24
	.loc	7 136 40	#@in 73
	mul_s	$f24, $f28, $f31
	.loc	7 136 24	#@in 72
	sub_s	$f17, $16, $f23
	.loc	7 136 51	#@in 72
	mul_s	$16, $f2, $22
	.loc	7 136 24	#@in 73
	sub_s	$f2, $f21, $f24
	.loc	7 136 51	#@in 73
	mul_s	$f21, $f8, $f6
	.loc	7 136 12	#@in 72
	mul_s	$f8, $f27, $22
	.loc	7 136 23	#@in 72
	sub_s	$f17, $f17, $16
	.loc	7 136 12	#@in 73
	mul_s	$f6, $f28, $f6
	.loc	7 136 23	#@in 73
	sub_s	$f2, $f2, $f21
	.loc	7 136 12	#@in 72
	sub_s	$f8, $f8, $f17
	.loc	7 136 12	#@in 73
	sub_s	$f2, $f6, $f2
	.loc	7 145 13	#@in 71
	sub_s	$f2, $f8, $f2
.trax_main.67:
	.loc	7 143 15	#@in 74
	mul_s	$f21, $6, $fp
	.loc	7 143 23	#@in 74
	mul_s	$22, $f1, $23
	.loc	7 143 15	#@in 74
	sub_s	$f17, $f21, $22
	.loc	7 144 23	#@in 74
	c_eq_s	$f17, $zero
	bc1f	.trax_main.70.d
	.loc	7 204 14	#@in 67
	c_olt_s	$4, $zero
.trax_main.69:
	mul_s	$f6, $f16, $6
	mul_s	$f17, $f16, $fp
	mul_s	$f28, $f16, $f1
	mul_s	$f26, $f16, $23
	sub_s	$f8, $f6, $6
	sub_s	$16, $f17, $fp
	sub_s	$f23, $f28, $f1
	sub_s	$f31, $f26, $23
	sub_s	$f8, $f6, $f8
	sub_s	$f6, $f17, $16
	sub_s	$f17, $f28, $f23
	sub_s	$f31, $f26, $f31
	sub_s	$6, $6, $f8
	.loc	7 136 29	#@in 75
	mul_s	$16, $f8, $f6
	sub_s	$f1, $f1, $f17
	.loc	7 136 29	#@in 76
	mul_s	$f23, $f17, $f31
	sub_s	$fp, $fp, $f6
	.loc	7 136 25	#@in 75
	sub_s	$16, $f21, $16
	.loc	7 136 40	#@in 75
	mul_s	$f21, $6, $f6
	sub_s	$f6, $23, $f31
	.loc	7 136 25	#@in 76
	sub_s	$23, $22, $f23
	.loc	7 136 40	#@in 76
	mul_s	$f23, $f1, $f31
	.loc	7 136 24	#@in 75
	sub_s	$16, $16, $f21
	.loc	7 136 51	#@in 75
	mul_s	$22, $f8, $fp
	.loc	7 136 24	#@in 76
	sub_s	$f8, $23, $f23
	.loc	7 136 51	#@in 76
	mul_s	$23, $f17, $f6
	.loc	7 136 12	#@in 75
	mul_s	$f17, $6, $fp
	.loc	7 136 23	#@in 75
	sub_s	$6, $16, $22
	.loc	7 136 12	#@in 76
	mul_s	$f1, $f1, $f6
	.loc	7 136 23	#@in 76
	sub_s	$f6, $f8, $23
	.loc	7 136 12	#@in 75
	sub_s	$6, $f17, $6
	.loc	7 136 12	#@in 76
	sub_s	$f1, $f1, $f6
	.loc	7 145 13	#@in 74
	sub_s	$f17, $6, $f1
.trax_main.70:
	.loc	7 204 14	#@in 67
	c_olt_s	$4, $zero
.trax_main.70.d:
	bc1t	.trax_main.77.d
	.loc	7 204 52	#@in 67
	c_olt_s	$zero, $4
.trax_main.72:
	.loc	7 204 26	#@in 67
	c_olt_s	$f2, $zero
	bc1t	.trax_main.77.d
	.loc	7 204 52	#@in 67
	c_olt_s	$zero, $4
.trax_main.74:
	.loc	7 204 38	#@in 67
	c_olt_s	$f17, $zero
	bc1f	.trax_main.84.d
	.loc	7 206 17	#@in 67
	add_s	$f1, $4, $f2
.trax_main.77:
	.loc	7 204 52	#@in 67
	c_olt_s	$zero, $4
.trax_main.77.d:
	bc1f	.trax_main.79.d
	.loc	7 204 64	#@in 67
	c_olt_s	$zero, $f2
.trax_main.78:
	lw	$4, 128($sp)
	move	$6, $5
	lw	$f1, 128($sp)
	.loc	7 204 52	#@in 67
	j	.trax_main.97
	lw	$f2, 128($sp)
.trax_main.79:
	.loc	7 204 64	#@in 67
	c_olt_s	$zero, $f2
.trax_main.79.d:
	bc1f	.trax_main.81.d
	.loc	7 204 76	#@in 67
	c_olt_s	$zero, $f17
.trax_main.80:
	lw	$4, 128($sp)
	move	$6, $5
	lw	$f1, 128($sp)
	.loc	7 204 64	#@in 67
	j	.trax_main.97
	lw	$f2, 128($sp)
.trax_main.81:
	.loc	7 204 76	#@in 67
	c_olt_s	$zero, $f17
.trax_main.81.d:
	bc1f	.trax_main.84.d
	.loc	7 206 17	#@in 67
	add_s	$f1, $4, $f2
.trax_main.82:
	lw	$4, 128($sp)
	move	$6, $5
	lw	$f1, 128($sp)
	.loc	7 204 76	#@in 67
	j	.trax_main.97
	lw	$f2, 128($sp)
.trax_main.84:
	.loc	7 206 17	#@in 67
	add_s	$f1, $4, $f2
.trax_main.84.d:
	add_s	$6, $f1, $f17
	.loc	7 207 11	#@in 67
	and_m	$f1, $6, $f11
	.loc	7 207 24	#@in 67
	c_olt_s	$zero, $f1
	bc1t	.trax_main.86.d
	mul_s	$f6, $f4, $f13
.trax_main.85:
	lw	$4, 128($sp)
	move	$6, $5
	lw	$f1, 128($sp)
	j	.trax_main.97
	lw	$f2, 128($sp)
.trax_main.86:
	mul_s	$f6, $f4, $f13
.trax_main.86.d:
	mul_s	$f8, $f4, $f12
	mul_s	$f6, $4, $f6
	mul_s	$f8, $f2, $f8
	mul_s	$f1, $f4, $f14
	add_s	$f6, $f6, $f8
	mul_s	$f8, $f17, $f1
	.loc	7 211 16	#@in 67
	c_olt_s	$6, $zero
	bc1f	.trax_main.89
	add_s	$f1, $f6, $f8
.trax_main.87:
	.loc	7 211 29	#@in 67
	neg_s	$f1, $f1
.trax_main.89:
	.loc	7 212 16	#@in 67
	c_olt_s	$6, $zero
	bc1f	.trax_main.92
	move	$f6, $6
.trax_main.91:
	.loc	7 212 29	#@in 67
	neg_s	$f6, $6
.trax_main.92:
	mul_s	$f8, $zero, $f6
	.loc	7 213 16	#@in 67
	c_olt_s	$f8, $f1
	bc1t	.trax_main.94.d
	.loc	7 213 35	#@in 67
	mul_s	$f6, $8, $f6
.trax_main.93:
	lw	$4, 128($sp)
	move	$6, $5
	lw	$f1, 128($sp)
	.loc	7 213 16	#@in 67
	j	.trax_main.97
	lw	$f2, 128($sp)
.trax_main.94:
	.loc	7 213 35	#@in 67
	mul_s	$f6, $8, $f6
.trax_main.94.d:
	c_ole_s	$f1, $f6
	bc1t	.trax_main.96.d
	FPINV	$f1, $6
.trax_main.95:
	lw	$4, 128($sp)
	move	$6, $5
	lw	$f1, 128($sp)
	j	.trax_main.97
	lw	$f2, 128($sp)
.trax_main.96:
	FPINV	$f1, $6
.trax_main.96.d:
	mul_s	$f13, $f4, $f13
	mul_s	$6, $f4, $f12
	mul_s	$f12, $4, $f13
	mul_s	$f13, $f2, $6
	mul_s	$f14, $f4, $f14
	add_s	$f12, $f12, $f13
	mul_s	$f13, $f17, $f14
	add_s	$f12, $f12, $f13
	.loc	7 216 15	#@in 67
	mul_s	$6, $f12, $f1
	.loc	7 232 12	#@in 67
	mul_s	$4, $4, $f1
	.loc	7 233 12	#@in 67
	mul_s	$f2, $f2, $f1
	.loc	7 234 12	#@in 67
	mul_s	$f1, $f17, $f1
.trax_main.97:
	.loc	7 265 17	#@in 65
	c_olt_s	$6, $8
	bc1f	.trax_main.100
	nop
.trax_main.99:
	move	$8, $6
	move	$f30, $21
.trax_main.100:
	addiu	$f9, $f9, 1
	.loc	7 262 25	#@in 65
	bne	$f9, $f7, .trax_main.61
	addiu	$21, $21, 11
.trax_main.104:
	.loc	8 63 23	#@in 50
	bnez	$20, .trax_main.106.d
	sll	$f7, $20, 2
.trax_main.105:
	lw	$f6, 252($sp)
	lw	$f25, 248($sp)
	lw	$f26, 140($sp)
	j	.trax_main.212
	sw	$f15, 280($sp)
.trax_main.106:
	sll	$f7, $20, 2
.trax_main.106.d:
	addu	$f12, $19, $f7
	.loc	8 66 17	#@in 50
	lw	$f12, -4($f12)
	.loc	8 66 31	#@in 50
	c_olt_s	$f12, $8
	bc1f	.trax_main.104
	addiu	$20, $20, -1
.trax_main.107:
	addu	$f12, $f5, $f7
	.loc	8 69 9	#@in 50
	j	.trax_main.50
	.loc	8 69 16	#@in 50
	lw	$4, -4($f12)
.trax_main.109:
	lw	$f15, 280($sp)
	sw	$22, 0($sp)
	.loc	7 95 12	#@in 78
	c_ole_s	$27, $25
	bc1t	.trax_main.111
	sw	$f23, 40($sp)
.trax_main.110:
	j	.trax_main.114
	lw	$f0, 220($sp)
.trax_main.111:
	lw	$3, 220($sp)
	.loc	7 94 58	#@in 79
	and_m	$8, $3, $f11
	.loc	7 95 12	#@in 78
	c_ole_s	$8, $25
	bc1f	.trax_main.113
	nop
.trax_main.112:
	lw	$f1, 224($sp)
	j	.trax_main.115
	lw	$f19, 128($sp)
.trax_main.113:
	lw	$f0, 220($sp)
.trax_main.114:
	lw	$f0, 220($sp)
	and_m	$10, $f0, $f11
	c_ole_s	$10, $27
	lw	$f1, 224($sp)
	lw	$f8, 148($sp)
	move	$f19, $f1
	movt	$f19, $f8, $fcc0
.trax_main.115:
	lw	$f1, 224($sp)
	.loc	7 96 12	#@in 78
	bne	$f19, $f1, .trax_main.117.d
	addiu	$f12, $f19, 1
.trax_main.116:
	lw	$f1, 224($sp)
	j	.trax_main.118
	lw	$f12, 128($sp)
.trax_main.117:
	addiu	$f12, $f19, 1
.trax_main.117.d:
	lw	$f1, 224($sp)
.trax_main.118:
	lw	$f1, 224($sp)
	.loc	7 97 12	#@in 78
	bne	$f12, $f1, .trax_main.120
	nop
.trax_main.119:
	j	.trax_main.121
	lw	$24, 128($sp)
.trax_main.120:
	addiu	$24, $f12, 1
.trax_main.121:
	.loc	7 89 59	#@in 80
	bnez	$f19, .trax_main.123.d
	xori	$1, $f19, 1
.trax_main.122:
	j	.trax_main.124
	lw	$8, 40($sp)
.trax_main.123:
	xori	$1, $f19, 1
.trax_main.123.d:
	lw	$f17, 220($sp)
	lw	$16, 4($sp)
	move	$8, $f17
	movz	$8, $16, $1
.trax_main.124:
	c_olt_s	$8, $zero
	move	$26, $f12
	movt	$26, $24, $fcc0
	.loc	7 89 59	#@in 81
	bnez	$26, .trax_main.126.d
	xori	$6, $26, 1
.trax_main.125:
	j	.trax_main.127
	lw	$12, 40($sp)
.trax_main.126:
	xori	$6, $26, 1
.trax_main.126.d:
	lw	$9, 220($sp)
	lw	$16, 4($sp)
	move	$12, $9
	movz	$12, $16, $6
.trax_main.127:
	c_olt_s	$8, $zero
	movt	$24, $f12, $fcc0
	.loc	7 89 59	#@in 82
	bnez	$24, .trax_main.129.d
	xori	$f3, $24, 1
.trax_main.128:
	j	.trax_main.130
	lw	$2, 40($sp)
.trax_main.129:
	xori	$f3, $24, 1
.trax_main.129.d:
	lw	$9, 220($sp)
	lw	$16, 4($sp)
	move	$2, $9
	movz	$2, $16, $f3
.trax_main.130:
	.loc	7 89 59	#@in 83
	beqz	$26, .trax_main.133
	move	$9, $13
.trax_main.132:
	xori	$f6, $26, 1
	move	$9, $f22
	movz	$9, $f20, $f6
.trax_main.133:
	.loc	7 89 59	#@in 84
	beqz	$24, .trax_main.136
	move	$14, $13
.trax_main.135:
	xori	$f9, $24, 1
	move	$14, $f22
	movz	$14, $f20, $f9
.trax_main.136:
	.loc	7 89 59	#@in 85
	beqz	$f19, .trax_main.139
	move	$1, $13
.trax_main.138:
	xori	$f12, $f19, 1
	move	$1, $f22
	movz	$1, $f20, $f12
.trax_main.139:
	.loc	10 31 16	#@in 87
	sub_s	$f12, $13, $13
	.loc	10 31 38	#@in 87
	sub_s	$f14, $f20, $f20
	.loc	10 31 60	#@in 87
	sub_s	$f13, $f22, $f22
	add_s	$f17, $f12, $f14
	lw	$f14, 40($sp)
	lw	$f23, 40($sp)
	.loc	10 31 82	#@in 87
	sub_s	$f14, $f23, $f14
	add_s	$f17, $f17, $f13
	lw	$10, 4($sp)
	lw	$16, 4($sp)
	.loc	10 31 104	#@in 87
	sub_s	$f13, $16, $10
	add_s	$f14, $f17, $f14
	lw	$3, 220($sp)
	lw	$4, 220($sp)
	.loc	10 31 126	#@in 87
	sub_s	$f17, $4, $3
	add_s	$f13, $f14, $f13
	add_s	$f13, $f13, $f17
	.loc	10 32 12	#@in 87
	c_eq_s	$f13, $zero
	bc1t	.trax_main.141.d
	.loc	10 32 25	#@in 87
	add_s	$f14, $25, $27
.trax_main.140:
	lw	$f13, 128($sp)
	.loc	10 32 12	#@in 87
	j	.trax_main.142
	lw	$f17, 128($sp)
.trax_main.141:
	.loc	10 32 25	#@in 87
	add_s	$f14, $25, $27
.trax_main.141.d:
	lw	$f3, 220($sp)
	and_m	$f17, $f3, $f11
	add_s	$f17, $f14, $f17
	c_olt_s	$zero, $f17
	lw	$f8, 148($sp)
	move	$f13, $f8
	movf	$f13, $zero, $fcc0
	lw	$f17, 128($sp)
.trax_main.142:
	lw	$f17, 128($sp)
	movn	$f17, $f15, $f13
	.loc	8 32 10	#@in 77
	bnez	$f17, .trax_main.144
	sw	$f15, 280($sp)
.trax_main.143:
	move	$8, $5
	lw	$f6, 252($sp)
	lw	$f25, 248($sp)
	lw	$f26, 140($sp)
	j	.trax_main.212
	lw	$f30, 276($sp)
.trax_main.144:
	lw	$f12, 220($sp)
	FPINV	$f15, $f12
	lw	$16, 4($sp)
	FPINV	$10, $16
	lw	$f23, 40($sp)
	FPINV	$f3, $f23
	c_olt_s	$f15, $zero
	lw	$6, 92($sp)
	lw	$f17, 128($sp)
	move	$f4, $f17
	movt	$f4, $6, $fcc0
	c_olt_s	$10, $zero
	move	$f0, $f17
	movt	$f0, $6, $fcc0
	c_olt_s	$f3, $zero
	move	$7, $f17
	movt	$7, $6, $fcc0
	subu	$11, $6, $7
	lw	$f5, 256($sp)
	subu	$25, $f5, $f0
	.loc	10 71 59	#@in 89
	addu	$f8, $15, $11
	lw	$20, 260($sp)
	subu	$3, $20, $f4
	.loc	10 72 63	#@in 89
	addu	$f14, $15, $25
	.loc	10 71 59	#@in 89
	LOAD	$f10, $f8, 0
	.loc	10 71 17	#@in 89
	addu	$4, $15, $7
	.loc	10 73 63	#@in 89
	addu	$f1, $15, $3
	.loc	10 72 63	#@in 89
	LOAD	$f17, $f14, 0
	addu	$27, $15, $f0
	.loc	10 71 17	#@in 89
	LOAD	$6, $4, 0
	.loc	10 73 63	#@in 89
	LOAD	$f1, $f1, 0
	addu	$f2, $15, $f4
	.loc	10 72 17	#@in 89
	LOAD	$4, $27, 1
	.loc	10 73 17	#@in 89
	LOAD	$27, $f2, 2
	.loc	10 71 59	#@in 89
	sub_s	$f5, $f10, $13
	.loc	10 72 63	#@in 89
	sub_s	$f2, $f17, $f20
	.loc	10 71 17	#@in 89
	sub_s	$6, $6, $13
	.loc	10 73 63	#@in 89
	sub_s	$f1, $f1, $f22
	.loc	10 71 58	#@in 89
	mul_s	$f5, $f5, $f3
	.loc	10 72 17	#@in 89
	sub_s	$4, $4, $f20
	.loc	10 72 62	#@in 89
	mul_s	$f2, $f2, $10
	.loc	10 73 17	#@in 89
	sub_s	$27, $27, $f22
	.loc	10 71 16	#@in 89
	mul_s	$6, $6, $f3
	.loc	10 73 62	#@in 89
	mul_s	$f1, $f1, $f15
	mul_s	$f5, $f5, $f18
	.loc	10 72 16	#@in 89
	mul_s	$4, $4, $10
	mul_s	$f2, $f2, $f18
	.loc	10 73 16	#@in 89
	mul_s	$27, $27, $f15
	FPMAX	$f6, $6, $zero
	mul_s	$6, $f1, $f18
	FPMIN	$f1, $f5, $5
	.loc	10 75 20	#@in 89
	FPMAX	$4, $4, $f6
	.loc	10 76 20	#@in 89
	FPMIN	$f1, $f2, $f1
	.loc	10 75 12	#@in 89
	FPMAX	$27, $27, $4
	.loc	10 76 12	#@in 89
	FPMIN	$4, $6, $f1
	.loc	10 87 12	#@in 88
	c_ole_s	$27, $4
	bc1t	.trax_main.146.d
	.loc	6 10 17	#@in 77
	c_ole_s	$5, $27
.trax_main.145:
	move	$8, $5
	lw	$f6, 252($sp)
	lw	$f25, 248($sp)
	lw	$f26, 140($sp)
	.loc	10 87 12	#@in 88
	j	.trax_main.212
	lw	$f30, 276($sp)
.trax_main.146:
	.loc	6 10 17	#@in 77
	c_ole_s	$5, $27
.trax_main.146.d:
	bc1f	.trax_main.148.d
	.loc	11 48 12	#@in 90
	div_s	$12, $12, $8
.trax_main.147:
	move	$8, $5
	lw	$f6, 252($sp)
	lw	$f25, 248($sp)
	lw	$f26, 140($sp)
	.loc	6 10 17	#@in 77
	j	.trax_main.212
	lw	$f30, 276($sp)
.trax_main.148:
	.loc	11 48 12	#@in 90
	div_s	$12, $12, $8
.trax_main.148.d:
	.loc	11 48 12	#@in 91
	div_s	$27, $2, $8
	FPINV	$2, $8
	.loc	8 44 17	#@in 77
	addiu	$f5, $sp, 884
	.loc	8 45 17	#@in 77
	addiu	$f27, $sp, 1140
	move	$8, $5
	lw	$f12, 128($sp)
	lw	$f28, 128($sp)
	lw	$f30, 276($sp)
.trax_main.149:
	sll	$4, $f12, 3
.trax_main.149.d:
	.loc	8 35 20	#@in 77
	addu	$4, $15, $4
	.loc	8 36 21	#@in 77
	LOAD	$19, $4, 6
	.loc	8 38 21	#@in 77
	bgez	$19, .trax_main.157
	LOAD	$f10, $4, 7
.trax_main.150:
	sll	$4, $f10, 3
	.loc	8 39 42	#@in 77
	addu	$f7, $15, $4
	.loc	10 71 59	#@in 93
	addu	$f6, $f7, $11
	.loc	10 72 63	#@in 93
	addu	$f8, $f7, $25
	.loc	10 71 59	#@in 93
	LOAD	$f1, $f6, 0
	.loc	10 71 17	#@in 93
	addu	$f2, $f7, $7
	.loc	10 73 63	#@in 93
	addu	$19, $f7, $3
	.loc	10 72 63	#@in 93
	LOAD	$6, $f8, 0
	addu	$f14, $f7, $f0
	.loc	10 71 17	#@in 93
	LOAD	$4, $f2, 0
	.loc	10 73 63	#@in 93
	LOAD	$f12, $19, 0
	LOAD	$f9, $f6, 8
	addu	$f13, $f7, $f4
	.loc	10 72 17	#@in 93
	LOAD	$f7, $f14, 1
	LOAD	$f17, $f8, 8
	.loc	10 73 17	#@in 93
	LOAD	$f8, $f13, 2
	.loc	10 71 59	#@in 93
	sub_s	$20, $f1, $13
	LOAD	$f1, $f2, 8
	LOAD	$f2, $19, 8
	.loc	10 72 63	#@in 93
	sub_s	$19, $6, $f20
	LOAD	$6, $f14, 9
	.loc	10 71 17	#@in 93
	sub_s	$f6, $4, $13
	.loc	10 73 63	#@in 93
	sub_s	$16, $f12, $f22
	.loc	10 71 58	#@in 93
	mul_s	$20, $20, $f3
	LOAD	$4, $f13, 10
	sub_s	$f13, $f9, $13
	.loc	10 72 17	#@in 93
	sub_s	$f7, $f7, $f20
	.loc	10 72 62	#@in 93
	mul_s	$21, $19, $10
	sub_s	$f12, $f17, $f20
	.loc	10 73 17	#@in 93
	sub_s	$f14, $f8, $f22
	.loc	10 71 16	#@in 93
	mul_s	$f17, $f6, $f3
	.loc	10 73 62	#@in 93
	mul_s	$19, $16, $f15
	mul_s	$20, $20, $f18
	sub_s	$f8, $f1, $13
	sub_s	$f9, $f2, $f22
	mul_s	$f13, $f13, $f3
	.loc	10 72 16	#@in 93
	mul_s	$f1, $f7, $10
	mul_s	$f2, $21, $f18
	sub_s	$f7, $6, $f20
	mul_s	$f12, $f12, $10
	.loc	10 73 16	#@in 93
	mul_s	$6, $f14, $f15
	FPMAX	$f6, $f17, $zero
	mul_s	$f14, $19, $f18
	.loc	10 76 28	#@in 93
	FPMIN	$16, $20, $8
	sub_s	$f17, $4, $f22
	mul_s	$f8, $f8, $f3
	mul_s	$f9, $f9, $f15
	mul_s	$f13, $f13, $f18
	.loc	10 75 20	#@in 93
	FPMAX	$4, $f1, $f6
	.loc	10 76 20	#@in 93
	FPMIN	$f6, $f2, $16
	mul_s	$f1, $f7, $10
	mul_s	$f2, $f12, $f18
	.loc	10 75 12	#@in 93
	FPMAX	$4, $6, $4
	.loc	10 76 12	#@in 93
	FPMIN	$6, $f14, $f6
	mul_s	$f6, $f17, $f15
	FPMAX	$f8, $f8, $zero
	mul_s	$f7, $f9, $f18
	FPMIN	$f9, $f13, $8
	c_ole_s	$4, $6
	FPMAX	$f8, $f1, $f8
	FPMIN	$f1, $f2, $f9
	movf	$4, $5, $fcc0
	FPMAX	$6, $f6, $f8
	FPMIN	$f1, $f7, $f1
	c_ole_s	$6, $f1
	movf	$6, $5, $fcc0
	.loc	6 10 17	#@in 77
	c_olt_s	$4, $5
	bc1f	.trax_main.154
	addiu	$f12, $f10, 1
.trax_main.151:
	c_olt_s	$6, $5
	bc1t	.trax_main.153.d
	c_ole_s	$4, $6
.trax_main.152:
	j	.trax_main.149
	move	$f12, $f10
.trax_main.153:
	c_ole_s	$4, $6
.trax_main.153.d:
	sll	$f1, $f28, 2
	move	$f2, $f10
	movt	$f2, $f12, $fcc0
	.loc	8 44 17	#@in 77
	addu	$f6, $f5, $f1
	sw	$f2, 0($f6)
	movt	$4, $6, $fcc0
	.loc	8 45 17	#@in 77
	addu	$6, $f27, $f1
	sw	$4, 0($6)
	movt	$f12, $f10, $fcc0
	.loc	8 47 17	#@in 77
	j	.trax_main.149
	addiu	$f28, $f28, 1
.trax_main.154:
	.loc	6 10 17	#@in 77
	c_olt_s	$6, $5
	bc1t	.trax_main.149.d
	sll	$4, $f12, 3
.trax_main.156:
	lw	$f6, 252($sp)
	lw	$f25, 248($sp)
	j	.trax_main.207
	lw	$f26, 140($sp)
.trax_main.157:
	.loc	7 262 25	#@in 94
	blez	$19, .trax_main.159
	nop
.trax_main.158:
	j	.trax_main.160
	lw	$f7, 128($sp)
.trax_main.159:
	lw	$f6, 252($sp)
	lw	$f25, 248($sp)
	j	.trax_main.207
	lw	$f26, 140($sp)
.trax_main.160:
	.loc	7 184 30	#@in 96
	addu	$f8, $f10, $24
	.loc	7 184 46	#@in 96
	addu	$f9, $f10, $f19
	.loc	7 184 14	#@in 96
	addu	$f6, $f10, $26
	.loc	7 187 37	#@in 96
	LOAD	$6, $f8, 6
	.loc	7 185 37	#@in 96
	LOAD	$4, $f8, 0
	.loc	7 186 57	#@in 96
	LOAD	$f14, $f9, 3
	.loc	7 185 57	#@in 96
	LOAD	$f1, $f9, 0
	.loc	7 187 57	#@in 96
	LOAD	$f13, $f9, 6
	.loc	7 186 37	#@in 96
	LOAD	$f12, $f8, 3
	.loc	7 186 17	#@in 96
	LOAD	$f9, $f6, 3
	.loc	7 185 17	#@in 96
	LOAD	$f2, $f6, 0
	.loc	7 187 17	#@in 96
	LOAD	$f17, $f6, 6
	.loc	7 191 48	#@in 96
	sub_s	$f8, $6, $4
	.loc	7 191 96	#@in 96
	sub_s	$20, $f14, $f1
	.loc	7 191 59	#@in 96
	sub_s	$22, $f13, $f1
	.loc	7 191 85	#@in 96
	sub_s	$f6, $f12, $4
	.loc	7 191 74	#@in 96
	sub_s	$16, $f9, $f2
	.loc	7 191 37	#@in 96
	sub_s	$21, $f17, $f2
	.loc	5 31 15	#@in 97
	mul_s	$23, $f8, $20
	.loc	5 31 27	#@in 97
	mul_s	$fp, $22, $f6
	.loc	5 31 38	#@in 97
	mul_s	$22, $22, $16
	.loc	5 31 50	#@in 97
	mul_s	$f21, $21, $20
	.loc	5 31 15	#@in 97
	sub_s	$20, $23, $fp
	.loc	5 31 38	#@in 97
	sub_s	$22, $22, $f21
	.loc	5 31 61	#@in 97
	mul_s	$f6, $21, $f6
	.loc	5 31 73	#@in 97
	mul_s	$16, $f8, $16
	.loc	5 27 67	#@in 98
	mul_s	$f8, $20, $20
	.loc	5 27 79	#@in 98
	mul_s	$20, $22, $22
	.loc	5 31 61	#@in 97
	sub_s	$f6, $f6, $16
	.loc	5 27 67	#@in 98
	add_s	$f8, $f8, $20
	.loc	5 27 91	#@in 98
	mul_s	$f6, $f6, $f6
	.loc	5 27 67	#@in 98
	add_s	$f6, $f8, $f6
	.loc	7 192 29	#@in 96
	c_eq_s	$f6, $zero
	bc1f	.trax_main.162.d
	.loc	7 197 52	#@in 96
	sub_s	$f13, $f13, $1
.trax_main.161:
	move	$f1, $5
	lw	$f6, 252($sp)
	lw	$f8, 128($sp)
	lw	$f9, 128($sp)
	lw	$f12, 128($sp)
	lw	$f25, 248($sp)
	.loc	7 192 29	#@in 96
	j	.trax_main.200
	lw	$f26, 140($sp)
.trax_main.162:
	.loc	7 197 52	#@in 96
	sub_s	$f13, $f13, $1
.trax_main.162.d:
	.loc	7 196 52	#@in 96
	sub_s	$f14, $f14, $1
	.loc	7 197 16	#@in 96
	sub_s	$f17, $f17, $9
	.loc	7 200 21	#@in 96
	mul_s	$f6, $12, $f13
	.loc	7 196 34	#@in 96
	sub_s	$f12, $f12, $14
	.loc	7 199 43	#@in 96
	mul_s	$f8, $27, $f14
	.loc	7 197 34	#@in 96
	sub_s	$6, $6, $14
	.loc	7 200 43	#@in 96
	mul_s	$16, $27, $f13
	.loc	7 196 16	#@in 96
	sub_s	$20, $f9, $9
	.loc	7 199 21	#@in 96
	mul_s	$21, $12, $f14
	.loc	7 200 16	#@in 96
	sub_s	$f9, $f17, $f6
	.loc	7 199 38	#@in 96
	sub_s	$f17, $f12, $f8
	.loc	7 200 38	#@in 96
	sub_s	$6, $6, $16
	.loc	7 199 16	#@in 96
	sub_s	$20, $20, $21
	.loc	7 143 15	#@in 99
	mul_s	$22, $f9, $f17
	.loc	7 143 23	#@in 99
	mul_s	$21, $6, $20
	.loc	7 143 15	#@in 99
	sub_s	$f12, $22, $21
	.loc	7 144 23	#@in 99
	c_eq_s	$f12, $zero
	bc1f	.trax_main.165
	mul_s	$f6, $f16, $f9
.trax_main.164:
	mul_s	$f12, $f16, $f17
	mul_s	$16, $f16, $6
	mul_s	$23, $f16, $20
	.loc	7 134 22	#@in 100
	sub_s	$f8, $f6, $f9
	.loc	7 134 42	#@in 100
	sub_s	$fp, $f12, $f17
	.loc	7 134 22	#@in 101
	sub_s	$f21, $16, $6
	.loc	7 134 42	#@in 101
	sub_s	$f23, $23, $20
	.loc	7 134 16	#@in 100
	sub_s	$f8, $f6, $f8
	.loc	7 134 36	#@in 100
	sub_s	$f6, $f12, $fp
	.loc	7 134 16	#@in 101
	sub_s	$f12, $16, $f21
	.loc	7 134 36	#@in 101
	sub_s	$f23, $23, $f23
	.loc	7 135 16	#@in 100
	sub_s	$23, $f9, $f8
	.loc	7 136 29	#@in 100
	mul_s	$f24, $f8, $f6
	.loc	7 135 16	#@in 101
	sub_s	$fp, $6, $f12
	.loc	7 136 29	#@in 101
	mul_s	$16, $f12, $f23
	.loc	7 135 29	#@in 100
	sub_s	$f21, $f17, $f6
	.loc	7 136 25	#@in 100
	sub_s	$22, $22, $f24
	.loc	7 136 40	#@in 100
	mul_s	$f24, $23, $f6
	.loc	7 135 29	#@in 101
	sub_s	$f6, $20, $f23
	.loc	7 136 25	#@in 101
	sub_s	$16, $21, $16
	.loc	7 136 40	#@in 101
	mul_s	$21, $fp, $f23
	.loc	7 136 24	#@in 100
	sub_s	$f23, $22, $f24
	.loc	7 136 51	#@in 100
	mul_s	$f24, $f8, $f21
	.loc	7 136 24	#@in 101
	sub_s	$f8, $16, $21
	.loc	7 136 51	#@in 101
	mul_s	$16, $f12, $f6
	.loc	7 136 12	#@in 100
	mul_s	$f12, $23, $f21
	.loc	7 136 23	#@in 100
	sub_s	$f23, $f23, $f24
	.loc	7 136 12	#@in 101
	mul_s	$f6, $fp, $f6
	.loc	7 136 23	#@in 101
	sub_s	$f8, $f8, $16
	.loc	7 136 12	#@in 100
	sub_s	$f12, $f12, $f23
	.loc	7 136 12	#@in 101
	sub_s	$f6, $f6, $f8
	.loc	7 145 13	#@in 99
	sub_s	$f12, $f12, $f6
.trax_main.165:
	.loc	7 195 52	#@in 96
	sub_s	$21, $f1, $1
	.loc	7 195 16	#@in 96
	sub_s	$f1, $f2, $9
	.loc	7 198 21	#@in 96
	mul_s	$f2, $12, $21
	.loc	7 195 34	#@in 96
	sub_s	$4, $4, $14
	.loc	7 198 43	#@in 96
	mul_s	$f6, $27, $21
	.loc	7 198 16	#@in 96
	sub_s	$f1, $f1, $f2
	.loc	7 198 38	#@in 96
	sub_s	$22, $4, $f6
	.loc	7 143 15	#@in 102
	mul_s	$23, $f1, $6
	.loc	7 143 23	#@in 102
	mul_s	$f2, $22, $f9
	.loc	7 143 15	#@in 102
	sub_s	$4, $23, $f2
	.loc	7 144 23	#@in 102
	c_eq_s	$4, $zero
	bc1f	.trax_main.168.d
	.loc	7 143 15	#@in 103
	mul_s	$fp, $20, $22
.trax_main.167:
	mul_s	$4, $f16, $f1
	mul_s	$f6, $f16, $6
	mul_s	$f8, $f16, $22
	mul_s	$16, $f16, $f9
	.loc	7 134 22	#@in 104
	sub_s	$fp, $4, $f1
	sub_s	$f21, $f6, $6
	.loc	7 134 22	#@in 105
	sub_s	$f23, $f8, $22
	sub_s	$f24, $16, $f9
	.loc	7 134 16	#@in 104
	sub_s	$4, $4, $fp
	sub_s	$f6, $f6, $f21
	.loc	7 134 16	#@in 105
	sub_s	$f8, $f8, $f23
	sub_s	$f29, $16, $f24
	.loc	7 135 16	#@in 104
	sub_s	$fp, $f1, $4
	.loc	7 136 29	#@in 104
	mul_s	$f24, $4, $f6
	.loc	7 135 16	#@in 105
	sub_s	$f21, $22, $f8
	.loc	7 136 29	#@in 105
	mul_s	$16, $f8, $f29
	sub_s	$f23, $6, $f6
	.loc	7 136 25	#@in 104
	sub_s	$23, $23, $f24
	.loc	7 136 40	#@in 104
	mul_s	$f24, $fp, $f6
	sub_s	$f6, $f9, $f29
	.loc	7 136 25	#@in 105
	sub_s	$16, $f2, $16
	.loc	7 136 40	#@in 105
	mul_s	$f25, $f21, $f29
	.loc	7 136 24	#@in 104
	sub_s	$f2, $23, $f24
	.loc	7 136 51	#@in 104
	mul_s	$f24, $4, $f23
	.loc	7 136 24	#@in 105
	sub_s	$4, $16, $f25
	.loc	7 136 51	#@in 105
	mul_s	$16, $f8, $f6
	.loc	7 136 12	#@in 104
	mul_s	$f8, $fp, $f23
	.loc	7 136 23	#@in 104
	sub_s	$f2, $f2, $f24
	.loc	7 136 12	#@in 105
	mul_s	$f6, $f21, $f6
	.loc	7 136 23	#@in 105
	sub_s	$4, $4, $16
	.loc	7 136 12	#@in 104
	sub_s	$f2, $f8, $f2
	.loc	7 136 12	#@in 105
	sub_s	$4, $f6, $4
	.loc	7 145 13	#@in 102
	sub_s	$4, $f2, $4
.trax_main.168:
	.loc	7 143 15	#@in 103
	mul_s	$fp, $20, $22
.trax_main.168.d:
	.loc	7 143 23	#@in 103
	mul_s	$23, $f17, $f1
	.loc	7 143 15	#@in 103
	sub_s	$f2, $fp, $23
	.loc	7 144 23	#@in 103
	c_eq_s	$f2, $zero
	bc1f	.trax_main.171.d
	.loc	7 204 14	#@in 96
	c_olt_s	$f12, $zero
.trax_main.170:
	mul_s	$f2, $f16, $20
	mul_s	$f6, $f16, $22
	mul_s	$f8, $f16, $f17
	mul_s	$16, $f16, $f1
	sub_s	$f21, $f2, $20
	sub_s	$f23, $f6, $22
	sub_s	$f24, $f8, $f17
	sub_s	$f25, $16, $f1
	sub_s	$f2, $f2, $f21
	sub_s	$f6, $f6, $f23
	sub_s	$f8, $f8, $f24
	sub_s	$f31, $16, $f25
	sub_s	$f21, $20, $f2
	.loc	7 136 29	#@in 106
	mul_s	$f24, $f2, $f6
	sub_s	$f23, $f17, $f8
	.loc	7 136 29	#@in 107
	mul_s	$16, $f8, $f31
	sub_s	$f29, $22, $f6
	.loc	7 136 25	#@in 106
	sub_s	$f24, $fp, $f24
	.loc	7 136 40	#@in 106
	mul_s	$f25, $f21, $f6
	sub_s	$f6, $f1, $f31
	.loc	7 136 25	#@in 107
	sub_s	$16, $23, $16
	.loc	7 136 40	#@in 107
	mul_s	$23, $f23, $f31
	.loc	7 136 24	#@in 106
	sub_s	$f24, $f24, $f25
	.loc	7 136 51	#@in 106
	mul_s	$f25, $f2, $f29
	.loc	7 136 24	#@in 107
	sub_s	$f2, $16, $23
	.loc	7 136 51	#@in 107
	mul_s	$16, $f8, $f6
	.loc	7 136 12	#@in 106
	mul_s	$f8, $f21, $f29
	.loc	7 136 23	#@in 106
	sub_s	$f26, $f24, $f25
	.loc	7 136 12	#@in 107
	mul_s	$f6, $f23, $f6
	.loc	7 136 23	#@in 107
	sub_s	$f2, $f2, $16
	.loc	7 136 12	#@in 106
	sub_s	$f8, $f8, $f26
	.loc	7 136 12	#@in 107
	sub_s	$f2, $f6, $f2
	.loc	7 145 13	#@in 103
	sub_s	$f2, $f8, $f2
.trax_main.171:
	.loc	7 204 14	#@in 96
	c_olt_s	$f12, $zero
.trax_main.171.d:
	bc1t	.trax_main.178.d
	.loc	7 204 52	#@in 96
	c_olt_s	$zero, $f12
.trax_main.173:
	.loc	7 204 26	#@in 96
	c_olt_s	$4, $zero
	bc1t	.trax_main.178.d
	.loc	7 204 52	#@in 96
	c_olt_s	$zero, $f12
.trax_main.175:
	.loc	7 204 38	#@in 96
	c_olt_s	$f2, $zero
	bc1f	.trax_main.185.d
	.loc	7 206 17	#@in 96
	add_s	$f6, $f12, $4
.trax_main.178:
	.loc	7 204 52	#@in 96
	c_olt_s	$zero, $f12
.trax_main.178.d:
	bc1f	.trax_main.180.d
	.loc	7 204 64	#@in 96
	c_olt_s	$zero, $4
.trax_main.179:
	move	$f1, $5
	lw	$f6, 252($sp)
	lw	$f8, 128($sp)
	lw	$f9, 128($sp)
	lw	$f12, 128($sp)
	lw	$f25, 248($sp)
	.loc	7 204 52	#@in 96
	j	.trax_main.200
	lw	$f26, 140($sp)
.trax_main.180:
	.loc	7 204 64	#@in 96
	c_olt_s	$zero, $4
.trax_main.180.d:
	bc1f	.trax_main.182.d
	.loc	7 204 76	#@in 96
	c_olt_s	$zero, $f2
.trax_main.181:
	move	$f1, $5
	lw	$f6, 252($sp)
	lw	$f8, 128($sp)
	lw	$f9, 128($sp)
	lw	$f12, 128($sp)
	lw	$f25, 248($sp)
	.loc	7 204 64	#@in 96
	j	.trax_main.200
	lw	$f26, 140($sp)
.trax_main.182:
	.loc	7 204 76	#@in 96
	c_olt_s	$zero, $f2
.trax_main.182.d:
	bc1f	.trax_main.185.d
	.loc	7 206 17	#@in 96
	add_s	$f6, $f12, $4
.trax_main.183:
	move	$f1, $5
	lw	$f6, 252($sp)
	lw	$f8, 128($sp)
	lw	$f9, 128($sp)
	lw	$f12, 128($sp)
	lw	$f25, 248($sp)
	.loc	7 204 76	#@in 96
	j	.trax_main.200
	lw	$f26, 140($sp)
.trax_main.185:
	.loc	7 206 17	#@in 96
	add_s	$f6, $f12, $4
.trax_main.185.d:
	add_s	$23, $f6, $f2
	.loc	7 207 11	#@in 96
	and_m	$f6, $23, $f11
	.loc	7 207 24	#@in 96
	c_olt_s	$zero, $f6
	bc1t	.trax_main.187.d
	mul_s	$f6, $2, $21
.trax_main.186:
	move	$f1, $5
	lw	$f6, 252($sp)
	lw	$f8, 128($sp)
	lw	$f9, 128($sp)
	lw	$f12, 128($sp)
	lw	$f25, 248($sp)
	j	.trax_main.200
	lw	$f26, 140($sp)
.trax_main.187:
	mul_s	$f6, $2, $21
.trax_main.187.d:
	mul_s	$f8, $2, $f14
	mul_s	$f6, $f12, $f6
	mul_s	$f8, $4, $f8
	mul_s	$f29, $2, $f13
	add_s	$f6, $f6, $f8
	mul_s	$f8, $f2, $f29
	.loc	7 211 16	#@in 96
	c_olt_s	$23, $zero
	bc1f	.trax_main.190
	add_s	$f8, $f6, $f8
.trax_main.188:
	.loc	7 211 29	#@in 96
	neg_s	$f8, $f8
.trax_main.190:
	.loc	7 212 16	#@in 96
	c_olt_s	$23, $zero
	bc1f	.trax_main.193
	move	$f6, $23
.trax_main.192:
	.loc	7 212 29	#@in 96
	neg_s	$f6, $23
.trax_main.193:
	mul_s	$16, $zero, $f6
	.loc	7 213 16	#@in 96
	c_olt_s	$16, $f8
	bc1t	.trax_main.195.d
	.loc	7 213 35	#@in 96
	mul_s	$f6, $8, $f6
.trax_main.194:
	move	$f1, $5
	lw	$f6, 252($sp)
	lw	$f8, 128($sp)
	lw	$f9, 128($sp)
	lw	$f12, 128($sp)
	lw	$f25, 248($sp)
	.loc	7 213 16	#@in 96
	j	.trax_main.200
	lw	$f26, 140($sp)
.trax_main.195:
	.loc	7 213 35	#@in 96
	mul_s	$f6, $8, $f6
.trax_main.195.d:
	c_ole_s	$f8, $f6
	bc1t	.trax_main.197.d
	mul_s	$f29, $2, $21
.trax_main.196:
	move	$f1, $5
	lw	$f6, 252($sp)
	lw	$f8, 128($sp)
	lw	$f9, 128($sp)
	lw	$f12, 128($sp)
	lw	$f25, 248($sp)
	j	.trax_main.200
	lw	$f26, 140($sp)
.trax_main.197:
	mul_s	$f29, $2, $21
.trax_main.197.d:
	mul_s	$f14, $2, $f14
	mul_s	$f13, $2, $f13
	.loc	7 219 32	#@in 96
	and_m	$f6, $f29, $f11
	.loc	7 219 43	#@in 96
	and_m	$f8, $f14, $f11
	.loc	7 221 32	#@in 96
	and_m	$21, $22, $f11
	.loc	7 221 43	#@in 96
	and_m	$f17, $f17, $f11
	.loc	7 219 28	#@in 96
	FPMAX	$f8, $f6, $f8
	.loc	7 219 55	#@in 96
	and_m	$f31, $f13, $f11
	.loc	7 221 28	#@in 96
	FPMAX	$f6, $21, $f17
	.loc	7 221 55	#@in 96
	and_m	$f17, $6, $f11
	.loc	7 219 24	#@in 96
	FPMAX	$6, $f8, $f31
	.loc	7 220 32	#@in 96
	and_m	$f8, $f1, $f11
	.loc	7 220 43	#@in 96
	and_m	$f31, $20, $f11
	.loc	7 221 24	#@in 96
	FPMAX	$f1, $f6, $f17
	.loc	7 220 28	#@in 96
	FPMAX	$f6, $f8, $f31
	.loc	7 220 55	#@in 96
	and_m	$f8, $f9, $f11
	.loc	7 224 40	#@in 96
	add_s	$f17, $f1, $6
	.loc	7 220 24	#@in 96
	FPMAX	$f8, $f6, $f8
	lw	$f6, 252($sp)
	mul_s	$f9, $f6, $f8
	mul_s	$f21, $18, $f17
	.loc	7 223 40	#@in 96
	add_s	$fp, $f8, $6
	FPINV	$f17, $23
	.loc	7 52 21	#@in 96
	mul_s	$f9, $f9, $f1
	.loc	7 225 65	#@in 96
	mul_s	$f8, $f21, $f8
	mul_s	$f21, $18, $fp
	.loc	7 52 21	#@in 96
	add_s	$f8, $f9, $f8
	.loc	7 225 84	#@in 96
	mul_s	$f1, $f21, $f1
	.loc	7 226 31	#@in 96
	and_m	$f9, $f12, $f11
	.loc	7 226 41	#@in 96
	and_m	$16, $4, $f11
	.loc	7 226 27	#@in 96
	FPMAX	$f9, $f9, $16
	.loc	7 226 52	#@in 96
	and_m	$16, $f2, $f11
	.loc	7 52 21	#@in 96
	add_s	$f8, $f8, $f1
	.loc	7 226 23	#@in 96
	FPMAX	$f1, $f9, $16
	mul_s	$f9, $17, $f1
	lw	$f26, 140($sp)
	mul_s	$f31, $f26, $f8
	.loc	7 53 21	#@in 96
	mul_s	$f8, $f9, $6
	.loc	7 227 64	#@in 96
	mul_s	$f9, $f31, $6
	mul_s	$f24, $17, $6
	mul_s	$6, $f12, $f29
	mul_s	$f14, $4, $f14
	.loc	7 53 21	#@in 96
	add_s	$f8, $f8, $f9
	.loc	7 227 83	#@in 96
	mul_s	$f1, $f24, $f1
	add_s	$6, $6, $f14
	mul_s	$f9, $f2, $f13
	.loc	7 53 21	#@in 96
	add_s	$f1, $f8, $f1
	add_s	$6, $6, $f9
	lw	$f25, 248($sp)
	mul_s	$f8, $f25, $f1
	.loc	7 227 102	#@in 96
	and_m	$f9, $f17, $f11
	.loc	7 216 15	#@in 96
	mul_s	$f1, $6, $f17
	.loc	7 227 25	#@in 96
	mul_s	$6, $f8, $f9
	.loc	7 228 19	#@in 96
	c_olt_s	$6, $f1
	bc1t	.trax_main.199.d
	.loc	7 232 12	#@in 96
	mul_s	$f8, $f12, $f17
.trax_main.198:
	move	$f1, $5
	lw	$f8, 128($sp)
	lw	$f9, 128($sp)
	.loc	7 228 19	#@in 96
	j	.trax_main.200
	lw	$f12, 128($sp)
.trax_main.199:
	.loc	7 232 12	#@in 96
	mul_s	$f8, $f12, $f17
.trax_main.199.d:
	.loc	7 233 12	#@in 96
	mul_s	$f9, $4, $f17
	.loc	7 234 12	#@in 96
	mul_s	$f12, $f2, $f17
.trax_main.200:
	.loc	7 265 17	#@in 94
	c_olt_s	$f1, $8
	bc1f	.trax_main.203
	nop
.trax_main.202:
	move	$8, $f1
	move	$f30, $f10
.trax_main.203:
	addiu	$f7, $f7, 1
	.loc	7 262 25	#@in 94
	beq	$f7, $19, .trax_main.207
	addiu	$f10, $f10, 11
.trax_main.204:
	sw	$f26, 140($sp)
	sw	$f25, 248($sp)
	j	.trax_main.160
	sw	$f6, 252($sp)
.trax_main.207:
	.loc	8 63 23	#@in 77
	beqz	$f28, .trax_main.212
	sll	$4, $f28, 2
.trax_main.209:
	addu	$6, $f27, $4
	.loc	8 66 17	#@in 77
	lw	$6, -4($6)
	.loc	8 66 31	#@in 77
	c_olt_s	$6, $8
	bc1f	.trax_main.207
	addiu	$f28, $f28, -1
.trax_main.210:
	addu	$4, $f5, $4
	.loc	8 69 16	#@in 77
	lw	$f12, -4($4)
	sw	$f26, 140($sp)
	sw	$f25, 248($sp)
	.loc	8 69 9	#@in 77
	j	.trax_main.149
	sw	$f6, 252($sp)
.trax_main.212:
	.loc	1 67 29
	bgez	$f30, .trax_main.214
	nop
.trax_main.213:
	lw	$7, 112($sp)
	lw	$23, 8($sp)
	.loc	5 24 76	#@in 108
	mul_s	$8, $23, $7
	lw	$21, 108($sp)
	lw	$22, 12($sp)
	.loc	5 24 87	#@in 108
	mul_s	$9, $22, $21
	lw	$14, 16($sp)
	lw	$7, 104($sp)
	.loc	5 24 98	#@in 108
	mul_s	$10, $14, $7
	lw	$f0, 48($sp)
	.loc	5 22 76	#@in 109
	add_s	$f0, $f0, $8
	lw	$f15, 52($sp)
	sw	$f0, 48($sp)
	.loc	5 22 87	#@in 109
	add_s	$f15, $f15, $9
	lw	$f4, 56($sp)
	sw	$f15, 52($sp)
	.loc	5 22 98	#@in 109
	add_s	$f4, $f4, $10
	sw	$f4, 56($sp)
	lw	$10, 124($sp)
	lw	$2, 120($sp)
	lw	$3, 60($sp)
	lw	$f3, 136($sp)
	lw	$f9, 156($sp)
	.loc	1 68 21
	j	.trax_main.545
	lw	$21, 116($sp)
.trax_main.214:
	.loc	5 53 73	#@in 112
	LOAD	$7, $f30, 4
	.loc	5 53 73	#@in 113
	LOAD	$26, $f30, 1
	sw	$26, 204($sp)
	.loc	5 53 89	#@in 114
	LOAD	$12, $f30, 8
	sw	$12, 180($sp)
	.loc	5 53 89	#@in 113
	LOAD	$8, $f30, 2
	sw	$8, 188($sp)
	.loc	5 53 89	#@in 112
	LOAD	$24, $f30, 5
	sw	$24, 184($sp)
	.loc	5 53 73	#@in 114
	LOAD	$21, $f30, 7
	.loc	5 53 57	#@in 114
	LOAD	$25, $f30, 6
	sw	$25, 208($sp)
	.loc	5 53 57	#@in 113
	LOAD	$f7, $f30, 0
	sw	$f7, 216($sp)
	.loc	5 53 57	#@in 112
	LOAD	$1, $f30, 3
	sw	$f30, 20($sp)
	.loc	5 23 87	#@in 115
	sub_s	$f12, $7, $26
	.loc	5 23 98	#@in 116
	sub_s	$10, $12, $8
	.loc	5 23 98	#@in 115
	sub_s	$12, $24, $8
	.loc	5 23 87	#@in 116
	sub_s	$8, $21, $26
	.loc	5 23 76	#@in 116
	sub_s	$9, $25, $f7
	.loc	5 23 76	#@in 115
	sub_s	$11, $1, $f7
	.loc	5 31 15	#@in 117
	mul_s	$14, $f12, $10
	.loc	5 31 27	#@in 117
	mul_s	$24, $12, $8
	.loc	5 31 38	#@in 117
	mul_s	$12, $12, $9
	.loc	5 31 50	#@in 117
	mul_s	$10, $11, $10
	.loc	5 31 15	#@in 117
	sub_s	$f17, $14, $24
	.loc	5 31 38	#@in 117
	sub_s	$f19, $12, $10
	.loc	5 31 61	#@in 117
	mul_s	$8, $11, $8
	.loc	5 31 73	#@in 117
	mul_s	$10, $f12, $9
	.loc	5 27 67	#@in 119
	mul_s	$9, $f17, $f17
	.loc	5 27 79	#@in 119
	mul_s	$11, $f19, $f19
	.loc	5 31 61	#@in 117
	sub_s	$8, $8, $10
	.loc	5 27 67	#@in 119
	add_s	$9, $9, $11
	.loc	5 27 91	#@in 119
	mul_s	$10, $8, $8
	.loc	5 27 67	#@in 119
	add_s	$9, $9, $10
	FPINVSQRT	$9, $9
	.loc	5 25 72	#@in 120
	mul_s	$f8, $f17, $9
	sw	$f8, 24($sp)
	.loc	5 25 81	#@in 120
	mul_s	$f31, $f19, $9
	lw	$f23, 40($sp)
	sw	$f31, 28($sp)
	.loc	5 27 67	#@in 122
	mul_s	$10, $f8, $f23
	lw	$16, 4($sp)
	.loc	5 27 79	#@in 122
	mul_s	$11, $f31, $16
	.loc	5 25 90	#@in 120
	mul_s	$f30, $8, $9
	.loc	5 27 67	#@in 122
	add_s	$8, $10, $11
	lw	$25, 220($sp)
	.loc	5 27 91	#@in 122
	mul_s	$9, $f30, $25
	.loc	5 27 67	#@in 122
	add_s	$8, $8, $9
	.loc	3 35 81	#@in 121
	c_olt_s	$zero, $8
	bc1t	.trax_main.216
	sw	$f30, 32($sp)
.trax_main.215:
	j	.trax_main.217
	lw	$f23, 40($sp)
.trax_main.216:
	lw	$f8, 24($sp)
	.loc	5 26 61	#@in 123
	neg_s	$f8, $f8
	lw	$f31, 28($sp)
	sw	$f8, 24($sp)
	.loc	5 26 67	#@in 123
	neg_s	$f31, $f31
	lw	$f30, 32($sp)
	sw	$f31, 28($sp)
	.loc	5 26 73	#@in 123
	neg_s	$f30, $f30
	sw	$f30, 32($sp)
	lw	$f23, 40($sp)
.trax_main.217:
	lw	$f23, 40($sp)
	and_m	$6, $f23, $f11
	lw	$16, 4($sp)
	and_m	$3, $16, $f11
	.loc	7 95 12	#@in 125
	c_ole_s	$3, $6
	bc1t	.trax_main.219
	sw	$6, 232($sp)
.trax_main.218:
	sw	$3, 228($sp)
	sw	$6, 232($sp)
	j	.trax_main.222
	lw	$f8, 220($sp)
.trax_main.219:
	lw	$f3, 220($sp)
	sw	$3, 228($sp)
	and_m	$8, $f3, $f11
	c_ole_s	$8, $6
	bc1f	.trax_main.221
	sw	$6, 232($sp)
.trax_main.220:
	lw	$8, 128($sp)
	j	.trax_main.223
	lw	$f1, 224($sp)
.trax_main.221:
	lw	$f8, 220($sp)
.trax_main.222:
	lw	$f8, 220($sp)
	and_m	$8, $f8, $f11
	lw	$3, 228($sp)
	c_ole_s	$8, $3
	lw	$f1, 224($sp)
	lw	$f8, 148($sp)
	move	$8, $f1
	movt	$8, $f8, $fcc0
.trax_main.223:
	lw	$f1, 224($sp)
	.loc	7 96 12	#@in 125
	bne	$8, $f1, .trax_main.225.d
	addiu	$10, $8, 1
.trax_main.224:
	lw	$10, 128($sp)
	j	.trax_main.226
	lw	$f1, 224($sp)
.trax_main.225:
	addiu	$10, $8, 1
.trax_main.225.d:
	lw	$f1, 224($sp)
.trax_main.226:
	lw	$f1, 224($sp)
	.loc	7 97 12	#@in 125
	bne	$10, $f1, .trax_main.228
	nop
.trax_main.227:
	j	.trax_main.229
	lw	$9, 128($sp)
.trax_main.228:
	addiu	$9, $10, 1
.trax_main.229:
	.loc	7 89 59	#@in 126
	bnez	$8, .trax_main.231.d
	xori	$11, $8, 1
.trax_main.230:
	j	.trax_main.232
	lw	$f0, 40($sp)
.trax_main.231:
	xori	$11, $8, 1
.trax_main.231.d:
	lw	$12, 220($sp)
	lw	$16, 4($sp)
	move	$f0, $12
	movz	$f0, $16, $11
.trax_main.232:
	c_olt_s	$f0, $zero
	move	$11, $10
	movt	$11, $9, $fcc0
	.loc	7 89 59	#@in 127
	bnez	$11, .trax_main.234.d
	xori	$12, $11, 1
.trax_main.233:
	j	.trax_main.235
	lw	$f2, 40($sp)
.trax_main.234:
	xori	$12, $11, 1
.trax_main.234.d:
	lw	$14, 220($sp)
	lw	$16, 4($sp)
	move	$f2, $14
	movz	$f2, $16, $12
.trax_main.235:
	c_olt_s	$f0, $zero
	movt	$9, $10, $fcc0
	.loc	7 89 59	#@in 128
	bnez	$9, .trax_main.237.d
	xori	$25, $9, 1
.trax_main.236:
	j	.trax_main.238
	lw	$f10, 40($sp)
.trax_main.237:
	xori	$25, $9, 1
.trax_main.237.d:
	lw	$10, 220($sp)
	lw	$16, 4($sp)
	move	$f10, $10
	movz	$f10, $16, $25
.trax_main.238:
	.loc	7 89 59	#@in 129
	beqz	$11, .trax_main.241
	move	$f17, $13
.trax_main.240:
	xori	$2, $11, 1
	move	$f17, $f22
	movz	$f17, $f20, $2
.trax_main.241:
	.loc	7 89 59	#@in 130
	beqz	$9, .trax_main.244
	move	$14, $13
.trax_main.243:
	xori	$4, $9, 1
	move	$14, $f22
	movz	$14, $f20, $4
.trax_main.244:
	.loc	7 89 59	#@in 131
	beqz	$8, .trax_main.247
	move	$10, $13
.trax_main.246:
	xori	$f1, $8, 1
	move	$10, $f22
	movz	$10, $f20, $f1
.trax_main.247:
	.loc	11 48 12	#@in 132
	div_s	$f7, $f2, $f0
	.loc	11 48 12	#@in 133
	div_s	$f3, $f10, $f0
	lw	$f2, 20($sp)
	.loc	7 184 46	#@in 136
	addu	$f12, $f2, $8
	.loc	7 187 57	#@in 136
	LOAD	$f1, $f12, 6
	.loc	7 186 57	#@in 136
	LOAD	$f2, $f12, 3
	lw	$f9, 20($sp)
	.loc	7 184 14	#@in 136
	addu	$24, $f9, $11
	lw	$f13, 20($sp)
	.loc	7 184 30	#@in 136
	addu	$f10, $f13, $9
	.loc	7 187 17	#@in 136
	LOAD	$f8, $24, 6
	.loc	7 186 37	#@in 136
	LOAD	$f4, $f10, 3
	.loc	7 187 37	#@in 136
	LOAD	$f13, $f10, 6
	.loc	7 186 17	#@in 136
	LOAD	$6, $24, 3
	.loc	7 197 52	#@in 136
	sub_s	$8, $f1, $10
	.loc	7 196 52	#@in 136
	sub_s	$9, $f2, $10
	.loc	7 197 16	#@in 136
	sub_s	$f9, $f8, $f17
	.loc	7 196 34	#@in 136
	sub_s	$f5, $f4, $14
	.loc	7 197 34	#@in 136
	sub_s	$f4, $f13, $14
	.loc	7 200 21	#@in 136
	mul_s	$f13, $f7, $8
	.loc	7 199 43	#@in 136
	mul_s	$f14, $f3, $9
	.loc	7 200 43	#@in 136
	mul_s	$f8, $f3, $8
	.loc	7 196 16	#@in 136
	sub_s	$f15, $6, $f17
	.loc	7 199 21	#@in 136
	mul_s	$12, $f7, $9
	.loc	7 200 16	#@in 136
	sub_s	$6, $f9, $f13
	.loc	7 199 38	#@in 136
	sub_s	$11, $f5, $f14
	.loc	7 200 38	#@in 136
	sub_s	$f19, $f4, $f8
	.loc	7 199 16	#@in 136
	sub_s	$12, $f15, $12
	.loc	7 143 15	#@in 137
	mul_s	$f4, $6, $11
	.loc	7 143 23	#@in 137
	mul_s	$25, $f19, $12
	.loc	7 143 15	#@in 137
	sub_s	$3, $f4, $25
	.loc	7 144 23	#@in 137
	c_eq_s	$3, $zero
	bc1f	.trax_main.250
	.loc	7 133 16	#@in 138
	mul_s	$f13, $f16, $6
.trax_main.249:
	.loc	7 133 34	#@in 138
	mul_s	$f14, $f16, $11
	.loc	7 133 16	#@in 139
	mul_s	$f1, $f16, $f19
	.loc	7 133 34	#@in 139
	mul_s	$f2, $f16, $12
	.loc	7 134 22	#@in 138
	sub_s	$26, $f13, $6
	.loc	7 134 42	#@in 138
	sub_s	$27, $f14, $11
	.loc	7 134 22	#@in 139
	sub_s	$f5, $f1, $f19
	.loc	7 134 42	#@in 139
	sub_s	$f8, $f2, $12
	.loc	7 134 16	#@in 138
	sub_s	$f13, $f13, $26
	.loc	7 134 36	#@in 138
	sub_s	$2, $f14, $27
	.loc	7 134 16	#@in 139
	sub_s	$4, $f1, $f5
	.loc	7 134 36	#@in 139
	sub_s	$f2, $f2, $f8
	.loc	7 135 16	#@in 138
	sub_s	$26, $6, $f13
	.loc	7 136 29	#@in 138
	mul_s	$3, $f13, $2
	.loc	7 135 16	#@in 139
	sub_s	$f5, $f19, $4
	.loc	7 136 29	#@in 139
	mul_s	$f9, $4, $f2
	.loc	7 135 29	#@in 138
	sub_s	$27, $11, $2
	.loc	7 136 25	#@in 138
	sub_s	$3, $f4, $3
	.loc	7 136 40	#@in 138
	mul_s	$2, $26, $2
	.loc	7 135 29	#@in 139
	sub_s	$f8, $12, $f2
	.loc	7 136 25	#@in 139
	sub_s	$f9, $25, $f9
	.loc	7 136 40	#@in 139
	mul_s	$f14, $f5, $f2
	.loc	7 136 24	#@in 138
	sub_s	$25, $3, $2
	.loc	7 136 51	#@in 138
	mul_s	$2, $f13, $27
	.loc	7 136 24	#@in 139
	sub_s	$f9, $f9, $f14
	.loc	7 136 51	#@in 139
	mul_s	$f13, $4, $f8
	.loc	7 136 12	#@in 138
	mul_s	$26, $26, $27
	.loc	7 136 23	#@in 138
	sub_s	$25, $25, $2
	.loc	7 136 12	#@in 139
	mul_s	$f14, $f5, $f8
	.loc	7 136 23	#@in 139
	sub_s	$f13, $f9, $f13
	.loc	7 136 12	#@in 138
	sub_s	$f15, $26, $25
	.loc	7 136 12	#@in 139
	sub_s	$f13, $f14, $f13
	.loc	7 145 13	#@in 137
	sub_s	$3, $f15, $f13
.trax_main.250:
	.loc	7 185 57	#@in 136
	LOAD	$f9, $f12, 0
	.loc	7 185 17	#@in 136
	LOAD	$f12, $24, 0
	.loc	7 185 37	#@in 136
	LOAD	$f8, $f10, 0
	.loc	7 195 52	#@in 136
	sub_s	$10, $f9, $10
	.loc	7 195 16	#@in 136
	sub_s	$f10, $f12, $f17
	.loc	7 198 21	#@in 136
	mul_s	$f12, $f7, $10
	.loc	7 195 34	#@in 136
	sub_s	$f7, $f8, $14
	.loc	7 198 43	#@in 136
	mul_s	$f13, $f3, $10
	.loc	7 198 16	#@in 136
	sub_s	$f9, $f10, $f12
	.loc	7 198 38	#@in 136
	sub_s	$24, $f7, $f13
	.loc	7 143 15	#@in 140
	mul_s	$f3, $f9, $f19
	.loc	7 143 23	#@in 140
	mul_s	$25, $24, $6
	.loc	7 143 15	#@in 140
	sub_s	$14, $f3, $25
	.loc	7 144 23	#@in 140
	c_eq_s	$14, $zero
	bc1f	.trax_main.253
	.loc	7 133 16	#@in 141
	mul_s	$f13, $f16, $f9
.trax_main.252:
	mul_s	$f12, $f16, $f19
	.loc	7 133 16	#@in 142
	mul_s	$f1, $f16, $24
	mul_s	$f2, $f16, $6
	.loc	7 134 22	#@in 141
	sub_s	$14, $f13, $f9
	sub_s	$f17, $f12, $f19
	.loc	7 134 22	#@in 142
	sub_s	$f4, $f1, $24
	sub_s	$f5, $f2, $6
	.loc	7 134 16	#@in 141
	sub_s	$f10, $f13, $14
	sub_s	$f17, $f12, $f17
	.loc	7 134 16	#@in 142
	sub_s	$4, $f1, $f4
	sub_s	$f1, $f2, $f5
	.loc	7 135 16	#@in 141
	sub_s	$14, $f9, $f10
	.loc	7 136 29	#@in 141
	mul_s	$26, $f10, $f17
	.loc	7 135 16	#@in 142
	sub_s	$f4, $24, $4
	.loc	7 136 29	#@in 142
	mul_s	$f7, $4, $f1
	sub_s	$f19, $f19, $f17
	.loc	7 136 25	#@in 141
	sub_s	$26, $f3, $26
	.loc	7 136 40	#@in 141
	mul_s	$27, $14, $f17
	sub_s	$f5, $6, $f1
	.loc	7 136 25	#@in 142
	sub_s	$f7, $25, $f7
	.loc	7 136 40	#@in 142
	mul_s	$f12, $f4, $f1
	.loc	7 136 24	#@in 141
	sub_s	$25, $26, $27
	.loc	7 136 51	#@in 141
	mul_s	$26, $f10, $f19
	.loc	7 136 24	#@in 142
	sub_s	$f7, $f7, $f12
	.loc	7 136 51	#@in 142
	mul_s	$f10, $4, $f5
	.loc	7 136 12	#@in 141
	mul_s	$14, $14, $f19
	.loc	7 136 23	#@in 141
	sub_s	$25, $25, $26
	.loc	7 136 12	#@in 142
	mul_s	$f12, $f4, $f5
	.loc	7 136 23	#@in 142
	sub_s	$f13, $f7, $f10
	.loc	7 136 12	#@in 141
	sub_s	$f10, $14, $25
	.loc	7 136 12	#@in 142
	sub_s	$f12, $f12, $f13
	.loc	7 145 13	#@in 140
	sub_s	$14, $f10, $f12
.trax_main.253:
	.loc	7 143 15	#@in 143
	mul_s	$f3, $12, $24
	.loc	7 143 23	#@in 143
	mul_s	$26, $11, $f9
	.loc	7 143 15	#@in 143
	sub_s	$25, $f3, $26
	.loc	7 144 23	#@in 143
	c_eq_s	$25, $zero
	bc1f	.trax_main.256.d
	.loc	7 204 14	#@in 136
	c_olt_s	$3, $zero
.trax_main.255:
	mul_s	$f14, $f16, $12
	mul_s	$f12, $f16, $24
	mul_s	$6, $f16, $11
	mul_s	$4, $f16, $f9
	sub_s	$f19, $f14, $12
	sub_s	$f17, $f12, $24
	sub_s	$f4, $6, $11
	sub_s	$f1, $4, $f9
	sub_s	$f10, $f14, $f19
	sub_s	$f17, $f12, $f17
	sub_s	$2, $6, $f4
	sub_s	$f1, $4, $f1
	sub_s	$f19, $12, $f10
	.loc	7 136 29	#@in 144
	mul_s	$12, $f10, $f17
	sub_s	$f2, $11, $2
	.loc	7 136 29	#@in 145
	mul_s	$f7, $2, $f1
	sub_s	$11, $24, $f17
	.loc	7 136 25	#@in 144
	sub_s	$12, $f3, $12
	.loc	7 136 40	#@in 144
	mul_s	$24, $f19, $f17
	sub_s	$f4, $f9, $f1
	.loc	7 136 25	#@in 145
	sub_s	$f7, $26, $f7
	.loc	7 136 40	#@in 145
	mul_s	$f8, $f2, $f1
	.loc	7 136 24	#@in 144
	sub_s	$12, $12, $24
	.loc	7 136 51	#@in 144
	mul_s	$24, $f10, $11
	.loc	7 136 24	#@in 145
	sub_s	$f7, $f7, $f8
	.loc	7 136 51	#@in 145
	mul_s	$f8, $2, $f4
	.loc	7 136 12	#@in 144
	mul_s	$11, $f19, $11
	.loc	7 136 23	#@in 144
	sub_s	$12, $12, $24
	.loc	7 136 12	#@in 145
	mul_s	$f9, $f2, $f4
	.loc	7 136 23	#@in 145
	sub_s	$f10, $f7, $f8
	.loc	7 136 12	#@in 144
	sub_s	$f8, $11, $12
	.loc	7 136 12	#@in 145
	sub_s	$f10, $f9, $f10
	.loc	7 145 13	#@in 143
	sub_s	$25, $f8, $f10
.trax_main.256:
	.loc	7 204 14	#@in 136
	c_olt_s	$3, $zero
.trax_main.256.d:
	bc1t	.trax_main.263.d
	.loc	7 204 52	#@in 136
	c_olt_s	$zero, $3
.trax_main.258:
	.loc	7 204 26	#@in 136
	c_olt_s	$14, $zero
	bc1t	.trax_main.263.d
	.loc	7 204 52	#@in 136
	c_olt_s	$zero, $3
.trax_main.260:
	.loc	7 204 38	#@in 136
	c_olt_s	$25, $zero
	bc1f	.trax_main.270.d
	.loc	7 206 17	#@in 136
	add_s	$11, $3, $14
.trax_main.263:
	.loc	7 204 52	#@in 136
	c_olt_s	$zero, $3
.trax_main.263.d:
	bc1f	.trax_main.265.d
	.loc	7 204 64	#@in 136
	c_olt_s	$zero, $14
.trax_main.264:
	lw	$26, 128($sp)
	move	$27, $5
	lw	$2, 128($sp)
	lw	$3, 128($sp)
	.loc	7 204 52	#@in 136
	j	.trax_main.283
	lw	$f7, 216($sp)
.trax_main.265:
	.loc	7 204 64	#@in 136
	c_olt_s	$zero, $14
.trax_main.265.d:
	bc1f	.trax_main.267.d
	.loc	7 204 76	#@in 136
	c_olt_s	$zero, $25
.trax_main.266:
	lw	$26, 128($sp)
	move	$27, $5
	lw	$2, 128($sp)
	lw	$3, 128($sp)
	.loc	7 204 64	#@in 136
	j	.trax_main.283
	lw	$f7, 216($sp)
.trax_main.267:
	.loc	7 204 76	#@in 136
	c_olt_s	$zero, $25
.trax_main.267.d:
	bc1f	.trax_main.270.d
	.loc	7 206 17	#@in 136
	add_s	$11, $3, $14
.trax_main.268:
	lw	$26, 128($sp)
	move	$27, $5
	lw	$2, 128($sp)
	lw	$3, 128($sp)
	.loc	7 204 76	#@in 136
	j	.trax_main.283
	lw	$f7, 216($sp)
.trax_main.270:
	.loc	7 206 17	#@in 136
	add_s	$11, $3, $14
.trax_main.270.d:
	add_s	$f1, $11, $25
	.loc	7 207 11	#@in 136
	and_m	$11, $f1, $f11
	.loc	7 207 24	#@in 136
	c_olt_s	$zero, $11
	bc1t	.trax_main.272.d
	FPINV	$11, $f0
.trax_main.271:
	lw	$26, 128($sp)
	move	$27, $5
	lw	$2, 128($sp)
	lw	$3, 128($sp)
	j	.trax_main.283
	lw	$f7, 216($sp)
.trax_main.272:
	FPINV	$11, $f0
.trax_main.272.d:
	mul_s	$12, $11, $10
	mul_s	$24, $11, $9
	mul_s	$12, $3, $12
	mul_s	$24, $14, $24
	mul_s	$11, $11, $8
	add_s	$12, $12, $24
	mul_s	$11, $25, $11
	.loc	7 211 16	#@in 136
	c_olt_s	$f1, $zero
	bc1f	.trax_main.275
	add_s	$11, $12, $11
.trax_main.273:
	.loc	7 211 29	#@in 136
	neg_s	$11, $11
.trax_main.275:
	.loc	7 212 16	#@in 136
	c_olt_s	$f1, $zero
	bc1f	.trax_main.278
	move	$12, $f1
.trax_main.277:
	.loc	7 212 29	#@in 136
	neg_s	$12, $f1
.trax_main.278:
	mul_s	$24, $zero, $12
	.loc	7 213 16	#@in 136
	c_olt_s	$24, $11
	bc1t	.trax_main.280.d
	mul_s	$12, $5, $12
.trax_main.279:
	lw	$26, 128($sp)
	move	$27, $5
	lw	$2, 128($sp)
	lw	$3, 128($sp)
	j	.trax_main.283
	lw	$f7, 216($sp)
.trax_main.280:
	mul_s	$12, $5, $12
.trax_main.280.d:
	.loc	7 213 35	#@in 136
	c_ole_s	$11, $12
	bc1t	.trax_main.282.d
	FPINV	$12, $f0
.trax_main.281:
	lw	$26, 128($sp)
	move	$27, $5
	lw	$2, 128($sp)
	lw	$3, 128($sp)
	j	.trax_main.283
	lw	$f7, 216($sp)
.trax_main.282:
	FPINV	$12, $f0
.trax_main.282.d:
	FPINV	$11, $f1
	mul_s	$10, $12, $10
	mul_s	$24, $12, $9
	mul_s	$9, $3, $10
	mul_s	$10, $14, $24
	mul_s	$12, $12, $8
	add_s	$8, $9, $10
	mul_s	$9, $25, $12
	.loc	7 232 12	#@in 136
	mul_s	$26, $3, $11
	add_s	$8, $8, $9
	.loc	7 233 12	#@in 136
	mul_s	$3, $14, $11
	.loc	7 216 15	#@in 136
	mul_s	$27, $8, $11
	.loc	7 234 12	#@in 136
	mul_s	$2, $25, $11
	lw	$f7, 216($sp)
.trax_main.283:
	lw	$f7, 216($sp)
	.loc	5 25 72	#@in 146
	mul_s	$f12, $f7, $26
	.loc	5 25 72	#@in 147
	mul_s	$f13, $1, $3
	lw	$8, 204($sp)
	sw	$1, 212($sp)
	.loc	5 25 81	#@in 146
	mul_s	$14, $8, $26
	.loc	5 25 81	#@in 147
	mul_s	$24, $7, $3
	sw	$7, 200($sp)
	.loc	3 81 31	#@in 124
	and_m	$10, $f12, $f11
	.loc	3 81 45	#@in 124
	and_m	$11, $f13, $f11
	lw	$25, 208($sp)
	.loc	5 25 72	#@in 148
	mul_s	$f17, $25, $2
	.loc	3 82 31	#@in 124
	and_m	$12, $14, $f11
	.loc	3 82 45	#@in 124
	and_m	$25, $24, $f11
	.loc	5 25 81	#@in 148
	mul_s	$27, $21, $2
	lw	$8, 188($sp)
	sw	$21, 196($sp)
	.loc	5 25 90	#@in 146
	mul_s	$8, $8, $26
	lw	$f8, 184($sp)
	.loc	5 25 90	#@in 147
	mul_s	$9, $f8, $3
	.loc	3 81 31	#@in 124
	add_s	$11, $10, $11
	.loc	3 82 31	#@in 124
	add_s	$12, $12, $25
	.loc	3 81 59	#@in 124
	and_m	$25, $f17, $f11
	.loc	3 82 59	#@in 124
	and_m	$26, $27, $f11
	.loc	3 83 31	#@in 124
	and_m	$1, $8, $f11
	.loc	3 83 45	#@in 124
	and_m	$3, $9, $f11
	lw	$f10, 180($sp)
	.loc	5 25 90	#@in 148
	mul_s	$10, $f10, $2
	.loc	3 81 31	#@in 124
	add_s	$25, $11, $25
	.loc	3 82 31	#@in 124
	add_s	$11, $12, $26
	.loc	3 83 31	#@in 124
	add_s	$12, $1, $3
	.loc	3 83 59	#@in 124
	and_m	$26, $10, $f11
	lw	$2, 176($sp)
	mul_s	$25, $2, $25
	mul_s	$11, $2, $11
	.loc	3 83 31	#@in 124
	add_s	$12, $12, $26
	lw	$f8, 24($sp)
	.loc	3 84 15	#@in 124
	and_m	$26, $f8, $f11
	lw	$f31, 28($sp)
	sw	$26, 132($sp)
	.loc	3 84 33	#@in 124
	and_m	$f29, $f31, $f11
	sw	$f29, 192($sp)
	.loc	3 84 15	#@in 124
	mul_s	$25, $26, $25
	.loc	3 84 33	#@in 124
	mul_s	$26, $f29, $11
	mul_s	$11, $2, $12
	lw	$f30, 32($sp)
	.loc	3 84 51	#@in 124
	and_m	$f10, $f30, $f11
	sw	$f10, 172($sp)
	.loc	3 84 15	#@in 124
	add_s	$12, $25, $26
	.loc	3 84 51	#@in 124
	mul_s	$11, $f10, $11
	add_s	$25, $f12, $f13
	.loc	3 84 15	#@in 124
	add_s	$1, $12, $11
	add_s	$12, $25, $f17
	.loc	3 85 33	#@in 124
	mul_s	$11, $1, $f8
	.loc	3 60 12	#@in 149
	c_olt_s	$zero, $11
	bc1f	.trax_main.289
	add_s	$f3, $12, $11
.trax_main.284:
	.loc	3 44 15	#@in 150
	and_m	$11, $f3, $f11
	lw	$f13, 168($sp)
	.loc	3 45 13	#@in 150
	c_olt_s	$11, $f13
	bc1f	.trax_main.286
	nop
.trax_main.285:
	lw	$f8, 148($sp)
	sw	$f13, 168($sp)
	add_s	$f3, $f3, $f8
	.loc	3 46 16	#@in 150
	j	.trax_main.297
	lw	$f9, 156($sp)
.trax_main.286:
	lw	$f12, 164($sp)
	.loc	3 47 13	#@in 150
	c_olt_s	$11, $f12
	bc1f	.trax_main.288
	sw	$f13, 168($sp)
.trax_main.287:
	lw	$f14, 160($sp)
	sw	$f12, 164($sp)
	mul_s	$11, $f3, $f14
	.loc	3 49 21	#@in 150
	and_m	$12, $11, $f11
	lw	$f9, 156($sp)
	mul_s	$12, $12, $f9
	.loc	3 49 17	#@in 150
	add_s	$11, $11, $12
	lw	$f24, 152($sp)
	.loc	3 49 16	#@in 150
	j	.trax_main.297
	mul_s	$f3, $11, $f24
.trax_main.288:
	lw	$f9, 156($sp)
	sw	$f12, 164($sp)
	mul_s	$11, $11, $f9
	.loc	3 51 12	#@in 150
	j	.trax_main.297
	add_s	$f3, $f3, $11
.trax_main.289:
	.loc	3 60 45	#@in 149
	c_olt_s	$11, $zero
	bc1f	.trax_main.297
	lw	$f9, 156($sp)
.trax_main.290:
	.loc	3 54 70	#@in 151
	neg_s	$25, $f3
	.loc	3 44 15	#@in 152
	and_m	$7, $25, $f11
	lw	$f13, 168($sp)
	.loc	3 45 13	#@in 152
	c_olt_s	$7, $f13
	bc1f	.trax_main.292
	nop
.trax_main.291:
	lw	$f8, 148($sp)
	.loc	3 46 16	#@in 152
	j	.trax_main.295
	add_s	$2, $25, $f8
.trax_main.292:
	lw	$f12, 164($sp)
	.loc	3 47 13	#@in 152
	c_olt_s	$7, $f12
	bc1f	.trax_main.294.d
	mul_s	$f10, $7, $f9
.trax_main.293:
	lw	$f14, 160($sp)
	mul_s	$7, $25, $f14
	.loc	3 49 21	#@in 152
	and_m	$f2, $7, $f11
	mul_s	$f2, $f2, $f9
	.loc	3 49 17	#@in 152
	add_s	$f1, $7, $f2
	lw	$f24, 152($sp)
	.loc	3 49 16	#@in 152
	j	.trax_main.295
	mul_s	$2, $f1, $f24
.trax_main.294:
	mul_s	$f10, $7, $f9
.trax_main.294.d:
	.loc	3 51 12	#@in 152
	add_s	$2, $25, $f10
.trax_main.295:
	.loc	3 54 55	#@in 151
	neg_s	$f3, $2
.trax_main.297:
	add_s	$2, $14, $24
	lw	$f31, 28($sp)
	.loc	3 85 61	#@in 124
	mul_s	$26, $1, $f31
	add_s	$2, $2, $27
	.loc	3 60 12	#@in 153
	c_olt_s	$zero, $26
	bc1f	.trax_main.303
	add_s	$f19, $2, $26
.trax_main.298:
	.loc	3 44 15	#@in 154
	and_m	$11, $f19, $f11
	lw	$f13, 168($sp)
	.loc	3 45 13	#@in 154
	c_olt_s	$11, $f13
	bc1f	.trax_main.300
	nop
.trax_main.299:
	lw	$f8, 148($sp)
	.loc	3 46 16	#@in 154
	j	.trax_main.311
	add_s	$f19, $f19, $f8
.trax_main.300:
	lw	$f12, 164($sp)
	.loc	3 47 13	#@in 154
	c_olt_s	$11, $f12
	bc1f	.trax_main.302.d
	mul_s	$2, $11, $f9
.trax_main.301:
	lw	$f14, 160($sp)
	mul_s	$11, $f19, $f14
	.loc	3 49 21	#@in 154
	and_m	$14, $11, $f11
	mul_s	$14, $14, $f9
	.loc	3 49 17	#@in 154
	add_s	$12, $11, $14
	lw	$f24, 152($sp)
	.loc	3 49 16	#@in 154
	j	.trax_main.311
	mul_s	$f19, $12, $f24
.trax_main.302:
	mul_s	$2, $11, $f9
.trax_main.302.d:
	.loc	3 51 12	#@in 154
	j	.trax_main.311
	add_s	$f19, $f19, $2
.trax_main.303:
	.loc	3 60 45	#@in 153
	c_olt_s	$26, $zero
	bc1f	.trax_main.311
	.loc	3 54 70	#@in 155
	neg_s	$f1, $f19
.trax_main.304:
	.loc	3 44 15	#@in 156
	and_m	$f10, $f1, $f11
	lw	$f13, 168($sp)
	.loc	3 45 13	#@in 156
	c_olt_s	$f10, $f13
	bc1f	.trax_main.306
	nop
.trax_main.305:
	lw	$f8, 148($sp)
	.loc	3 46 16	#@in 156
	j	.trax_main.309
	add_s	$11, $f1, $f8
.trax_main.306:
	lw	$f12, 164($sp)
	.loc	3 47 13	#@in 156
	c_olt_s	$f10, $f12
	bc1f	.trax_main.308.d
	mul_s	$11, $f10, $f9
.trax_main.307:
	lw	$f14, 160($sp)
	mul_s	$f10, $f1, $f14
	.loc	3 49 21	#@in 156
	and_m	$f13, $f10, $f11
	mul_s	$f13, $f13, $f9
	.loc	3 49 17	#@in 156
	add_s	$f12, $f10, $f13
	lw	$f24, 152($sp)
	.loc	3 49 16	#@in 156
	j	.trax_main.309
	mul_s	$11, $f12, $f24
.trax_main.308:
	mul_s	$11, $f10, $f9
.trax_main.308.d:
	.loc	3 51 12	#@in 156
	add_s	$11, $f1, $11
.trax_main.309:
	.loc	3 54 55	#@in 155
	neg_s	$f19, $11
.trax_main.311:
	add_s	$f2, $8, $9
	lw	$f30, 32($sp)
	.loc	3 85 89	#@in 124
	mul_s	$f1, $1, $f30
	add_s	$f4, $f2, $10
	.loc	3 60 12	#@in 157
	c_olt_s	$zero, $f1
	bc1f	.trax_main.317
	add_s	$f27, $f4, $f1
.trax_main.312:
	.loc	3 44 15	#@in 158
	and_m	$1, $f27, $f11
	lw	$f13, 168($sp)
	.loc	3 45 13	#@in 158
	c_olt_s	$1, $f13
	bc1f	.trax_main.314
	nop
.trax_main.313:
	lw	$f8, 148($sp)
	add_s	$f27, $f27, $f8
	.loc	3 46 16	#@in 158
	j	.trax_main.325
	lw	$f10, 272($sp)
.trax_main.314:
	lw	$f12, 164($sp)
	.loc	3 47 13	#@in 158
	c_olt_s	$1, $f12
	bc1f	.trax_main.316.d
	mul_s	$f4, $1, $f9
.trax_main.315:
	lw	$f14, 160($sp)
	mul_s	$1, $f27, $f14
	.loc	3 49 21	#@in 158
	and_m	$4, $1, $f11
	mul_s	$4, $4, $f9
	.loc	3 49 17	#@in 158
	add_s	$3, $1, $4
	lw	$f24, 152($sp)
	mul_s	$f27, $3, $f24
	.loc	3 49 16	#@in 158
	j	.trax_main.325
	lw	$f10, 272($sp)
.trax_main.316:
	mul_s	$f4, $1, $f9
.trax_main.316.d:
	.loc	3 51 12	#@in 158
	add_s	$f27, $f27, $f4
	j	.trax_main.325
	lw	$f10, 272($sp)
.trax_main.317:
	.loc	3 60 45	#@in 157
	c_olt_s	$f1, $zero
	bc1f	.trax_main.324
	.loc	3 54 70	#@in 159
	neg_s	$f12, $f27
.trax_main.318:
	.loc	3 44 15	#@in 160
	and_m	$8, $f12, $f11
	lw	$f13, 168($sp)
	.loc	3 45 13	#@in 160
	c_olt_s	$8, $f13
	bc1f	.trax_main.320
	nop
.trax_main.319:
	lw	$f8, 148($sp)
	.loc	3 46 16	#@in 160
	j	.trax_main.323
	add_s	$f10, $f12, $f8
.trax_main.320:
	lw	$f13, 164($sp)
	.loc	3 47 13	#@in 160
	c_olt_s	$8, $f13
	bc1f	.trax_main.322.d
	mul_s	$8, $8, $f9
.trax_main.321:
	lw	$f14, 160($sp)
	mul_s	$8, $f12, $f14
	.loc	3 49 21	#@in 160
	and_m	$9, $8, $f11
	mul_s	$9, $9, $f9
	.loc	3 49 17	#@in 160
	add_s	$8, $8, $9
	lw	$f24, 152($sp)
	.loc	3 49 16	#@in 160
	j	.trax_main.323
	mul_s	$f10, $8, $f24
.trax_main.322:
	mul_s	$8, $8, $f9
.trax_main.322.d:
	.loc	3 51 12	#@in 160
	add_s	$f10, $f12, $8
.trax_main.323:
	.loc	3 54 55	#@in 159
	neg_s	$f27, $f10
	.loc	3 60 45	#@in 157
	j	.trax_main.325
	lw	$f10, 272($sp)
.trax_main.324:
	lw	$f10, 272($sp)
.trax_main.325:
	.loc	5 23 76	#@in 162
	sub_s	$f8, $f10, $f3
	lw	$f12, 268($sp)
	sw	$f10, 272($sp)
	.loc	5 23 87	#@in 162
	sub_s	$f10, $f12, $f19
	.loc	5 27 67	#@in 164
	mul_s	$f15, $f8, $f8
	.loc	5 27 79	#@in 164
	mul_s	$f17, $f10, $f10
	lw	$19, 264($sp)
	.loc	5 23 98	#@in 162
	sub_s	$f7, $19, $f27
	.loc	5 27 67	#@in 164
	add_s	$f15, $f15, $f17
	.loc	5 27 91	#@in 164
	mul_s	$f17, $f7, $f7
	.loc	5 27 67	#@in 164
	add_s	$f17, $f15, $f17
	FPINVSQRT	$f12, $f17
	.loc	11 58 12	#@in 165
	FPSQRT	$19, $f17
	.loc	5 25 72	#@in 166
	mul_s	$9, $f8, $f12
	.loc	5 25 81	#@in 166
	mul_s	$11, $f10, $f12
	lw	$f8, 24($sp)
	.loc	5 27 67	#@in 167
	mul_s	$f17, $f8, $9
	lw	$f31, 28($sp)
	.loc	5 27 79	#@in 167
	mul_s	$8, $f31, $11
	.loc	5 25 90	#@in 166
	mul_s	$12, $f7, $f12
	.loc	5 27 67	#@in 167
	add_s	$f17, $f17, $8
	lw	$f30, 32($sp)
	.loc	5 27 91	#@in 167
	mul_s	$8, $f30, $12
	.loc	5 27 67	#@in 167
	add_s	$f21, $f17, $8
	.loc	4 85 16	#@in 2
	c_ole_s	$f21, $zero
	bc1f	.trax_main.327
	nop
.trax_main.326:
	lw	$3, 228($sp)
	lw	$6, 232($sp)
	j	.trax_main.431
	lw	$7, 128($sp)
.trax_main.327:
	.loc	7 94 16	#@in 168
	and_m	$26, $9, $f11
	.loc	7 94 37	#@in 168
	and_m	$1, $11, $f11
	.loc	7 95 12	#@in 169
	c_ole_s	$1, $26
	bc1f	.trax_main.332
	sw	$f21, 36($sp)
.trax_main.329:
	.loc	7 94 58	#@in 168
	and_m	$8, $12, $f11
	.loc	7 95 12	#@in 169
	c_ole_s	$8, $26
	bc1f	.trax_main.332.d
	and_m	$8, $12, $f11
.trax_main.330:
	lw	$f1, 224($sp)
	j	.trax_main.333
	lw	$20, 128($sp)
.trax_main.332:
	and_m	$8, $12, $f11
.trax_main.332.d:
	c_ole_s	$8, $1
	lw	$f1, 224($sp)
	lw	$f8, 148($sp)
	move	$20, $f1
	movt	$20, $f8, $fcc0
.trax_main.333:
	lw	$f1, 224($sp)
	.loc	7 96 12	#@in 169
	bne	$20, $f1, .trax_main.335.d
	addiu	$6, $20, 1
.trax_main.334:
	lw	$6, 128($sp)
	j	.trax_main.336
	lw	$f1, 224($sp)
.trax_main.335:
	addiu	$6, $20, 1
.trax_main.335.d:
	lw	$f1, 224($sp)
.trax_main.336:
	lw	$f1, 224($sp)
	.loc	7 97 12	#@in 169
	bne	$6, $f1, .trax_main.338
	nop
.trax_main.337:
	j	.trax_main.339
	lw	$f5, 128($sp)
.trax_main.338:
	addiu	$f5, $6, 1
.trax_main.339:
	.loc	7 89 59	#@in 170
	beqz	$20, .trax_main.342
	move	$f17, $9
.trax_main.341:
	xori	$8, $20, 1
	move	$f17, $12
	movz	$f17, $11, $8
.trax_main.342:
	c_olt_s	$f17, $zero
	move	$fp, $6
	movt	$fp, $f5, $fcc0
	.loc	7 89 59	#@in 171
	beqz	$fp, .trax_main.345
	move	$8, $9
.trax_main.344:
	xori	$10, $fp, 1
	move	$8, $12
	movz	$8, $11, $10
.trax_main.345:
	c_olt_s	$f17, $zero
	movt	$f5, $6, $fcc0
	.loc	7 89 59	#@in 172
	beqz	$f5, .trax_main.348
	move	$10, $9
.trax_main.347:
	xori	$14, $f5, 1
	move	$10, $12
	movz	$10, $11, $14
.trax_main.348:
	.loc	7 89 59	#@in 173
	beqz	$fp, .trax_main.351
	move	$22, $f3
.trax_main.350:
	xori	$14, $fp, 1
	move	$22, $f27
	movz	$22, $f19, $14
.trax_main.351:
	.loc	7 89 59	#@in 174
	beqz	$f5, .trax_main.354
	move	$23, $f3
.trax_main.353:
	xori	$25, $f5, 1
	move	$23, $f27
	movz	$23, $f19, $25
.trax_main.354:
	.loc	7 89 59	#@in 175
	beqz	$20, .trax_main.357
	move	$14, $f3
.trax_main.356:
	xori	$2, $20, 1
	move	$14, $f27
	movz	$14, $f19, $2
.trax_main.357:
	.loc	10 31 16	#@in 177
	sub_s	$2, $f3, $f3
	.loc	10 31 38	#@in 177
	sub_s	$4, $f19, $f19
	.loc	10 31 60	#@in 177
	sub_s	$3, $f27, $f27
	add_s	$4, $2, $4
	.loc	10 31 82	#@in 177
	sub_s	$2, $9, $9
	add_s	$4, $4, $3
	.loc	10 31 104	#@in 177
	sub_s	$3, $11, $11
	add_s	$2, $4, $2
	.loc	10 31 126	#@in 177
	sub_s	$4, $12, $12
	add_s	$2, $2, $3
	add_s	$2, $2, $4
	.loc	10 32 12	#@in 177
	c_eq_s	$2, $zero
	bc1t	.trax_main.359.d
	.loc	10 32 25	#@in 177
	add_s	$1, $26, $1
.trax_main.358:
	.loc	10 32 12	#@in 177
	j	.trax_main.360
	lw	$f0, 128($sp)
.trax_main.359:
	.loc	10 32 25	#@in 177
	add_s	$1, $26, $1
.trax_main.359.d:
	and_m	$3, $12, $f11
	add_s	$2, $1, $3
	c_olt_s	$zero, $2
	lw	$f8, 148($sp)
	move	$f0, $f8
	movf	$f0, $zero, $fcc0
.trax_main.360:
	.loc	10 44 12	#@in 176
	bnez	$f0, .trax_main.362.d
	c_ole_s	$zero, $19
.trax_main.361:
	j	.trax_main.363
	lw	$f7, 128($sp)
.trax_main.362:
	c_ole_s	$zero, $19
.trax_main.362.d:
	lw	$f8, 148($sp)
	move	$f7, $f8
	movf	$f7, $zero, $fcc0
.trax_main.363:
	.loc	8 84 10	#@in 26
	bnez	$f7, .trax_main.365.d
	FPINV	$f4, $12
.trax_main.364:
	lw	$7, 36($sp)
	lw	$f3, 128($sp)
	j	.trax_main.430
	lw	$f17, 128($sp)
.trax_main.365:
	FPINV	$f4, $12
.trax_main.365.d:
	FPINV	$f15, $11
	FPINV	$f0, $9
	c_olt_s	$f4, $zero
	lw	$9, 128($sp)
	lw	$6, 92($sp)
	move	$12, $9
	movt	$12, $6, $fcc0
	c_olt_s	$f15, $zero
	lw	$11, 128($sp)
	move	$24, $11
	movt	$24, $6, $fcc0
	c_olt_s	$f0, $zero
	lw	$25, 128($sp)
	movt	$25, $6, $fcc0
	subu	$f29, $6, $25
	lw	$9, 256($sp)
	sw	$f29, 236($sp)
	subu	$21, $9, $24
	sw	$21, 240($sp)
	.loc	10 71 59	#@in 179
	addu	$26, $15, $f29
	lw	$9, 260($sp)
	subu	$9, $9, $12
	sw	$9, 244($sp)
	.loc	10 72 63	#@in 179
	addu	$27, $15, $21
	.loc	10 71 59	#@in 179
	LOAD	$26, $26, 0
	.loc	10 71 17	#@in 179
	addu	$f8, $15, $25
	.loc	10 73 63	#@in 179
	addu	$f1, $15, $9
	.loc	10 72 63	#@in 179
	LOAD	$3, $27, 0
	addu	$9, $15, $24
	.loc	10 71 17	#@in 179
	LOAD	$f12, $f8, 0
	.loc	10 73 63	#@in 179
	LOAD	$f7, $f1, 0
	addu	$27, $15, $12
	.loc	10 72 17	#@in 179
	LOAD	$11, $9, 1
	.loc	10 73 17	#@in 179
	LOAD	$9, $27, 2
	.loc	10 71 59	#@in 179
	sub_s	$6, $26, $f3
	.loc	10 72 63	#@in 179
	sub_s	$f2, $3, $f19
	.loc	10 71 17	#@in 179
	sub_s	$26, $f12, $f3
	.loc	10 73 63	#@in 179
	sub_s	$f10, $f7, $f27
	.loc	10 71 58	#@in 179
	mul_s	$f1, $6, $f0
	.loc	10 72 17	#@in 179
	sub_s	$11, $11, $f19
	.loc	10 72 62	#@in 179
	mul_s	$f7, $f2, $f15
	.loc	10 73 17	#@in 179
	sub_s	$9, $9, $f27
	.loc	10 71 16	#@in 179
	mul_s	$26, $26, $f0
	.loc	10 73 62	#@in 179
	mul_s	$f14, $f10, $f4
	mul_s	$f8, $f1, $f18
	.loc	10 72 16	#@in 179
	mul_s	$11, $11, $f15
	mul_s	$f7, $f7, $f18
	.loc	10 73 16	#@in 179
	mul_s	$9, $9, $f4
	FPMAX	$26, $26, $zero
	mul_s	$f10, $f14, $f18
	.loc	10 76 28	#@in 179
	FPMIN	$f12, $f8, $19
	.loc	10 75 20	#@in 179
	FPMAX	$11, $11, $26
	.loc	10 76 20	#@in 179
	FPMIN	$f12, $f7, $f12
	.loc	10 75 12	#@in 179
	FPMAX	$f8, $9, $11
	.loc	10 76 12	#@in 179
	FPMIN	$f10, $f10, $f12
	.loc	10 87 12	#@in 178
	c_ole_s	$f8, $f10
	bc1t	.trax_main.367.d
	.loc	6 10 17	#@in 26
	c_ole_s	$5, $f8
.trax_main.366:
	lw	$7, 36($sp)
	lw	$f3, 128($sp)
	.loc	10 87 12	#@in 178
	j	.trax_main.430
	lw	$f17, 128($sp)
.trax_main.367:
	.loc	6 10 17	#@in 26
	c_ole_s	$5, $f8
.trax_main.367.d:
	bc1f	.trax_main.369.d
	.loc	11 48 12	#@in 180
	div_s	$f10, $8, $f17
.trax_main.368:
	lw	$7, 36($sp)
	lw	$f3, 128($sp)
	.loc	6 10 17	#@in 26
	j	.trax_main.430
	lw	$f17, 128($sp)
.trax_main.369:
	.loc	11 48 12	#@in 180
	div_s	$f10, $8, $f17
.trax_main.369.d:
	.loc	11 48 12	#@in 181
	div_s	$27, $10, $f17
	FPINV	$1, $f17
	.loc	8 94 17	#@in 26
	addiu	$11, $sp, 1396
	lw	$8, 128($sp)
	lw	$26, 128($sp)
.trax_main.370:
	sll	$9, $26, 3
	.loc	8 87 20	#@in 26
	addu	$9, $15, $9
	.loc	8 88 21	#@in 26
	LOAD	$f7, $9, 6
	.loc	8 90 21	#@in 26
	bgez	$f7, .trax_main.379
	LOAD	$26, $9, 7
.trax_main.371:
	sll	$9, $26, 3
	.loc	8 91 41	#@in 26
	addu	$f13, $15, $9
	lw	$f29, 236($sp)
	.loc	10 71 59	#@in 183
	addu	$2, $f13, $f29
	lw	$21, 240($sp)
	.loc	10 72 63	#@in 183
	addu	$10, $f13, $21
	.loc	10 71 59	#@in 183
	LOAD	$f12, $2, 0
	.loc	10 71 17	#@in 183
	addu	$f1, $f13, $25
	lw	$9, 244($sp)
	.loc	10 73 63	#@in 183
	addu	$f14, $f13, $9
	.loc	10 72 63	#@in 183
	LOAD	$f2, $10, 0
	addu	$f7, $f13, $24
	.loc	10 71 17	#@in 183
	LOAD	$9, $f1, 0
	.loc	10 73 63	#@in 183
	LOAD	$6, $f14, 0
	LOAD	$3, $2, 8
	addu	$f13, $f13, $12
	.loc	10 72 17	#@in 183
	LOAD	$4, $f7, 1
	LOAD	$2, $10, 8
	.loc	10 73 17	#@in 183
	LOAD	$10, $f13, 2
	.loc	10 71 59	#@in 183
	sub_s	$f12, $f12, $f3
	LOAD	$f8, $f1, 8
	LOAD	$f1, $f14, 8
	.loc	10 72 63	#@in 183
	sub_s	$f2, $f2, $f19
	LOAD	$f17, $f7, 9
	.loc	10 71 17	#@in 183
	sub_s	$7, $9, $f3
	.loc	10 73 63	#@in 183
	sub_s	$6, $6, $f27
	.loc	10 71 58	#@in 183
	mul_s	$f21, $f12, $f0
	LOAD	$9, $f13, 10
	sub_s	$f7, $3, $f3
	.loc	10 72 17	#@in 183
	sub_s	$3, $4, $f19
	.loc	10 72 62	#@in 183
	mul_s	$f30, $f2, $f15
	sub_s	$f14, $2, $f19
	.loc	10 73 17	#@in 183
	sub_s	$4, $10, $f27
	.loc	10 71 16	#@in 183
	mul_s	$f2, $7, $f0
	.loc	10 73 62	#@in 183
	mul_s	$f12, $6, $f4
	mul_s	$f13, $f21, $f18
	sub_s	$6, $f8, $f3
	sub_s	$f1, $f1, $f27
	mul_s	$f7, $f7, $f0
	.loc	10 72 16	#@in 183
	mul_s	$2, $3, $f15
	mul_s	$10, $f30, $f18
	sub_s	$3, $f17, $f19
	mul_s	$f14, $f14, $f15
	.loc	10 73 16	#@in 183
	mul_s	$4, $4, $f4
	FPMAX	$7, $f2, $zero
	mul_s	$f2, $f12, $f18
	.loc	10 76 28	#@in 183
	FPMIN	$f12, $f13, $19
	sub_s	$f8, $9, $f27
	mul_s	$6, $6, $f0
	mul_s	$f1, $f1, $f4
	mul_s	$f17, $f7, $f18
	.loc	10 75 20	#@in 183
	FPMAX	$f7, $2, $7
	.loc	10 76 20	#@in 183
	FPMIN	$7, $10, $f12
	mul_s	$10, $3, $f15
	mul_s	$2, $f14, $f18
	.loc	10 75 12	#@in 183
	FPMAX	$9, $4, $f7
	.loc	10 76 12	#@in 183
	FPMIN	$7, $f2, $7
	mul_s	$3, $f8, $f4
	FPMAX	$6, $6, $zero
	mul_s	$4, $f1, $f18
	FPMIN	$f1, $f17, $19
	c_ole_s	$9, $7
	FPMAX	$10, $10, $6
	FPMIN	$6, $2, $f1
	movf	$9, $5, $fcc0
	FPMAX	$2, $3, $10
	FPMIN	$10, $4, $6
	c_ole_s	$2, $10
	movf	$2, $5, $fcc0
	.loc	8 93 17	#@in 26
	c_olt_s	$9, $5
	bc1f	.trax_main.375
	addiu	$10, $26, 1
.trax_main.372:
	.loc	8 93 23	#@in 26
	c_olt_s	$2, $5
	bc1f	.trax_main.378.d
	c_olt_s	$9, $5
.trax_main.374:
	sll	$9, $8, 2
	.loc	8 94 17	#@in 26
	addu	$9, $11, $9
	sw	$10, 0($9)
	.loc	8 95 17	#@in 26
	j	.trax_main.370
	addiu	$8, $8, 1
.trax_main.375:
	.loc	8 98 23	#@in 26
	c_olt_s	$2, $5
	bc1f	.trax_main.427
	nop
.trax_main.378:
	c_olt_s	$9, $5
.trax_main.378.d:
	movt	$10, $26, $fcc0
	.loc	8 99 24	#@in 26
	j	.trax_main.370
	move	$26, $10
.trax_main.379:
	.loc	8 103 33	#@in 26
	blez	$f7, .trax_main.427
	nop
.trax_main.380:
	lw	$9, 128($sp)
.trax_main.382:
	.loc	7 184 30	#@in 29
	addu	$2, $26, $f5
	.loc	7 184 46	#@in 29
	addu	$3, $26, $20
	.loc	7 184 14	#@in 29
	addu	$f1, $26, $fp
	.loc	7 187 37	#@in 29
	LOAD	$f17, $2, 6
	.loc	7 185 37	#@in 29
	LOAD	$10, $2, 0
	.loc	7 186 57	#@in 29
	LOAD	$6, $3, 3
	.loc	7 185 57	#@in 29
	LOAD	$f2, $3, 0
	.loc	7 187 57	#@in 29
	LOAD	$3, $3, 6
	.loc	7 186 37	#@in 29
	LOAD	$4, $2, 3
	.loc	7 186 17	#@in 29
	LOAD	$2, $f1, 3
	.loc	7 185 17	#@in 29
	LOAD	$f28, $f1, 0
	.loc	7 187 17	#@in 29
	LOAD	$f1, $f1, 6
	.loc	7 191 48	#@in 29
	sub_s	$f8, $f17, $10
	.loc	7 191 96	#@in 29
	sub_s	$7, $6, $f2
	.loc	7 191 59	#@in 29
	sub_s	$16, $3, $f2
	.loc	7 191 85	#@in 29
	sub_s	$f12, $4, $10
	.loc	7 191 74	#@in 29
	sub_s	$f13, $2, $f28
	.loc	7 191 37	#@in 29
	sub_s	$f14, $f1, $f28
	.loc	5 31 15	#@in 184
	mul_s	$f21, $f8, $7
	.loc	5 31 27	#@in 184
	mul_s	$21, $16, $f12
	.loc	5 31 38	#@in 184
	mul_s	$16, $16, $f13
	.loc	5 31 50	#@in 184
	mul_s	$f23, $f14, $7
	.loc	5 31 15	#@in 184
	sub_s	$7, $f21, $21
	.loc	5 31 38	#@in 184
	sub_s	$16, $16, $f23
	.loc	5 31 61	#@in 184
	mul_s	$f12, $f14, $f12
	.loc	5 31 73	#@in 184
	mul_s	$f8, $f8, $f13
	.loc	5 27 67	#@in 185
	mul_s	$7, $7, $7
	.loc	5 27 79	#@in 185
	mul_s	$f13, $16, $16
	.loc	5 31 61	#@in 184
	sub_s	$f8, $f12, $f8
	.loc	5 27 67	#@in 185
	add_s	$7, $7, $f13
	.loc	5 27 91	#@in 185
	mul_s	$f8, $f8, $f8
	.loc	5 27 67	#@in 185
	add_s	$7, $7, $f8
	.loc	7 192 29	#@in 29
	c_eq_s	$7, $zero
	bc1t	.trax_main.424
	.loc	7 197 52	#@in 29
	sub_s	$3, $3, $14
.trax_main.384:
	.loc	7 196 52	#@in 29
	sub_s	$6, $6, $14
	.loc	7 197 16	#@in 29
	sub_s	$7, $f1, $22
	.loc	7 200 21	#@in 29
	mul_s	$f1, $f10, $3
	.loc	7 196 34	#@in 29
	sub_s	$4, $4, $23
	.loc	7 199 43	#@in 29
	mul_s	$f8, $27, $6
	.loc	7 197 34	#@in 29
	sub_s	$f12, $f17, $23
	.loc	7 200 43	#@in 29
	mul_s	$f13, $27, $3
	.loc	7 196 16	#@in 29
	sub_s	$f14, $2, $22
	.loc	7 199 21	#@in 29
	mul_s	$16, $f10, $6
	.loc	7 200 16	#@in 29
	sub_s	$2, $7, $f1
	.loc	7 199 38	#@in 29
	sub_s	$f1, $4, $f8
	.loc	7 200 38	#@in 29
	sub_s	$f17, $f12, $f13
	.loc	7 199 16	#@in 29
	sub_s	$f23, $f14, $16
	.loc	7 143 15	#@in 186
	mul_s	$f30, $2, $f1
	.loc	7 143 23	#@in 186
	mul_s	$f21, $f17, $f23
	.loc	7 143 15	#@in 186
	sub_s	$4, $f30, $f21
	.loc	7 144 23	#@in 186
	c_eq_s	$4, $zero
	bc1f	.trax_main.387
	nop
.trax_main.386:
	.loc	7 133 16	#@in 187
	mul_s	$4, $f16, $2
	.loc	7 133 34	#@in 187
	mul_s	$7, $f16, $f1
	.loc	7 133 16	#@in 188
	mul_s	$f8, $f16, $f17
	.loc	7 133 34	#@in 188
	mul_s	$f12, $f16, $f23
	.loc	7 134 22	#@in 187
	sub_s	$f13, $4, $2
	.loc	7 134 42	#@in 187
	sub_s	$f14, $7, $f1
	.loc	7 134 22	#@in 188
	sub_s	$f24, $f8, $f17
	.loc	7 134 42	#@in 188
	sub_s	$f29, $f12, $f23
	.loc	7 134 16	#@in 187
	sub_s	$4, $4, $f13
	.loc	7 134 36	#@in 187
	sub_s	$16, $7, $f14
	.loc	7 134 16	#@in 188
	sub_s	$f8, $f8, $f24
	.loc	7 134 36	#@in 188
	sub_s	$f14, $f12, $f29
	.loc	7 135 16	#@in 187
	sub_s	$f13, $2, $4
	.loc	7 136 29	#@in 187
	mul_s	$7, $4, $16
	.loc	7 135 16	#@in 188
	sub_s	$f31, $f17, $f8
	.loc	7 136 29	#@in 188
	mul_s	$f24, $f8, $f14
	.loc	7 135 29	#@in 187
	sub_s	$f12, $f1, $16
	.loc	7 136 25	#@in 187
	sub_s	$7, $f30, $7
	.loc	7 136 40	#@in 187
	mul_s	$f29, $f13, $16
	.loc	7 135 29	#@in 188
	sub_s	$16, $f23, $f14
	.loc	7 136 25	#@in 188
	sub_s	$f21, $f21, $f24
	.loc	7 136 40	#@in 188
	mul_s	$21, $f31, $f14
	.loc	7 136 24	#@in 187
	sub_s	$f14, $7, $f29
	.loc	7 136 51	#@in 187
	mul_s	$7, $4, $f12
	.loc	7 136 24	#@in 188
	sub_s	$4, $f21, $21
	.loc	7 136 51	#@in 188
	mul_s	$f21, $f8, $16
	.loc	7 136 12	#@in 187
	mul_s	$f8, $f13, $f12
	.loc	7 136 23	#@in 187
	sub_s	$f12, $f14, $7
	.loc	7 136 12	#@in 188
	mul_s	$7, $f31, $16
	.loc	7 136 23	#@in 188
	sub_s	$4, $4, $f21
	.loc	7 136 12	#@in 187
	sub_s	$f8, $f8, $f12
	.loc	7 136 12	#@in 188
	sub_s	$4, $7, $4
	.loc	7 145 13	#@in 186
	sub_s	$4, $f8, $4
.trax_main.387:
	.loc	7 195 52	#@in 29
	sub_s	$f21, $f2, $14
	.loc	7 195 16	#@in 29
	sub_s	$7, $f28, $22
	.loc	7 198 21	#@in 29
	mul_s	$f2, $f10, $f21
	.loc	7 195 34	#@in 29
	sub_s	$f8, $10, $23
	.loc	7 198 43	#@in 29
	mul_s	$f12, $27, $f21
	.loc	7 198 16	#@in 29
	sub_s	$10, $7, $f2
	.loc	7 198 38	#@in 29
	sub_s	$f2, $f8, $f12
	.loc	7 143 15	#@in 189
	mul_s	$f31, $10, $f17
	.loc	7 143 23	#@in 189
	mul_s	$f30, $f2, $2
	.loc	7 143 15	#@in 189
	sub_s	$f28, $f31, $f30
	.loc	7 144 23	#@in 189
	c_eq_s	$f28, $zero
	bc1f	.trax_main.390.d
	.loc	7 143 15	#@in 190
	mul_s	$f8, $f23, $f2
.trax_main.389:
	.loc	7 133 16	#@in 191
	mul_s	$7, $f16, $10
	mul_s	$f12, $f16, $f17
	.loc	7 133 16	#@in 192
	mul_s	$f13, $f16, $f2
	mul_s	$f14, $f16, $2
	.loc	7 134 22	#@in 191
	sub_s	$f8, $7, $10
	sub_s	$16, $f12, $f17
	.loc	7 134 22	#@in 192
	sub_s	$f24, $f13, $f2
	sub_s	$f29, $f14, $2
	.loc	7 134 16	#@in 191
	sub_s	$f8, $7, $f8
	sub_s	$16, $f12, $16
	.loc	7 134 16	#@in 192
	sub_s	$f28, $f13, $f24
	sub_s	$f24, $f14, $f29
	.loc	7 135 16	#@in 191
	sub_s	$f13, $10, $f8
	.loc	7 136 29	#@in 191
	mul_s	$7, $f8, $16
	.loc	7 135 16	#@in 192
	sub_s	$f14, $f2, $f28
	.loc	7 136 29	#@in 192
	mul_s	$f29, $f28, $f24
	sub_s	$f12, $f17, $16
	.loc	7 136 25	#@in 191
	sub_s	$7, $f31, $7
	.loc	7 136 40	#@in 191
	mul_s	$f31, $f13, $16
	sub_s	$16, $2, $f24
	.loc	7 136 25	#@in 192
	sub_s	$f29, $f30, $f29
	.loc	7 136 40	#@in 192
	mul_s	$21, $f14, $f24
	.loc	7 136 24	#@in 191
	sub_s	$7, $7, $f31
	.loc	7 136 51	#@in 191
	mul_s	$f24, $f8, $f12
	.loc	7 136 24	#@in 192
	sub_s	$f8, $f29, $21
	.loc	7 136 51	#@in 192
	mul_s	$f28, $f28, $16
	.loc	7 136 12	#@in 191
	mul_s	$f12, $f13, $f12
	.loc	7 136 23	#@in 191
	sub_s	$f13, $7, $f24
	.loc	7 136 12	#@in 192
	mul_s	$7, $f14, $16
	.loc	7 136 23	#@in 192
	sub_s	$f8, $f8, $f28
	.loc	7 136 12	#@in 191
	sub_s	$f12, $f12, $f13
	.loc	7 136 12	#@in 192
	sub_s	$7, $7, $f8
	.loc	7 145 13	#@in 189
	sub_s	$f28, $f12, $7
.trax_main.390:
	.loc	7 143 15	#@in 190
	mul_s	$f8, $f23, $f2
.trax_main.390.d:
	.loc	7 143 23	#@in 190
	mul_s	$f31, $f1, $10
	.loc	7 143 15	#@in 190
	sub_s	$f30, $f8, $f31
	.loc	7 144 23	#@in 190
	c_eq_s	$f30, $zero
	bc1f	.trax_main.393.d
	.loc	7 204 14	#@in 29
	c_olt_s	$4, $zero
.trax_main.392:
	mul_s	$7, $f16, $f23
	mul_s	$f12, $f16, $f2
	mul_s	$f13, $f16, $f1
	mul_s	$f14, $f16, $10
	sub_s	$16, $7, $f23
	sub_s	$f24, $f12, $f2
	sub_s	$21, $f13, $f1
	sub_s	$f29, $f14, $10
	sub_s	$f30, $7, $16
	sub_s	$7, $f12, $f24
	sub_s	$f13, $f13, $21
	sub_s	$16, $f14, $f29
	sub_s	$f14, $f23, $f30
	.loc	7 136 29	#@in 193
	mul_s	$21, $f30, $7
	sub_s	$f12, $f1, $f13
	.loc	7 136 29	#@in 194
	mul_s	$f29, $f13, $16
	sub_s	$f24, $f2, $7
	.loc	7 136 25	#@in 193
	sub_s	$f8, $f8, $21
	.loc	7 136 40	#@in 193
	mul_s	$21, $f14, $7
	sub_s	$7, $10, $16
	.loc	7 136 25	#@in 194
	sub_s	$f29, $f31, $f29
	.loc	7 136 40	#@in 194
	mul_s	$16, $f12, $16
	.loc	7 136 24	#@in 193
	sub_s	$f8, $f8, $21
	.loc	7 136 51	#@in 193
	mul_s	$21, $f30, $f24
	.loc	7 136 24	#@in 194
	sub_s	$16, $f29, $16
	.loc	7 136 51	#@in 194
	mul_s	$f29, $f13, $7
	.loc	7 136 12	#@in 193
	mul_s	$f13, $f14, $f24
	.loc	7 136 23	#@in 193
	sub_s	$f14, $f8, $21
	.loc	7 136 12	#@in 194
	mul_s	$7, $f12, $7
	.loc	7 136 23	#@in 194
	sub_s	$f8, $16, $f29
	.loc	7 136 12	#@in 193
	sub_s	$f12, $f13, $f14
	.loc	7 136 12	#@in 194
	sub_s	$7, $7, $f8
	.loc	7 145 13	#@in 190
	sub_s	$f30, $f12, $7
.trax_main.393:
	.loc	7 204 14	#@in 29
	c_olt_s	$4, $zero
.trax_main.393.d:
	bc1t	.trax_main.400.d
	.loc	7 204 52	#@in 29
	c_olt_s	$zero, $4
.trax_main.395:
	.loc	7 204 26	#@in 29
	c_olt_s	$f28, $zero
	bc1t	.trax_main.400.d
	.loc	7 204 52	#@in 29
	c_olt_s	$zero, $4
.trax_main.397:
	.loc	7 204 38	#@in 29
	c_olt_s	$f30, $zero
	bc1f	.trax_main.407.d
	.loc	7 206 17	#@in 29
	add_s	$f12, $4, $f28
.trax_main.400:
	.loc	7 204 52	#@in 29
	c_olt_s	$zero, $4
.trax_main.400.d:
	bc1t	.trax_main.424
	.loc	7 204 64	#@in 29
	c_olt_s	$zero, $f28
.trax_main.402:
	bc1t	.trax_main.424
	.loc	7 204 76	#@in 29
	c_olt_s	$zero, $f30
.trax_main.404:
	bc1t	.trax_main.424
	nop
.trax_main.407:
	.loc	7 206 17	#@in 29
	add_s	$f12, $4, $f28
.trax_main.407.d:
	add_s	$f31, $f12, $f30
	.loc	7 207 11	#@in 29
	and_m	$f12, $f31, $f11
	.loc	7 207 24	#@in 29
	c_olt_s	$zero, $f12
	bc1f	.trax_main.424
	mul_s	$f12, $1, $f21
.trax_main.409:
	mul_s	$f13, $1, $6
	mul_s	$f12, $4, $f12
	mul_s	$f13, $f28, $f13
	mul_s	$f14, $1, $3
	add_s	$f12, $f12, $f13
	mul_s	$f13, $f30, $f14
	.loc	7 211 16	#@in 29
	c_olt_s	$f31, $zero
	bc1f	.trax_main.412
	add_s	$f8, $f12, $f13
.trax_main.410:
	.loc	7 211 29	#@in 29
	neg_s	$f8, $f8
.trax_main.412:
	.loc	7 212 16	#@in 29
	c_olt_s	$f31, $zero
	bc1f	.trax_main.415
	move	$7, $f31
.trax_main.414:
	.loc	7 212 29	#@in 29
	neg_s	$7, $f31
.trax_main.415:
	mul_s	$f12, $zero, $7
	.loc	7 213 16	#@in 29
	c_olt_s	$f12, $f8
	bc1f	.trax_main.424
	.loc	7 213 35	#@in 29
	mul_s	$7, $19, $7
.trax_main.417:
	c_ole_s	$f8, $7
	bc1f	.trax_main.424
	mul_s	$f21, $1, $f21
.trax_main.419:
	mul_s	$6, $1, $6
	mul_s	$3, $1, $3
	.loc	7 219 32	#@in 29
	and_m	$f8, $f21, $f11
	.loc	7 219 43	#@in 29
	and_m	$f12, $6, $f11
	.loc	7 221 32	#@in 29
	and_m	$7, $f2, $f11
	.loc	7 221 43	#@in 29
	and_m	$f1, $f1, $f11
	.loc	7 219 28	#@in 29
	FPMAX	$f12, $f8, $f12
	.loc	7 219 55	#@in 29
	and_m	$f13, $3, $f11
	.loc	7 221 28	#@in 29
	FPMAX	$7, $7, $f1
	.loc	7 221 55	#@in 29
	and_m	$f2, $f17, $f11
	.loc	7 219 24	#@in 29
	FPMAX	$f1, $f12, $f13
	.loc	7 220 32	#@in 29
	and_m	$f12, $10, $f11
	.loc	7 220 43	#@in 29
	and_m	$f13, $f23, $f11
	.loc	7 221 24	#@in 29
	FPMAX	$f2, $7, $f2
	.loc	7 220 28	#@in 29
	FPMAX	$f12, $f12, $f13
	.loc	7 220 55	#@in 29
	and_m	$f14, $2, $f11
	.loc	7 224 40	#@in 29
	add_s	$f13, $f2, $f1
	.loc	7 220 24	#@in 29
	FPMAX	$7, $f12, $f14
	.loc	7 52 21	#@in 29
	mul_s	$f8, $f6, $7
	.loc	7 54 21	#@in 29
	mul_s	$f12, $18, $f13
	.loc	7 223 40	#@in 29
	add_s	$f13, $7, $f1
	FPINV	$10, $f31
	.loc	7 52 21	#@in 29
	mul_s	$f8, $f8, $f2
	.loc	7 225 65	#@in 29
	mul_s	$f12, $f12, $7
	.loc	7 54 21	#@in 29
	mul_s	$f13, $18, $f13
	.loc	7 52 21	#@in 29
	add_s	$f8, $f8, $f12
	.loc	7 225 84	#@in 29
	mul_s	$f2, $f13, $f2
	.loc	7 226 31	#@in 29
	and_m	$2, $4, $f11
	.loc	7 226 41	#@in 29
	and_m	$7, $f28, $f11
	.loc	7 226 27	#@in 29
	FPMAX	$2, $2, $7
	.loc	7 226 52	#@in 29
	and_m	$7, $f30, $f11
	.loc	7 52 21	#@in 29
	add_s	$f8, $f8, $f2
	.loc	7 226 23	#@in 29
	FPMAX	$f2, $2, $7
	.loc	7 53 21	#@in 29
	mul_s	$2, $17, $f2
	mul_s	$f12, $f26, $f8
	mul_s	$f8, $2, $f1
	.loc	7 227 64	#@in 29
	mul_s	$f12, $f12, $f1
	.loc	7 53 21	#@in 29
	mul_s	$f13, $17, $f1
	mul_s	$4, $4, $f21
	mul_s	$6, $f28, $6
	add_s	$f8, $f8, $f12
	.loc	7 227 83	#@in 29
	mul_s	$f12, $f13, $f2
	add_s	$4, $4, $6
	mul_s	$6, $f30, $3
	.loc	7 53 21	#@in 29
	add_s	$f8, $f8, $f12
	add_s	$4, $4, $6
	.loc	7 227 25	#@in 29
	mul_s	$f8, $f25, $f8
	.loc	7 227 102	#@in 29
	and_m	$f13, $10, $f11
	.loc	7 216 15	#@in 29
	mul_s	$f12, $4, $10
	.loc	7 227 25	#@in 29
	mul_s	$f8, $f8, $f13
	.loc	7 228 19	#@in 29
	c_olt_s	$f8, $f12
	bc1f	.trax_main.424
	.loc	6 10 17	#@in 26
	c_olt_s	$f12, $5
.trax_main.421:
	bc1f	.trax_main.424.d
	addiu	$9, $9, 1
.trax_main.422:
	lw	$7, 36($sp)
	lw	$f3, 148($sp)
	j	.trax_main.430
	lw	$f17, 128($sp)
.trax_main.424:
	addiu	$9, $9, 1
.trax_main.424.d:
	.loc	8 103 33	#@in 26
	bne	$9, $f7, .trax_main.382
	addiu	$26, $26, 11
.trax_main.427:
	.loc	8 108 19	#@in 26
	bnez	$8, .trax_main.429.d
	sll	$9, $8, 2
.trax_main.428:
	lw	$7, 36($sp)
	lw	$f3, 128($sp)
	j	.trax_main.430
	lw	$f17, 128($sp)
.trax_main.429:
	sll	$9, $8, 2
.trax_main.429.d:
	addu	$9, $11, $9
	.loc	8 110 16	#@in 26
	lw	$26, -4($9)
	.loc	8 110 9	#@in 26
	j	.trax_main.370
	.loc	8 110 22	#@in 26
	addiu	$8, $8, -1
.trax_main.430:
	lw	$f17, 128($sp)
	movn	$7, $f17, $f3
	lw	$3, 228($sp)
	lw	$6, 232($sp)
.trax_main.431:
	lw	$3, 228($sp)
	lw	$6, 232($sp)
	.loc	7 95 12	#@in 24
	c_ole_s	$3, $6
	bc1t	.trax_main.433
	nop
.trax_main.432:
	j	.trax_main.436
	lw	$f4, 220($sp)
.trax_main.433:
	lw	$f0, 220($sp)
	and_m	$f12, $f0, $f11
	lw	$6, 232($sp)
	c_ole_s	$f12, $6
	bc1f	.trax_main.435
	nop
.trax_main.434:
	lw	$f1, 224($sp)
	j	.trax_main.437
	lw	$f15, 128($sp)
.trax_main.435:
	lw	$f4, 220($sp)
.trax_main.436:
	lw	$f4, 220($sp)
	and_m	$f14, $f4, $f11
	lw	$3, 228($sp)
	c_ole_s	$f14, $3
	lw	$f1, 224($sp)
	lw	$f8, 148($sp)
	move	$f15, $f1
	movt	$f15, $f8, $fcc0
.trax_main.437:
	lw	$f1, 224($sp)
	.loc	7 96 12	#@in 24
	bne	$f15, $f1, .trax_main.439.d
	addiu	$10, $f15, 1
.trax_main.438:
	lw	$10, 128($sp)
	j	.trax_main.440
	lw	$f1, 224($sp)
.trax_main.439:
	addiu	$10, $f15, 1
.trax_main.439.d:
	lw	$f1, 224($sp)
.trax_main.440:
	lw	$f1, 224($sp)
	.loc	7 97 12	#@in 24
	bne	$10, $f1, .trax_main.442
	nop
.trax_main.441:
	j	.trax_main.443
	lw	$f1, 128($sp)
.trax_main.442:
	addiu	$f1, $10, 1
.trax_main.443:
	.loc	7 89 59	#@in 195
	bnez	$f15, .trax_main.445.d
	xori	$9, $f15, 1
.trax_main.444:
	j	.trax_main.446
	lw	$8, 40($sp)
.trax_main.445:
	xori	$9, $f15, 1
.trax_main.445.d:
	lw	$8, 220($sp)
	lw	$16, 4($sp)
	movz	$8, $16, $9
.trax_main.446:
	c_olt_s	$8, $zero
	move	$f17, $10
	movt	$f17, $f1, $fcc0
	.loc	7 89 59	#@in 196
	bnez	$f17, .trax_main.448.d
	xori	$11, $f17, 1
.trax_main.447:
	j	.trax_main.449
	lw	$9, 40($sp)
.trax_main.448:
	xori	$11, $f17, 1
.trax_main.448.d:
	lw	$9, 220($sp)
	lw	$16, 4($sp)
	movz	$9, $16, $11
.trax_main.449:
	c_olt_s	$8, $zero
	movt	$f1, $10, $fcc0
	.loc	7 89 59	#@in 197
	beqz	$f1, .trax_main.452
	xori	$10, $f1, 1
.trax_main.451:
	lw	$11, 220($sp)
	lw	$16, 4($sp)
	movz	$11, $16, $10
	sw	$11, 220($sp)
	lw	$at, 220($sp)
	sw	$at, 40($sp)
.trax_main.452:
	.loc	7 89 59	#@in 198
	beqz	$f17, .trax_main.455
	move	$25, $13
.trax_main.454:
	xori	$10, $f17, 1
	move	$25, $f22
	movz	$25, $f20, $10
.trax_main.455:
	.loc	7 89 59	#@in 199
	beqz	$f1, .trax_main.458
	move	$4, $13
.trax_main.457:
	xori	$10, $f1, 1
	move	$4, $f22
	movz	$4, $f20, $10
.trax_main.458:
	.loc	7 89 59	#@in 200
	beqz	$f15, .trax_main.461
	xori	$10, $f15, 1
.trax_main.460:
	movz	$f22, $f20, $10
	move	$13, $f22
.trax_main.461:
	.loc	11 48 12	#@in 201
	div_s	$24, $9, $8
	lw	$f23, 40($sp)
	.loc	11 48 12	#@in 202
	div_s	$14, $f23, $8
	lw	$f2, 20($sp)
	.loc	7 184 46	#@in 205
	addu	$26, $f2, $f15
	.loc	7 187 57	#@in 205
	LOAD	$9, $26, 6
	.loc	7 186 57	#@in 205
	LOAD	$11, $26, 3
	.loc	7 184 14	#@in 205
	addu	$3, $f2, $f17
	.loc	7 184 30	#@in 205
	addu	$27, $f2, $f1
	.loc	7 187 17	#@in 205
	LOAD	$12, $3, 6
	.loc	7 186 37	#@in 205
	LOAD	$2, $27, 3
	.loc	7 187 37	#@in 205
	LOAD	$6, $27, 6
	.loc	7 186 17	#@in 205
	LOAD	$10, $3, 3
	.loc	7 197 52	#@in 205
	sub_s	$f15, $9, $13
	.loc	7 196 52	#@in 205
	sub_s	$9, $11, $13
	.loc	7 197 16	#@in 205
	sub_s	$1, $12, $25
	.loc	7 196 34	#@in 205
	sub_s	$11, $2, $4
	.loc	7 197 34	#@in 205
	sub_s	$2, $6, $4
	.loc	7 200 21	#@in 205
	mul_s	$6, $24, $f15
	.loc	7 199 43	#@in 205
	mul_s	$f0, $14, $9
	.loc	7 200 43	#@in 205
	mul_s	$f1, $14, $f15
	.loc	7 196 16	#@in 205
	sub_s	$10, $10, $25
	.loc	7 199 21	#@in 205
	mul_s	$f2, $24, $9
	.loc	7 200 16	#@in 205
	sub_s	$12, $1, $6
	.loc	7 199 38	#@in 205
	sub_s	$f4, $11, $f0
	.loc	7 200 38	#@in 205
	sub_s	$6, $2, $f1
	.loc	7 199 16	#@in 205
	sub_s	$10, $10, $f2
	.loc	7 143 15	#@in 206
	mul_s	$2, $12, $f4
	.loc	7 143 23	#@in 206
	mul_s	$1, $6, $10
	.loc	7 143 15	#@in 206
	sub_s	$11, $2, $1
	.loc	7 144 23	#@in 206
	c_eq_s	$11, $zero
	bc1f	.trax_main.464
	.loc	7 133 16	#@in 207
	mul_s	$f0, $f16, $12
.trax_main.463:
	.loc	7 133 34	#@in 207
	mul_s	$f1, $f16, $f4
	.loc	7 133 16	#@in 208
	mul_s	$11, $f16, $6
	.loc	7 133 34	#@in 208
	mul_s	$f2, $f16, $10
	.loc	7 134 22	#@in 207
	sub_s	$f3, $f0, $12
	.loc	7 134 42	#@in 207
	sub_s	$f5, $f1, $f4
	.loc	7 134 22	#@in 208
	sub_s	$f8, $11, $6
	.loc	7 134 42	#@in 208
	sub_s	$f10, $f2, $10
	.loc	7 134 16	#@in 207
	sub_s	$f0, $f0, $f3
	.loc	7 134 36	#@in 207
	sub_s	$f7, $f1, $f5
	.loc	7 134 16	#@in 208
	sub_s	$11, $11, $f8
	.loc	7 134 36	#@in 208
	sub_s	$f5, $f2, $f10
	.loc	7 135 16	#@in 207
	sub_s	$f1, $12, $f0
	.loc	7 136 29	#@in 207
	mul_s	$f8, $f0, $f7
	.loc	7 135 16	#@in 208
	sub_s	$f2, $6, $11
	.loc	7 136 29	#@in 208
	mul_s	$f10, $11, $f5
	.loc	7 135 29	#@in 207
	sub_s	$f3, $f4, $f7
	.loc	7 136 25	#@in 207
	sub_s	$f8, $2, $f8
	.loc	7 136 40	#@in 207
	mul_s	$f7, $f1, $f7
	.loc	7 135 29	#@in 208
	sub_s	$2, $10, $f5
	.loc	7 136 25	#@in 208
	sub_s	$1, $1, $f10
	.loc	7 136 40	#@in 208
	mul_s	$f10, $f2, $f5
	.loc	7 136 24	#@in 207
	sub_s	$f5, $f8, $f7
	.loc	7 136 51	#@in 207
	mul_s	$f7, $f0, $f3
	.loc	7 136 24	#@in 208
	sub_s	$1, $1, $f10
	.loc	7 136 51	#@in 208
	mul_s	$f0, $11, $2
	.loc	7 136 12	#@in 207
	mul_s	$f3, $f1, $f3
	.loc	7 136 23	#@in 207
	sub_s	$f5, $f5, $f7
	.loc	7 136 12	#@in 208
	mul_s	$2, $f2, $2
	.loc	7 136 23	#@in 208
	sub_s	$1, $1, $f0
	.loc	7 136 12	#@in 207
	sub_s	$f0, $f3, $f5
	.loc	7 136 12	#@in 208
	sub_s	$1, $2, $1
	.loc	7 145 13	#@in 206
	sub_s	$11, $f0, $1
.trax_main.464:
	.loc	7 185 57	#@in 205
	LOAD	$2, $26, 0
	.loc	7 185 17	#@in 205
	LOAD	$1, $3, 0
	.loc	7 185 37	#@in 205
	LOAD	$26, $27, 0
	.loc	7 195 52	#@in 205
	sub_s	$f17, $2, $13
	.loc	7 195 16	#@in 205
	sub_s	$25, $1, $25
	.loc	7 198 21	#@in 205
	mul_s	$27, $24, $f17
	.loc	7 195 34	#@in 205
	sub_s	$13, $26, $4
	.loc	7 198 43	#@in 205
	mul_s	$24, $14, $f17
	.loc	7 198 16	#@in 205
	sub_s	$14, $25, $27
	.loc	7 198 38	#@in 205
	sub_s	$f7, $13, $24
	.loc	7 143 15	#@in 209
	mul_s	$24, $14, $6
	.loc	7 143 23	#@in 209
	mul_s	$13, $f7, $12
	.loc	7 143 15	#@in 209
	sub_s	$f19, $24, $13
	.loc	7 144 23	#@in 209
	c_eq_s	$f19, $zero
	bc1f	.trax_main.467
	.loc	7 133 16	#@in 210
	mul_s	$27, $f16, $14
.trax_main.466:
	mul_s	$26, $f16, $6
	.loc	7 133 16	#@in 211
	mul_s	$1, $f16, $f7
	mul_s	$2, $f16, $12
	.loc	7 134 22	#@in 210
	sub_s	$f0, $27, $14
	sub_s	$4, $26, $6
	.loc	7 134 22	#@in 211
	sub_s	$f1, $1, $f7
	sub_s	$f2, $2, $12
	.loc	7 134 16	#@in 210
	sub_s	$25, $27, $f0
	sub_s	$3, $26, $4
	.loc	7 134 16	#@in 211
	sub_s	$26, $1, $f1
	sub_s	$1, $2, $f2
	.loc	7 135 16	#@in 210
	sub_s	$f0, $14, $25
	.loc	7 136 29	#@in 210
	mul_s	$f1, $25, $3
	.loc	7 135 16	#@in 211
	sub_s	$27, $f7, $26
	.loc	7 136 29	#@in 211
	mul_s	$2, $26, $1
	sub_s	$6, $6, $3
	.loc	7 136 25	#@in 210
	sub_s	$f1, $24, $f1
	.loc	7 136 40	#@in 210
	mul_s	$f2, $f0, $3
	sub_s	$12, $12, $1
	.loc	7 136 25	#@in 211
	sub_s	$13, $13, $2
	.loc	7 136 40	#@in 211
	mul_s	$24, $27, $1
	.loc	7 136 24	#@in 210
	sub_s	$f1, $f1, $f2
	.loc	7 136 51	#@in 210
	mul_s	$f3, $25, $6
	.loc	7 136 24	#@in 211
	sub_s	$13, $13, $24
	.loc	7 136 51	#@in 211
	mul_s	$24, $26, $12
	.loc	7 136 12	#@in 210
	mul_s	$f5, $f0, $6
	.loc	7 136 23	#@in 210
	sub_s	$f8, $f1, $f3
	.loc	7 136 12	#@in 211
	mul_s	$25, $27, $12
	.loc	7 136 23	#@in 211
	sub_s	$26, $13, $24
	.loc	7 136 12	#@in 210
	sub_s	$24, $f5, $f8
	.loc	7 136 12	#@in 211
	sub_s	$25, $25, $26
	.loc	7 145 13	#@in 209
	sub_s	$f19, $24, $25
.trax_main.467:
	.loc	7 143 15	#@in 212
	mul_s	$13, $10, $f7
	.loc	7 143 23	#@in 212
	mul_s	$12, $f4, $14
	.loc	7 143 15	#@in 212
	sub_s	$4, $13, $12
	.loc	7 144 23	#@in 212
	c_eq_s	$4, $zero
	bc1f	.trax_main.470.d
	.loc	7 204 14	#@in 205
	c_olt_s	$11, $zero
.trax_main.469:
	mul_s	$1, $f16, $10
	mul_s	$26, $f16, $f7
	mul_s	$25, $f16, $f4
	mul_s	$27, $f16, $14
	sub_s	$6, $1, $10
	sub_s	$4, $26, $f7
	sub_s	$2, $25, $f4
	sub_s	$f0, $27, $14
	sub_s	$24, $1, $6
	sub_s	$3, $26, $4
	sub_s	$25, $25, $2
	sub_s	$26, $27, $f0
	sub_s	$6, $10, $24
	.loc	7 136 29	#@in 213
	mul_s	$f1, $24, $3
	sub_s	$10, $f4, $25
	.loc	7 136 29	#@in 214
	mul_s	$27, $25, $26
	sub_s	$f0, $f7, $3
	.loc	7 136 25	#@in 213
	sub_s	$f1, $13, $f1
	.loc	7 136 40	#@in 213
	mul_s	$f2, $6, $3
	sub_s	$13, $14, $26
	.loc	7 136 25	#@in 214
	sub_s	$12, $12, $27
	.loc	7 136 40	#@in 214
	mul_s	$14, $10, $26
	.loc	7 136 24	#@in 213
	sub_s	$f1, $f1, $f2
	.loc	7 136 51	#@in 213
	mul_s	$f3, $24, $f0
	.loc	7 136 24	#@in 214
	sub_s	$12, $12, $14
	.loc	7 136 51	#@in 214
	mul_s	$14, $25, $13
	.loc	7 136 12	#@in 213
	mul_s	$f4, $6, $f0
	.loc	7 136 23	#@in 213
	sub_s	$f5, $f1, $f3
	.loc	7 136 12	#@in 214
	mul_s	$13, $10, $13
	.loc	7 136 23	#@in 214
	sub_s	$24, $12, $14
	.loc	7 136 12	#@in 213
	sub_s	$14, $f4, $f5
	.loc	7 136 12	#@in 214
	sub_s	$24, $13, $24
	.loc	7 145 13	#@in 212
	sub_s	$4, $14, $24
.trax_main.470:
	.loc	7 204 14	#@in 205
	c_olt_s	$11, $zero
.trax_main.470.d:
	bc1t	.trax_main.477.d
	.loc	7 204 52	#@in 205
	c_olt_s	$zero, $11
.trax_main.472:
	.loc	7 204 26	#@in 205
	c_olt_s	$f19, $zero
	bc1t	.trax_main.477.d
	.loc	7 204 52	#@in 205
	c_olt_s	$zero, $11
.trax_main.474:
	.loc	7 204 38	#@in 205
	c_olt_s	$4, $zero
	bc1f	.trax_main.484.d
	.loc	7 206 17	#@in 205
	add_s	$f2, $11, $f19
.trax_main.477:
	.loc	7 204 52	#@in 205
	c_olt_s	$zero, $11
.trax_main.477.d:
	bc1f	.trax_main.479.d
	.loc	7 204 64	#@in 205
	c_olt_s	$zero, $f19
.trax_main.478:
	move	$8, $5
	lw	$11, 128($sp)
	lw	$13, 128($sp)
	lw	$14, 128($sp)
	.loc	7 204 52	#@in 205
	j	.trax_main.497
	lw	$f7, 216($sp)
.trax_main.479:
	.loc	7 204 64	#@in 205
	c_olt_s	$zero, $f19
.trax_main.479.d:
	bc1f	.trax_main.481.d
	.loc	7 204 76	#@in 205
	c_olt_s	$zero, $4
.trax_main.480:
	move	$8, $5
	lw	$11, 128($sp)
	lw	$13, 128($sp)
	lw	$14, 128($sp)
	.loc	7 204 64	#@in 205
	j	.trax_main.497
	lw	$f7, 216($sp)
.trax_main.481:
	.loc	7 204 76	#@in 205
	c_olt_s	$zero, $4
.trax_main.481.d:
	bc1f	.trax_main.484.d
	.loc	7 206 17	#@in 205
	add_s	$f2, $11, $f19
.trax_main.482:
	move	$8, $5
	lw	$11, 128($sp)
	lw	$13, 128($sp)
	lw	$14, 128($sp)
	.loc	7 204 76	#@in 205
	j	.trax_main.497
	lw	$f7, 216($sp)
.trax_main.484:
	.loc	7 206 17	#@in 205
	add_s	$f2, $11, $f19
.trax_main.484.d:
	add_s	$10, $f2, $4
	.loc	7 207 11	#@in 205
	and_m	$f3, $10, $f11
	.loc	7 207 24	#@in 205
	c_olt_s	$zero, $f3
	bc1t	.trax_main.486.d
	FPINV	$f1, $8
.trax_main.485:
	move	$8, $5
	lw	$11, 128($sp)
	lw	$13, 128($sp)
	lw	$14, 128($sp)
	j	.trax_main.497
	lw	$f7, 216($sp)
.trax_main.486:
	FPINV	$f1, $8
.trax_main.486.d:
	mul_s	$f7, $f1, $f17
	mul_s	$f8, $f1, $9
	mul_s	$f5, $11, $f7
	mul_s	$f7, $f19, $f8
	mul_s	$f8, $f1, $f15
	add_s	$f4, $f5, $f7
	mul_s	$f7, $4, $f8
	.loc	7 211 16	#@in 205
	c_olt_s	$10, $zero
	bc1f	.trax_main.489
	add_s	$6, $f4, $f7
.trax_main.487:
	.loc	7 211 29	#@in 205
	neg_s	$6, $6
.trax_main.489:
	.loc	7 212 16	#@in 205
	c_olt_s	$10, $zero
	bc1f	.trax_main.492
	move	$f7, $10
.trax_main.491:
	.loc	7 212 29	#@in 205
	neg_s	$f7, $10
.trax_main.492:
	mul_s	$f12, $zero, $f7
	.loc	7 213 16	#@in 205
	c_olt_s	$f12, $6
	bc1t	.trax_main.494.d
	mul_s	$f13, $5, $f7
.trax_main.493:
	move	$8, $5
	lw	$11, 128($sp)
	lw	$13, 128($sp)
	lw	$14, 128($sp)
	j	.trax_main.497
	lw	$f7, 216($sp)
.trax_main.494:
	mul_s	$f13, $5, $f7
.trax_main.494.d:
	.loc	7 213 35	#@in 205
	c_ole_s	$6, $f13
	bc1t	.trax_main.496.d
	FPINV	$f8, $8
.trax_main.495:
	move	$8, $5
	lw	$11, 128($sp)
	lw	$13, 128($sp)
	lw	$14, 128($sp)
	j	.trax_main.497
	lw	$f7, 216($sp)
.trax_main.496:
	FPINV	$f8, $8
.trax_main.496.d:
	FPINV	$f3, $10
	mul_s	$f17, $f8, $f17
	mul_s	$8, $f8, $9
	mul_s	$f14, $11, $f17
	mul_s	$f17, $f19, $8
	mul_s	$f13, $f8, $f15
	add_s	$f12, $f14, $f17
	mul_s	$f14, $4, $f13
	.loc	7 232 12	#@in 205
	mul_s	$13, $11, $f3
	add_s	$f13, $f12, $f14
	.loc	7 233 12	#@in 205
	mul_s	$14, $f19, $f3
	.loc	7 216 15	#@in 205
	mul_s	$8, $f13, $f3
	.loc	7 234 12	#@in 205
	mul_s	$11, $4, $f3
	lw	$f7, 216($sp)
.trax_main.497:
	lw	$f7, 216($sp)
	.loc	5 25 72	#@in 215
	mul_s	$9, $f7, $13
	lw	$1, 212($sp)
	.loc	5 25 72	#@in 216
	mul_s	$10, $1, $14
	lw	$26, 204($sp)
	.loc	5 25 81	#@in 215
	mul_s	$f15, $26, $13
	lw	$6, 200($sp)
	.loc	5 25 81	#@in 216
	mul_s	$f17, $6, $14
	.loc	3 81 31	#@in 21
	and_m	$f13, $9, $f11
	.loc	3 81 45	#@in 21
	and_m	$f19, $10, $f11
	lw	$25, 208($sp)
	.loc	5 25 72	#@in 217
	mul_s	$12, $25, $11
	.loc	3 82 31	#@in 21
	and_m	$f7, $f15, $f11
	.loc	3 82 45	#@in 21
	and_m	$f10, $f17, $f11
	lw	$21, 196($sp)
	.loc	5 25 81	#@in 217
	mul_s	$8, $21, $11
	lw	$24, 188($sp)
	.loc	5 25 90	#@in 215
	mul_s	$3, $24, $13
	lw	$24, 184($sp)
	.loc	5 25 90	#@in 216
	mul_s	$6, $24, $14
	.loc	3 81 31	#@in 21
	add_s	$f19, $f13, $f19
	.loc	3 82 31	#@in 21
	add_s	$f10, $f7, $f10
	.loc	3 81 59	#@in 21
	and_m	$13, $12, $f11
	.loc	3 82 59	#@in 21
	and_m	$f13, $8, $f11
	.loc	3 83 31	#@in 21
	and_m	$f4, $3, $f11
	.loc	3 83 45	#@in 21
	and_m	$f7, $6, $f11
	lw	$f2, 180($sp)
	.loc	5 25 90	#@in 217
	mul_s	$f2, $f2, $11
	.loc	3 81 31	#@in 21
	add_s	$11, $f19, $13
	.loc	3 82 31	#@in 21
	add_s	$f19, $f10, $f13
	.loc	3 83 31	#@in 21
	add_s	$f7, $f4, $f7
	.loc	3 83 59	#@in 21
	and_m	$f8, $f2, $f11
	lw	$2, 176($sp)
	mul_s	$13, $2, $11
	mul_s	$f19, $2, $f19
	.loc	3 83 31	#@in 21
	add_s	$f10, $f7, $f8
	lw	$11, 132($sp)
	.loc	3 84 15	#@in 21
	mul_s	$13, $11, $13
	lw	$f29, 192($sp)
	.loc	3 84 33	#@in 21
	mul_s	$14, $f29, $f19
	mul_s	$f10, $2, $f10
	.loc	3 84 15	#@in 21
	add_s	$f8, $13, $14
	lw	$13, 172($sp)
	.loc	3 84 51	#@in 21
	mul_s	$f10, $13, $f10
	add_s	$f7, $9, $10
	.loc	3 84 15	#@in 21
	add_s	$f19, $f8, $f10
	add_s	$f8, $f7, $12
	lw	$25, 24($sp)
	.loc	3 85 33	#@in 21
	mul_s	$f7, $f19, $25
	.loc	3 60 12	#@in 218
	c_olt_s	$zero, $f7
	bc1f	.trax_main.503
	add_s	$13, $f8, $f7
.trax_main.498:
	.loc	3 44 15	#@in 219
	and_m	$f0, $13, $f11
	lw	$f13, 168($sp)
	.loc	3 45 13	#@in 219
	c_olt_s	$f0, $f13
	bc1f	.trax_main.500
	nop
.trax_main.499:
	lw	$f8, 148($sp)
	.loc	3 46 16	#@in 219
	j	.trax_main.511
	add_s	$13, $13, $f8
.trax_main.500:
	lw	$f12, 164($sp)
	.loc	3 47 13	#@in 219
	c_olt_s	$f0, $f12
	bc1f	.trax_main.502.d
	mul_s	$f8, $f0, $f9
.trax_main.501:
	lw	$f14, 160($sp)
	mul_s	$f0, $13, $f14
	.loc	3 49 21	#@in 219
	and_m	$f1, $f0, $f11
	mul_s	$f1, $f1, $f9
	.loc	3 49 17	#@in 219
	add_s	$f0, $f0, $f1
	lw	$f24, 152($sp)
	.loc	3 49 16	#@in 219
	j	.trax_main.511
	mul_s	$13, $f0, $f24
.trax_main.502:
	mul_s	$f8, $f0, $f9
.trax_main.502.d:
	.loc	3 51 12	#@in 219
	j	.trax_main.511
	add_s	$13, $13, $f8
.trax_main.503:
	.loc	3 60 45	#@in 218
	c_olt_s	$f7, $zero
	bc1f	.trax_main.511
	.loc	3 54 70	#@in 220
	neg_s	$9, $13
.trax_main.504:
	.loc	3 44 15	#@in 221
	and_m	$10, $9, $f11
	lw	$f13, 168($sp)
	.loc	3 45 13	#@in 221
	c_olt_s	$10, $f13
	bc1f	.trax_main.506
	nop
.trax_main.505:
	lw	$f8, 148($sp)
	.loc	3 46 16	#@in 221
	j	.trax_main.509
	add_s	$9, $9, $f8
.trax_main.506:
	lw	$f12, 164($sp)
	.loc	3 47 13	#@in 221
	c_olt_s	$10, $f12
	bc1f	.trax_main.508.d
	mul_s	$10, $10, $f9
.trax_main.507:
	lw	$f14, 160($sp)
	mul_s	$9, $9, $f14
	.loc	3 49 21	#@in 221
	and_m	$10, $9, $f11
	mul_s	$10, $10, $f9
	.loc	3 49 17	#@in 221
	add_s	$9, $9, $10
	lw	$f24, 152($sp)
	.loc	3 49 16	#@in 221
	j	.trax_main.509
	mul_s	$9, $9, $f24
.trax_main.508:
	mul_s	$10, $10, $f9
.trax_main.508.d:
	.loc	3 51 12	#@in 221
	add_s	$9, $9, $10
.trax_main.509:
	.loc	3 54 55	#@in 220
	neg_s	$13, $9
.trax_main.511:
	add_s	$9, $f15, $f17
	lw	$f31, 28($sp)
	.loc	3 85 61	#@in 21
	mul_s	$f17, $f19, $f31
	add_s	$8, $9, $8
	.loc	3 60 12	#@in 222
	c_olt_s	$zero, $f17
	bc1f	.trax_main.517
	add_s	$f20, $8, $f17
.trax_main.512:
	.loc	3 44 15	#@in 223
	and_m	$f10, $f20, $f11
	lw	$f13, 168($sp)
	.loc	3 45 13	#@in 223
	c_olt_s	$f10, $f13
	bc1f	.trax_main.514
	nop
.trax_main.513:
	lw	$f8, 148($sp)
	.loc	3 46 16	#@in 223
	j	.trax_main.525
	add_s	$f20, $f20, $f8
.trax_main.514:
	lw	$f12, 164($sp)
	.loc	3 47 13	#@in 223
	c_olt_s	$f10, $f12
	bc1f	.trax_main.516.d
	mul_s	$8, $f10, $f9
.trax_main.515:
	lw	$f14, 160($sp)
	mul_s	$f10, $f20, $f14
	.loc	3 49 21	#@in 223
	and_m	$f12, $f10, $f11
	mul_s	$f12, $f12, $f9
	.loc	3 49 17	#@in 223
	add_s	$f12, $f10, $f12
	lw	$f24, 152($sp)
	.loc	3 49 16	#@in 223
	j	.trax_main.525
	mul_s	$f20, $f12, $f24
.trax_main.516:
	mul_s	$8, $f10, $f9
.trax_main.516.d:
	.loc	3 51 12	#@in 223
	j	.trax_main.525
	add_s	$f20, $f20, $8
.trax_main.517:
	.loc	3 60 45	#@in 222
	c_olt_s	$f17, $zero
	bc1f	.trax_main.525
	.loc	3 54 70	#@in 224
	neg_s	$8, $f20
.trax_main.518:
	.loc	3 44 15	#@in 225
	and_m	$9, $8, $f11
	lw	$f13, 168($sp)
	.loc	3 45 13	#@in 225
	c_olt_s	$9, $f13
	bc1f	.trax_main.520
	nop
.trax_main.519:
	lw	$f8, 148($sp)
	.loc	3 46 16	#@in 225
	j	.trax_main.523
	add_s	$f3, $8, $f8
.trax_main.520:
	lw	$f12, 164($sp)
	.loc	3 47 13	#@in 225
	c_olt_s	$9, $f12
	bc1f	.trax_main.522.d
	mul_s	$10, $9, $f9
.trax_main.521:
	lw	$f14, 160($sp)
	mul_s	$8, $8, $f14
	.loc	3 49 21	#@in 225
	and_m	$9, $8, $f11
	mul_s	$9, $9, $f9
	.loc	3 49 17	#@in 225
	add_s	$8, $8, $9
	lw	$f24, 152($sp)
	.loc	3 49 16	#@in 225
	j	.trax_main.523
	mul_s	$f3, $8, $f24
.trax_main.522:
	mul_s	$10, $9, $f9
.trax_main.522.d:
	.loc	3 51 12	#@in 225
	add_s	$f3, $8, $10
.trax_main.523:
	.loc	3 54 55	#@in 224
	neg_s	$f20, $f3
.trax_main.525:
	add_s	$9, $3, $6
	lw	$f30, 32($sp)
	.loc	3 85 89	#@in 21
	mul_s	$8, $f19, $f30
	add_s	$9, $9, $f2
	.loc	3 60 12	#@in 22
	c_olt_s	$zero, $8
	bc1f	.trax_main.531
	add_s	$f22, $9, $8
.trax_main.526:
	.loc	3 44 15	#@in 23
	and_m	$f17, $f22, $f11
	lw	$f13, 168($sp)
	.loc	3 45 13	#@in 23
	c_olt_s	$f17, $f13
	bc1f	.trax_main.528
	nop
.trax_main.527:
	lw	$f8, 148($sp)
	.loc	3 46 16	#@in 23
	j	.trax_main.539
	add_s	$f22, $f22, $f8
.trax_main.528:
	lw	$f12, 164($sp)
	.loc	3 47 13	#@in 23
	c_olt_s	$f17, $f12
	bc1f	.trax_main.530.d
	mul_s	$8, $f17, $f9
.trax_main.529:
	lw	$f14, 160($sp)
	mul_s	$f14, $f22, $f14
	.loc	3 49 21	#@in 23
	and_m	$f17, $f14, $f11
	mul_s	$f17, $f17, $f9
	.loc	3 49 17	#@in 23
	add_s	$f15, $f14, $f17
	lw	$f24, 152($sp)
	.loc	3 49 16	#@in 23
	j	.trax_main.539
	mul_s	$f22, $f15, $f24
.trax_main.530:
	mul_s	$8, $f17, $f9
.trax_main.530.d:
	.loc	3 51 12	#@in 23
	j	.trax_main.539
	add_s	$f22, $f22, $8
.trax_main.531:
	.loc	3 60 45	#@in 22
	c_olt_s	$8, $zero
	bc1f	.trax_main.539
	.loc	3 54 70	#@in 226
	neg_s	$8, $f22
.trax_main.532:
	.loc	3 44 15	#@in 227
	and_m	$10, $8, $f11
	lw	$f13, 168($sp)
	.loc	3 45 13	#@in 227
	c_olt_s	$10, $f13
	bc1f	.trax_main.534
	nop
.trax_main.533:
	lw	$f8, 148($sp)
	.loc	3 46 16	#@in 227
	j	.trax_main.537
	add_s	$8, $8, $f8
.trax_main.534:
	lw	$f12, 164($sp)
	.loc	3 47 13	#@in 227
	c_olt_s	$10, $f12
	bc1f	.trax_main.536.d
	mul_s	$1, $10, $f9
.trax_main.535:
	lw	$f14, 160($sp)
	mul_s	$10, $8, $f14
	.loc	3 49 21	#@in 227
	and_m	$14, $10, $f11
	mul_s	$14, $14, $f9
	.loc	3 49 17	#@in 227
	add_s	$12, $10, $14
	lw	$f24, 152($sp)
	.loc	3 49 16	#@in 227
	j	.trax_main.537
	mul_s	$8, $12, $f24
.trax_main.536:
	mul_s	$1, $10, $f9
.trax_main.536.d:
	.loc	3 51 12	#@in 227
	add_s	$8, $8, $1
.trax_main.537:
	.loc	3 54 55	#@in 226
	neg_s	$f22, $8
.trax_main.539:
	lw	$f2, 44($sp)
.trax_main.540:
	sll	$8, $f2, 13
	.loc	9 36 5	#@in 229
	xor_m	$8, $f2, $8
	srl_m	$9, $8, 17
	.loc	9 37 5	#@in 229
	xor_m	$8, $8, $9
	sll	$9, $8, 5
	.loc	9 38 5	#@in 229
	xor_m	$8, $8, $9
	sll	$9, $8, 13
	.loc	9 36 5	#@in 230
	xor_m	$9, $8, $9
	srl_m	$10, $9, 17
	.loc	9 37 5	#@in 230
	xor_m	$9, $9, $10
	sll	$10, $9, 5
	.loc	9 38 5	#@in 230
	xor_m	$f2, $9, $10
	srl_m	$8, $8, 8
	srl_m	$9, $f2, 8
	.loc	9 40 12	#@in 229
	cvt_s_w	$8, $8
	.loc	9 40 12	#@in 230
	cvt_s_w	$10, $9
	lw	$f12, 144($sp)
	mul_s	$9, $8, $f12
	mul_s	$8, $10, $f12
	mul_s	$10, $f26, $9
	mul_s	$8, $f26, $8
	lw	$4, 84($sp)
	sub_s	$3, $10, $4
	sub_s	$25, $8, $4
	.loc	1 32 13	#@in 228
	mul_s	$8, $3, $3
	.loc	1 32 21	#@in 228
	mul_s	$9, $25, $25
	.loc	1 32 13	#@in 228
	add_s	$f15, $8, $9
	.loc	1 33 19	#@in 228
	c_ole_s	$4, $f15
	bc1t	.trax_main.540
	nop
.trax_main.542:
	lw	$f3, 136($sp)
	c_olt_s	$f3, $11
	lw	$4, 84($sp)
	lw	$f17, 128($sp)
	move	$10, $f17
	movt	$10, $4, $fcc0
	move	$11, $4
	movt	$11, $f17, $fcc0
	lw	$f30, 32($sp)
	.loc	5 31 15	#@in 231
	mul_s	$8, $10, $f30
	lw	$f31, 28($sp)
	mul_s	$9, $zero, $f31
	lw	$f8, 24($sp)
	mul_s	$12, $zero, $f8
	.loc	5 31 50	#@in 231
	mul_s	$14, $11, $f30
	.loc	5 31 15	#@in 231
	sub_s	$8, $8, $9
	.loc	5 31 38	#@in 231
	sub_s	$9, $12, $14
	.loc	5 31 61	#@in 231
	mul_s	$11, $11, $f31
	.loc	5 31 73	#@in 231
	mul_s	$12, $10, $f8
	.loc	5 27 67	#@in 233
	mul_s	$10, $8, $8
	.loc	5 27 79	#@in 233
	mul_s	$14, $9, $9
	.loc	5 31 61	#@in 231
	sub_s	$11, $11, $12
	.loc	5 27 67	#@in 233
	add_s	$10, $10, $14
	.loc	5 27 91	#@in 233
	mul_s	$12, $11, $11
	sub_s	$14, $4, $f15
	.loc	5 27 67	#@in 233
	add_s	$10, $10, $12
	.loc	11 58 12	#@in 234
	FPSQRT	$f10, $14
	FPINVSQRT	$12, $10
	lw	$10, 20($sp)
	.loc	7 70 48	#@in 235
	LOAD	$f1, $10, 10
	lw	$22, 0($sp)
	addiu	$22, $22, 1
	.loc	5 25 72	#@in 236
	mul_s	$10, $8, $12
	.loc	5 25 90	#@in 236
	mul_s	$8, $11, $12
	.loc	5 25 81	#@in 236
	mul_s	$9, $9, $12
	.loc	5 31 15	#@in 237
	mul_s	$11, $f31, $8
	.loc	5 31 27	#@in 237
	mul_s	$12, $f30, $9
	.loc	5 31 38	#@in 237
	mul_s	$24, $f30, $10
	.loc	5 31 50	#@in 237
	mul_s	$26, $f8, $8
	.loc	5 31 15	#@in 237
	sub_s	$14, $11, $12
	.loc	5 31 38	#@in 237
	sub_s	$11, $24, $26
	.loc	5 31 61	#@in 237
	mul_s	$12, $f8, $9
	.loc	5 31 73	#@in 237
	mul_s	$26, $f31, $10
	.loc	5 25 72	#@in 238
	mul_s	$24, $10, $3
	.loc	5 25 72	#@in 239
	mul_s	$27, $14, $25
	.loc	5 25 81	#@in 238
	mul_s	$10, $9, $3
	.loc	5 25 81	#@in 239
	mul_s	$11, $11, $25
	.loc	5 31 61	#@in 237
	sub_s	$9, $12, $26
	.loc	5 22 76	#@in 240
	add_s	$14, $24, $27
	.loc	5 25 72	#@in 241
	mul_s	$24, $f8, $f10
	.loc	5 22 87	#@in 240
	add_s	$10, $10, $11
	.loc	5 25 81	#@in 241
	mul_s	$11, $f31, $f10
	.loc	5 25 90	#@in 238
	mul_s	$12, $8, $3
	.loc	5 25 90	#@in 239
	mul_s	$25, $9, $25
	.loc	5 22 76	#@in 242
	add_s	$8, $14, $24
	.loc	5 22 87	#@in 242
	add_s	$9, $10, $11
	.loc	5 22 98	#@in 240
	add_s	$10, $12, $25
	.loc	5 25 90	#@in 241
	mul_s	$11, $f30, $f10
	.loc	5 27 67	#@in 244
	mul_s	$24, $8, $8
	.loc	5 27 79	#@in 244
	mul_s	$25, $9, $9
	.loc	5 22 98	#@in 242
	add_s	$11, $10, $11
	.loc	5 27 67	#@in 244
	add_s	$12, $24, $25
	.loc	5 27 91	#@in 244
	mul_s	$14, $11, $11
	lw	$10, 124($sp)
	mul	$24, $f1, $10
	.loc	5 27 67	#@in 244
	add_s	$12, $12, $14
	lw	$2, 120($sp)
	.loc	3 28 68	#@in 17
	addu	$14, $2, $24
	FPINVSQRT	$12, $12
	.loc	5 53 57	#@in 245
	LOAD	$24, $14, 4
	.loc	5 53 73	#@in 245
	LOAD	$25, $14, 5
	.loc	5 53 89	#@in 245
	LOAD	$26, $14, 6
	lw	$23, 8($sp)
	.loc	5 24 76	#@in 246
	mul_s	$23, $23, $24
	lw	$14, 12($sp)
	.loc	5 24 87	#@in 246
	mul_s	$14, $14, $25
	lw	$24, 16($sp)
	.loc	5 24 98	#@in 246
	mul_s	$24, $24, $26
	.loc	5 25 72	#@in 247
	mul_s	$25, $23, $7
	.loc	5 25 81	#@in 247
	mul_s	$26, $14, $7
	.loc	5 25 90	#@in 247
	mul_s	$27, $24, $7
	lw	$f0, 48($sp)
	.loc	5 22 76	#@in 248
	add_s	$f0, $f0, $25
	lw	$f15, 52($sp)
	.loc	5 22 87	#@in 248
	add_s	$f15, $f15, $26
	lw	$f4, 56($sp)
	.loc	5 22 98	#@in 248
	add_s	$f4, $f4, $27
	.loc	5 25 72	#@in 249
	mul_s	$f23, $8, $12
	sw	$f23, 40($sp)
	.loc	5 25 81	#@in 249
	mul_s	$16, $9, $12
	sw	$16, 4($sp)
	.loc	5 25 90	#@in 249
	mul_s	$f5, $11, $12
	lw	$21, 116($sp)
	.loc	1 64 43
	beq	$22, $21, .trax_main.544
	sw	$f5, 220($sp)
.trax_main.543:
	lw	$f23, 40($sp)
	sw	$22, 0($sp)
	sw	$23, 8($sp)
	sw	$14, 12($sp)
	sw	$24, 16($sp)
	sw	$f2, 44($sp)
	sw	$f0, 48($sp)
	sw	$f15, 52($sp)
	sw	$f4, 56($sp)
	sw	$21, 116($sp)
	sw	$2, 120($sp)
	sw	$10, 124($sp)
	sw	$f3, 136($sp)
	sw	$f26, 140($sp)
	sw	$f9, 156($sp)
	sw	$f25, 248($sp)
	j	.trax_main.9
	sw	$f6, 252($sp)
.trax_main.544:
	lw	$3, 60($sp)
.trax_main.545:
	addiu	$3, $3, 1
	lw	$25, 68($sp)
	.loc	5 22 76	#@in 250
	add_s	$25, $25, $f0
	lw	$f29, 72($sp)
	.loc	5 22 87	#@in 250
	add_s	$f29, $f29, $f15
	lw	$12, 76($sp)
	lw	$f15, 100($sp)
	.loc	1 58 29
	slt	$f14, $3, $f15
	beqz	$f14, .trax_main.547
	.loc	5 22 98	#@in 250
	add_s	$12, $12, $f4
.trax_main.546:
	lw	$8, 64($sp)
	lw	$13, 360($sp)
	sw	$3, 60($sp)
	sw	$25, 68($sp)
	sw	$f29, 72($sp)
	sw	$12, 76($sp)
	sw	$21, 116($sp)
	sw	$2, 120($sp)
	sw	$10, 124($sp)
	sw	$f3, 136($sp)
	sw	$f26, 140($sp)
	sw	$f9, 156($sp)
	sw	$f25, 248($sp)
	.loc	1 58 29
	j	.trax_main.6
	sw	$f6, 252($sp)
.trax_main.547:
	lw	$9, 96($sp)
.trax_main.548:
	FPINV	$f4, $9
	lw	$8, 64($sp)
	lw	$6, 92($sp)
	mul	$f10, $8, $6
	lw	$f27, 88($sp)
	.loc	5 58 13	#@in 251
	addu	$f0, $f27, $f10
	.loc	5 25 72	#@in 252
	mul_s	$f15, $25, $f4
	.loc	5 25 81	#@in 252
	mul_s	$f10, $f29, $f4
	lw	$4, 84($sp)
	FPMIN	$f17, $f15, $4
	.loc	5 25 90	#@in 252
	mul_s	$f7, $12, $f4
	FPMAX	$f14, $f17, $zero
	FPMIN	$f13, $f10, $4
	.loc	5 59 5	#@in 251
	STORE	$f0, $f14, 0
	FPMAX	$f14, $f13, $zero
	FPMIN	$f12, $f7, $4
	.loc	5 60 5	#@in 251
	STORE	$f0, $f14, 1
	FPMAX	$f12, $f12, $zero
	.loc	5 61 5	#@in 251
	STORE	$f0, $f12, 2
	.loc	1 51 59
	ATOMIC_INC	$8, $zero
	sw	$8, 64($sp)
	move	$13, $8
	lw	$8, 80($sp)
	.loc	1 51 40
	slt	$f12, $13, $8
	beqz	$f12, .trax_main.551
	nop
.trax_main.549:
	sw	$f6, 252($sp)
	sw	$f25, 248($sp)
	sw	$f9, 156($sp)
	sw	$f26, 140($sp)
	sw	$f3, 136($sp)
	sw	$10, 124($sp)
	sw	$2, 120($sp)
	sw	$21, 116($sp)
	sw	$9, 96($sp)
	sw	$f27, 88($sp)
	sw	$8, 80($sp)
	lw	$14, 368($sp)
	j	.trax_main.3
	lw	$8, 64($sp)
.trax_main.551:
	jr	$ra
	addiu	$sp, $sp, 1656
.TRaX_INIT:
