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
	.file	1 "runtime/trax.h"
	.file	2 "kernels/pathtracer.c"
	.file	3 "runtime/vec3.h"
	.file	4 "runtime/ray.h"
	.file	5 "runtime/shade.h"
	.file	6 "runtime/bvh.h"
	.file	7 "runtime/scene.h"
	.file	8 "runtime/triangle.h"
	.file	9 "runtime/rng.h"
	.file	10 "runtime/box.h"
	.file	11 "runtime/fmath.h"
	#@inline	1 GetCamera 2 47 37 0
	#@inline	2 camera_load 2 47 25 0
	#@inline	3 v3_load 4 42 13 2
	#@inline	4 v3_load 4 43 14 2
	#@inline	5 v3_load 4 44 11 2
	#@inline	6 v3_load 4 45 11 2
	#@inline	7 background 2 49 23 0
	#@inline	8 v3_load 5 32 53 7
	#@inline	9 lambert 2 73 78 0
	#@inline	10 scene_occluded 7 87 12 9
	#@inline	11 bvh_any 7 53 16 10
	#@inline	12 spawn_origin 2 75 25 0
	#@inline	13 offset_coord 5 85 71 12
	#@inline	14 next_float_up 5 60 25 13
	#@inline	15 ray_frame_make 5 75 26 12
	#@inline	16 tri_intersect_shadow 6 104 21 11
	#@inline	17 tri_test 8 255 12 16
	#@inline	18 tri_watertight 8 243 12 17
	#@inline	19 scene_closest_from_surface 2 66 69 0
	#@inline	20 scene_closest_with 7 47 99 19
	#@inline	21 no_hit 7 29 20 20
	#@inline	22 camera_ray_jittered 2 61 28 0
	#@inline	23 rng_seed 2 59 28 0
	#@inline	24 rng_hash 9 28 11 23
	#@inline	25 rng_next 2 21 24 0
	#@inline	26 rng_next 2 21 24 0
	#@inline	27 v3_scale 4 74 48 22
	#@inline	28 v3_add 4 74 33 22
	#@inline	29 v3_scale 4 74 68 22
	#@inline	30 v3_add 4 74 26 22
	#@inline	31 v3_normalize 4 74 13 22
	#@inline	32 v3_dot 3 42 87 31
	#@inline	33 v3_scale 3 42 64 31
	#@inline	34 scene_closest 2 66 46 0
	#@inline	35 scene_closest_with 7 40 86 34
	#@inline	36 bvh_closest_with 7 31 9 35
	#@inline	37 ray_frame_make 6 27 26 36
	#@inline	38 v3_get 8 98 16 37
	#@inline	39 v3_get 8 104 21 37
	#@inline	40 v3_get 8 105 21 37
	#@inline	41 v3_get 8 107 12 37
	#@inline	42 v3_get 8 108 12 37
	#@inline	43 v3_get 8 109 12 37
	#@inline	44 box_accepts_ray 6 32 10 36
	#@inline	45 ray_valid 10 44 12 44
	#@inline	46 box_entry 6 32 43 36
	#@inline	47 box_interval 10 86 25 46
	#@inline	48 trax_div 8 104 12 37
	#@inline	49 trax_div 8 105 12 37
	#@inline	50 box_entry 6 39 24 36
	#@inline	51 box_interval 10 86 25 50
	#@inline	52 box_entry 6 40 24 36
	#@inline	53 box_interval 10 86 25 52
	#@inline	54 tri_closest_with 6 59 13 36
	#@inline	55 tri_test 8 264 19 54
	#@inline	56 tri_watertight 8 243 12 55
	#@inline	57 tri_edge 8 201 15 56
	#@inline	58 tri_product_error 8 145 13 57
	#@inline	59 tri_product_error 8 145 39 57
	#@inline	60 tri_edge 8 202 15 56
	#@inline	61 tri_product_error 8 145 13 60
	#@inline	62 tri_product_error 8 145 39 60
	#@inline	63 tri_edge 8 203 15 56
	#@inline	64 tri_product_error 8 145 13 63
	#@inline	65 tri_product_error 8 145 39 63
	#@inline	66 bvh_closest_with 7 31 9 20
	#@inline	67 ray_frame_make 6 27 26 66
	#@inline	68 ray_frame_make 7 33 30 20
	#@inline	69 v3_get 8 98 16 67
	#@inline	70 v3_get 8 104 21 67
	#@inline	71 v3_get 8 105 21 67
	#@inline	72 v3_get 8 107 12 67
	#@inline	73 v3_get 8 108 12 67
	#@inline	74 v3_get 8 109 12 67
	#@inline	75 box_accepts_ray 6 32 10 66
	#@inline	76 ray_valid 10 44 12 75
	#@inline	77 box_entry 6 32 43 66
	#@inline	78 box_interval 10 86 25 77
	#@inline	79 trax_div 8 104 12 67
	#@inline	80 trax_div 8 105 12 67
	#@inline	81 box_entry 6 39 24 66
	#@inline	82 box_interval 10 86 25 81
	#@inline	83 box_entry 6 40 24 66
	#@inline	84 box_interval 10 86 25 83
	#@inline	85 tri_closest_with 6 59 13 66
	#@inline	86 tri_test 8 264 19 85
	#@inline	87 tri_watertight 8 243 12 86
	#@inline	88 v3_cross 8 191 25 87
	#@inline	89 v3_dot 8 192 13 87
	#@inline	90 tri_edge 8 201 15 87
	#@inline	91 tri_product_error 8 145 13 90
	#@inline	92 tri_product_error 8 145 39 90
	#@inline	93 tri_edge 8 202 15 87
	#@inline	94 tri_edge 8 203 15 87
	#@inline	95 tri_product_error 8 145 13 93
	#@inline	96 tri_product_error 8 145 39 93
	#@inline	97 tri_product_error 8 145 13 94
	#@inline	98 tri_product_error 8 145 39 94
	#@inline	99 v3_mul 2 68 49 0
	#@inline	100 v3_add 2 68 32 0
	#@inline	101 tri_normal 2 71 46 0
	#@inline	102 tri_load 8 75 25 101
	#@inline	103 v3_load 8 64 12 102
	#@inline	104 v3_load 8 65 12 102
	#@inline	105 v3_load 8 66 12 102
	#@inline	106 v3_sub 8 76 34 101
	#@inline	107 v3_sub 8 76 54 101
	#@inline	108 v3_cross 8 76 25 101
	#@inline	109 v3_normalize 8 76 12 101
	#@inline	110 v3_dot 3 42 87 109
	#@inline	111 v3_scale 3 42 64 109
	#@inline	112 face_forward 2 71 33 0
	#@inline	113 v3_dot 5 35 81 112
	#@inline	114 v3_neg 5 35 105 112
	#@inline	115 tri_material 2 72 46 0
	#@inline	116 material_kd 2 72 34 0
	#@inline	117 v3_load 5 28 60 116
	#@inline	118 spawn_origin 7 83 42 9
	#@inline	119 ray_frame_make 5 75 26 118
	#@inline	120 v3_get 8 98 16 119
	#@inline	121 v3_get 8 104 21 119
	#@inline	122 v3_get 8 105 21 119
	#@inline	123 v3_get 8 107 12 119
	#@inline	124 v3_get 8 108 12 119
	#@inline	125 v3_get 8 109 12 119
	#@inline	126 trax_div 8 104 12 119
	#@inline	127 trax_div 8 105 12 119
	#@inline	128 tri_hit_again 5 76 24 118
	#@inline	129 tri_test 8 282 12 128
	#@inline	130 tri_watertight 8 243 12 129
	#@inline	131 tri_edge 8 201 15 130
	#@inline	132 tri_product_error 8 145 13 131
	#@inline	133 tri_product_error 8 145 39 131
	#@inline	134 tri_edge 8 202 15 130
	#@inline	135 tri_product_error 8 145 13 134
	#@inline	136 tri_product_error 8 145 39 134
	#@inline	137 tri_edge 8 203 15 130
	#@inline	138 tri_product_error 8 145 13 137
	#@inline	139 tri_product_error 8 145 39 137
	#@inline	140 tri_load 5 77 25 118
	#@inline	141 v3_load 8 64 12 140
	#@inline	142 v3_load 8 65 12 140
	#@inline	143 v3_load 8 66 12 140
	#@inline	144 v3_scale 5 78 22 118
	#@inline	145 v3_scale 5 78 49 118
	#@inline	146 v3_scale 5 78 76 118
	#@inline	147 offset_coord 5 85 15 118
	#@inline	148 next_float_up 5 60 25 147
	#@inline	149 next_float_down 5 60 58 147
	#@inline	150 next_float_up 5 54 56 149
	#@inline	151 offset_coord 5 85 43 118
	#@inline	152 next_float_up 5 60 25 151
	#@inline	153 next_float_down 5 60 58 151
	#@inline	154 next_float_up 5 54 56 153
	#@inline	155 offset_coord 5 85 71 118
	#@inline	156 next_float_up 5 60 25 155
	#@inline	157 next_float_down 5 60 58 155
	#@inline	158 next_float_up 5 54 56 157
	#@inline	159 light_position 7 83 65 9
	#@inline	160 v3_load 5 30 57 159
	#@inline	161 shadow_ray_to 7 83 28 9
	#@inline	162 v3_sub 7 71 22 161
	#@inline	163 v3_length 7 72 14 161
	#@inline	164 v3_dot 3 44 65 163
	#@inline	165 trax_sqrt 3 44 55 163
	#@inline	166 v3_scale 7 74 15 161
	#@inline	167 v3_dot 7 84 17 9
	#@inline	168 ray_frame_make 7 54 26 10
	#@inline	169 ray_frame_make 6 80 26 11
	#@inline	170 v3_get 8 98 16 169
	#@inline	171 v3_get 8 104 21 169
	#@inline	172 v3_get 8 105 21 169
	#@inline	173 v3_get 8 107 12 169
	#@inline	174 v3_get 8 108 12 169
	#@inline	175 v3_get 8 109 12 169
	#@inline	176 box_accepts_ray 6 84 10 11
	#@inline	177 ray_valid 10 44 12 176
	#@inline	178 box_entry 6 84 44 11
	#@inline	179 box_interval 10 86 25 178
	#@inline	180 trax_div 8 104 12 169
	#@inline	181 trax_div 8 105 12 169
	#@inline	182 box_entry 6 91 23 11
	#@inline	183 box_interval 10 86 25 182
	#@inline	184 box_entry 6 92 23 11
	#@inline	185 box_interval 10 86 25 184
	#@inline	186 v3_cross 8 191 25 18
	#@inline	187 v3_dot 8 192 13 18
	#@inline	188 tri_edge 8 201 15 18
	#@inline	189 tri_product_error 8 145 13 188
	#@inline	190 tri_product_error 8 145 39 188
	#@inline	191 tri_edge 8 202 15 18
	#@inline	192 tri_edge 8 203 15 18
	#@inline	193 tri_product_error 8 145 13 191
	#@inline	194 tri_product_error 8 145 39 191
	#@inline	195 tri_product_error 8 145 13 192
	#@inline	196 tri_product_error 8 145 39 192
	#@inline	197 v3_get 8 98 16 15
	#@inline	198 v3_get 8 104 21 15
	#@inline	199 v3_get 8 105 21 15
	#@inline	200 v3_get 8 107 12 15
	#@inline	201 v3_get 8 108 12 15
	#@inline	202 v3_get 8 109 12 15
	#@inline	203 trax_div 8 104 12 15
	#@inline	204 trax_div 8 105 12 15
	#@inline	205 tri_hit_again 5 76 24 12
	#@inline	206 tri_test 8 282 12 205
	#@inline	207 tri_watertight 8 243 12 206
	#@inline	208 tri_edge 8 201 15 207
	#@inline	209 tri_product_error 8 145 13 208
	#@inline	210 tri_product_error 8 145 39 208
	#@inline	211 tri_edge 8 202 15 207
	#@inline	212 tri_product_error 8 145 13 211
	#@inline	213 tri_product_error 8 145 39 211
	#@inline	214 tri_edge 8 203 15 207
	#@inline	215 tri_product_error 8 145 13 214
	#@inline	216 tri_product_error 8 145 39 214
	#@inline	217 tri_load 5 77 25 12
	#@inline	218 v3_load 8 64 12 217
	#@inline	219 v3_load 8 65 12 217
	#@inline	220 v3_load 8 66 12 217
	#@inline	221 v3_scale 5 78 22 12
	#@inline	222 v3_scale 5 78 49 12
	#@inline	223 v3_scale 5 78 76 12
	#@inline	224 offset_coord 5 85 15 12
	#@inline	225 next_float_up 5 60 25 224
	#@inline	226 next_float_down 5 60 58 224
	#@inline	227 next_float_up 5 54 56 226
	#@inline	228 offset_coord 5 85 43 12
	#@inline	229 next_float_up 5 60 25 228
	#@inline	230 next_float_down 5 60 58 228
	#@inline	231 next_float_up 5 54 56 230
	#@inline	232 next_float_down 5 60 58 13
	#@inline	233 next_float_up 5 54 56 232
	#@inline	234 cosine_direction 2 76 25 0
	#@inline	235 rng_next 2 21 24 234
	#@inline	236 rng_next 2 21 24 234
	#@inline	237 v3_cross 2 37 34 234
	#@inline	238 v3_normalize 2 37 21 234
	#@inline	239 v3_dot 3 42 87 238
	#@inline	240 trax_sqrt 2 34 15 234
	#@inline	241 v3_mul 2 73 54 0
	#@inline	242 v3_scale 2 73 45 0
	#@inline	243 v3_add 2 73 28 0
	#@inline	244 v3_scale 3 42 64 238
	#@inline	245 v3_cross 2 38 21 234
	#@inline	246 v3_scale 2 39 39 234
	#@inline	247 v3_scale 2 39 55 234
	#@inline	248 v3_add 2 39 32 234
	#@inline	249 v3_scale 2 39 72 234
	#@inline	250 v3_add 2 39 25 234
	#@inline	251 v3_normalize 2 39 12 234
	#@inline	252 v3_dot 3 42 87 251
	#@inline	253 v3_scale 3 42 64 251
	#@inline	254 v3_add 2 78 19 0
	#@inline	255 write_pixel 2 80 9 0
	#@inline	256 v3_scale 2 80 41 0
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -1616
	.loc	1 91 44	#@in 1
	LOAD	$f9, $zero, 10
	LOAD	$f8, $zero, 11
	LOADIMM	$f6, 1065353216
	sw	$f6, 80($sp)
	LOADIMM	$f7, 3
	sw	$f7, 88($sp)
	.loc	3 53 57	#@in 3
	LOAD	$25, $f9, 0
	sw	$25, 248($sp)
	.loc	3 53 73	#@in 3
	LOAD	$27, $f9, 1
	sw	$27, 252($sp)
	.loc	3 53 89	#@in 3
	LOAD	$f13, $f9, 2
	sw	$f13, 256($sp)
	.loc	3 53 57	#@in 4
	LOAD	$10, $f9, 12
	sw	$10, 296($sp)
	.loc	3 53 73	#@in 4
	LOAD	$9, $f9, 13
	sw	$9, 276($sp)
	.loc	3 53 89	#@in 4
	LOAD	$f16, $f9, 14
	sw	$f16, 264($sp)
	.loc	3 53 57	#@in 5
	LOAD	$11, $f9, 15
	sw	$11, 300($sp)
	.loc	3 53 73	#@in 5
	LOAD	$12, $f9, 16
	sw	$12, 280($sp)
	.loc	3 53 89	#@in 5
	LOAD	$f19, $f9, 17
	sw	$f19, 268($sp)
	.loc	3 53 57	#@in 6
	LOAD	$3, $f9, 18
	sw	$3, 284($sp)
	.loc	3 53 73	#@in 6
	LOAD	$11, $f9, 19
	sw	$11, 272($sp)
	.loc	3 53 89	#@in 6
	LOAD	$f16, $f9, 20
	sw	$f16, 260($sp)
	.loc	3 53 57	#@in 8
	LOAD	$6, $f8, 0
	sw	$6, 108($sp)
	.loc	3 53 73	#@in 8
	LOAD	$14, $f8, 1
	sw	$14, 104($sp)
	.loc	3 53 89	#@in 8
	LOAD	$f21, $f8, 2
	sw	$f21, 100($sp)
	.loc	2 51 20
	ATOMIC_INC	$14, $zero
	sw	$14, 60($sp)
	LOAD	$f3, $zero, 1
	LOAD	$8, $zero, 4
	LOAD	$f4, $zero, 17
	sw	$f4, 96($sp)
	LOAD	$7, $zero, 16
	sw	$7, 112($sp)
	LOAD	$f11, $zero, 2
	sw	$f11, 304($sp)
	LOAD	$f22, $zero, 5
	sw	$f22, 288($sp)
	LOAD	$4, $zero, 8
	LOAD	$f2, $zero, 9
	sw	$f2, 232($sp)
	LOAD	$fp, $zero, 12
	sw	$fp, 228($sp)
	LOAD	$f27, $zero, 7
	sw	$f27, 84($sp)
	.loc	2 51 40
	mul	$f11, $f3, $8
	sw	$f11, 76($sp)
	sw	$f3, 328($sp)
	.loc	6 93 23	#@in 11
	LOADIMM	$f0, 2139095040
	LOADIMM	$f24, 0
	sw	$f24, 128($sp)
	LOADIMM	$f18, 1056964608
	sw	$f18, 136($sp)
	LOADIMM	$f4, 1073741824
	sw	$f4, 140($sp)
	LOADIMM	$23, 864026624
	sw	$23, 144($sp)
	LOADIMM	$f9, 1
	sw	$f9, 148($sp)
	LOADIMM	$f12, 528482304
	sw	$f12, 152($sp)
	LOADIMM	$20, 864026625
	sw	$20, 156($sp)
	.loc	5 49 21	#@in 14
	LOADIMM	$f10, 2147483647
	LOADIMM	$f14, 1602224128
	sw	$f14, 160($sp)
	.loc	5 47 13	#@in 14
	LOADIMM	$16, 226492416
	sw	$16, 164($sp)
	.loc	5 45 13	#@in 14
	LOADIMM	$f1, 16777216
	sw	$f1, 168($sp)
	LOADIMM	$f8, 887095302
	sw	$f8, 176($sp)
	LOADIMM	$18, 1166018560
	lw	$f8, 60($sp)
	.loc	2 51 40
	slt	$14, $f8, $f11
	.loc	8 97 12	#@in 15
	LOADIMM	$8, 2
	lw	$f4, 96($sp)
	sw	$8, 184($sp)
	.loc	2 50 34
	cvt_s_w	$1, $f4
	sw	$1, 92($sp)
	LOADIMM	$19, 1065353219
	.loc	8 227 25	#@in 18
	LOADIMM	$f28, 1077936128
	sw	$f28, 208($sp)
	.loc	8 53 21	#@in 18
	LOADIMM	$21, 876609538
	.loc	8 54 21	#@in 18
	LOADIMM	$22, 882900995
	.loc	8 52 21	#@in 18
	LOADIMM	$f5, 872415233
	sw	$f5, 212($sp)
	LOADIMM	$24, 11
	sw	$24, 216($sp)
	LOADIMM	$f20, 5
	sw	$f20, 220($sp)
	LOADIMM	$17, 4
	sw	$17, 224($sp)
	LOADIMM	$2, 25
	sw	$2, 236($sp)
	LOADIMM	$f23, -2073254261
	sw	$f23, 312($sp)
	LOADIMM	$f25, 2146121005
	sw	$f25, 316($sp)
	LOADIMM	$f26, 6271
	sw	$f26, 320($sp)
	LOADIMM	$f17, 9781
	.loc	2 51 40
	beqz	$14, .trax_main.564
	sw	$f17, 324($sp)
.trax_main.1:
	lw	$14, 60($sp)
	lw	$f3, 328($sp)
.trax_main.3:
	.loc	2 52 17
	div	$zero, $14, $f3
	lw	$f9, 148($sp)
	sw	$f3, 328($sp)
	.loc	4 27 13	#@in 21
	negu	$f13, $f9
	sw	$f13, 240($sp)
	.loc	2 52 17
	mfhi	$f5
	.loc	2 52 33
	mflo	$f6
	.loc	4 70 17	#@in 22
	cvt_s_w	$27, $f5
	sw	$27, 308($sp)
	.loc	4 71 17	#@in 22
	cvt_s_w	$f17, $f6
	lw	$f4, 96($sp)
	.loc	2 58 29
	blez	$f4, .trax_main.5
	sw	$f17, 292($sp)
.trax_main.4:
	lw	$14, 60($sp)
	lw	$15, 324($sp)
	lw	$at, 128($sp)
	sw	$at, 56($sp)
	sw	$at, 64($sp)
	sw	$at, 68($sp)
	j	.trax_main.6
	sw	$at, 72($sp)
.trax_main.5:
	lw	$1, 92($sp)
	lw	$5, 112($sp)
	lw	$f4, 128($sp)
	lw	$f5, 212($sp)
	lw	$f7, 156($sp)
	lw	$f18, 136($sp)
	lw	$f28, 208($sp)
	lw	$f30, 128($sp)
	j	.trax_main.561
	lw	$f31, 128($sp)
.trax_main.6:
	mul	$f7, $14, $15
	lw	$2, 56($sp)
	lw	$f26, 320($sp)
	sw	$15, 324($sp)
	mul	$f9, $2, $f26
	.loc	9 28 20	#@in 23
	addu	$f8, $f7, $f9
	addiu	$f7, $f8, 1
	srl_m	$f9, $f7, 16
	.loc	9 17 5	#@in 24
	xor_m	$f7, $f7, $f9
	lw	$f25, 316($sp)
	mul	$f6, $f7, $f25
	srl_m	$f8, $f6, 15
	.loc	9 19 5	#@in 24
	xor_m	$f6, $f6, $f8
	lw	$f23, 312($sp)
	mul	$f5, $f6, $f23
	srl_m	$f7, $f5, 16
	.loc	9 21 5	#@in 24
	xor_m	$f6, $f5, $f7
	ori	$f5, $f6, 1
	sll	$f7, $f5, 13
	.loc	9 36 5	#@in 25
	xor_m	$f5, $f5, $f7
	srl_m	$f7, $f5, 17
	.loc	9 37 5	#@in 25
	xor_m	$f5, $f5, $f7
	sll	$f7, $f5, 5
	.loc	9 38 5	#@in 25
	xor_m	$2, $f5, $f7
	sll	$5, $2, 13
	.loc	9 36 5	#@in 26
	xor_m	$3, $2, $5
	srl_m	$5, $3, 17
	.loc	9 37 5	#@in 26
	xor_m	$3, $3, $5
	srl_m	$f11, $2, 8
	sll	$5, $3, 5
	.loc	9 40 12	#@in 25
	cvt_s_w	$f12, $f11
	.loc	9 38 5	#@in 26
	xor_m	$f6, $3, $5
	lw	$23, 144($sp)
	sw	$f6, 40($sp)
	mul_s	$f13, $f12, $23
	srl_m	$7, $f6, 8
	.loc	9 40 12	#@in 26
	cvt_s_w	$7, $7
	lw	$27, 308($sp)
	.loc	4 70 17	#@in 22
	add_s	$f14, $27, $f13
	mul_s	$f1, $7, $23
	lw	$8, 140($sp)
	mul_s	$f14, $f14, $8
	lw	$f17, 292($sp)
	.loc	4 71 17	#@in 22
	add_s	$f1, $f17, $f1
	lw	$f11, 304($sp)
	mul_s	$f15, $f14, $f11
	mul_s	$f1, $f1, $8
	lw	$f13, 80($sp)
	sub_s	$15, $f15, $f13
	lw	$f22, 288($sp)
	.loc	4 71 16	#@in 22
	mul_s	$f1, $f1, $f22
	lw	$11, 300($sp)
	.loc	3 25 72	#@in 27
	mul_s	$f17, $11, $15
	sub_s	$24, $f1, $f13
	lw	$12, 280($sp)
	.loc	3 25 81	#@in 27
	mul_s	$7, $12, $15
	lw	$10, 296($sp)
	.loc	3 22 76	#@in 28
	add_s	$f2, $10, $f17
	lw	$3, 284($sp)
	.loc	3 25 72	#@in 29
	mul_s	$f4, $3, $24
	lw	$9, 276($sp)
	.loc	3 22 87	#@in 28
	add_s	$6, $9, $7
	lw	$11, 272($sp)
	.loc	3 25 81	#@in 29
	mul_s	$f1, $11, $24
	lw	$f19, 268($sp)
	.loc	3 25 90	#@in 27
	mul_s	$3, $f19, $15
	.loc	3 22 76	#@in 30
	add_s	$14, $f2, $f4
	.loc	3 22 87	#@in 30
	add_s	$15, $6, $f1
	lw	$f16, 264($sp)
	.loc	3 22 98	#@in 28
	add_s	$1, $f16, $3
	lw	$f16, 260($sp)
	.loc	3 25 90	#@in 29
	mul_s	$3, $f16, $24
	.loc	3 27 67	#@in 32
	mul_s	$f3, $14, $14
	.loc	3 27 79	#@in 32
	mul_s	$f5, $15, $15
	.loc	3 22 98	#@in 30
	add_s	$25, $1, $3
	.loc	3 27 67	#@in 32
	add_s	$5, $f3, $f5
	.loc	3 27 91	#@in 32
	mul_s	$6, $25, $25
	c_ole_s	$zero, $f0
	.loc	3 27 67	#@in 32
	add_s	$6, $5, $6
	lw	$f9, 148($sp)
	move	$7, $f9
	movf	$7, $zero, $fcc0
	sw	$7, 244($sp)
	FPINVSQRT	$5, $6
	.loc	3 25 72	#@in 33
	mul_s	$f24, $14, $5
	sw	$f24, 36($sp)
	.loc	3 25 81	#@in 33
	mul_s	$20, $15, $5
	.loc	3 25 90	#@in 33
	mul_s	$3, $25, $5
	lw	$5, 112($sp)
	.loc	2 64 43
	blez	$5, .trax_main.8
	sw	$20, 4($sp)
.trax_main.7:
	sw	$5, 112($sp)
	lw	$8, 36($sp)
	lw	$9, 248($sp)
	lw	$10, 252($sp)
	lw	$13, 256($sp)
	lw	$at, 128($sp)
	sw	$at, 0($sp)
	lw	$at, 80($sp)
	sw	$at, 8($sp)
	sw	$at, 12($sp)
	sw	$at, 16($sp)
	lw	$at, 128($sp)
	sw	$at, 44($sp)
	sw	$at, 48($sp)
	j	.trax_main.9
	sw	$at, 52($sp)
.trax_main.8:
	sw	$5, 112($sp)
	lw	$15, 128($sp)
	lw	$2, 56($sp)
	lw	$f5, 212($sp)
	lw	$f7, 156($sp)
	lw	$f18, 136($sp)
	lw	$17, 128($sp)
	lw	$f27, 128($sp)
	j	.trax_main.558
	lw	$f28, 208($sp)
.trax_main.9:
	and_m	$f12, $8, $f10
	lw	$20, 4($sp)
	lw	$f3, 0($sp)
	.loc	2 66 32
	bnez	$f3, .trax_main.115
	and_m	$f14, $20, $f10
.trax_main.10:
	.loc	8 95 12	#@in 37
	c_ole_s	$f14, $f12
	bc1f	.trax_main.15
	sw	$f3, 0($sp)
.trax_main.12:
	and_m	$11, $3, $f10
	c_ole_s	$11, $f12
	bc1f	.trax_main.15
	lw	$11, 184($sp)
.trax_main.13:
	j	.trax_main.16
	lw	$15, 128($sp)
.trax_main.15:
	and_m	$11, $3, $f10
	c_ole_s	$11, $f14
	lw	$f9, 148($sp)
	lw	$f17, 184($sp)
	move	$15, $f17
	movt	$15, $f9, $fcc0
	lw	$11, 184($sp)
.trax_main.16:
	.loc	8 96 12	#@in 37
	bne	$15, $11, .trax_main.18.d
	addiu	$14, $15, 1
.trax_main.17:
	lw	$11, 184($sp)
	j	.trax_main.19
	lw	$14, 128($sp)
.trax_main.18:
	addiu	$14, $15, 1
.trax_main.18.d:
	lw	$11, 184($sp)
.trax_main.19:
	lw	$11, 184($sp)
	.loc	8 97 12	#@in 37
	beq	$14, $11, .trax_main.22
	lw	$25, 128($sp)
.trax_main.21:
	addiu	$25, $14, 1
.trax_main.22:
	.loc	8 89 59	#@in 38
	beqz	$15, .trax_main.25
	move	$11, $8
.trax_main.24:
	xori	$1, $15, 1
	lw	$20, 4($sp)
	move	$11, $3
	movz	$11, $20, $1
.trax_main.25:
	c_olt_s	$11, $zero
	move	$26, $14
	movt	$26, $25, $fcc0
	.loc	8 89 59	#@in 39
	beqz	$26, .trax_main.28
	move	$f1, $8
.trax_main.27:
	xori	$6, $26, 1
	lw	$20, 4($sp)
	move	$f1, $3
	movz	$f1, $20, $6
.trax_main.28:
	c_olt_s	$11, $zero
	movt	$25, $14, $fcc0
	.loc	8 89 59	#@in 40
	beqz	$25, .trax_main.31
	move	$f6, $8
.trax_main.30:
	xori	$f3, $25, 1
	lw	$20, 4($sp)
	move	$f6, $3
	movz	$f6, $20, $f3
.trax_main.31:
	.loc	8 89 59	#@in 41
	beqz	$26, .trax_main.34
	move	$f11, $9
.trax_main.33:
	xori	$f7, $26, 1
	move	$f11, $13
	movz	$f11, $10, $f7
.trax_main.34:
	.loc	8 89 59	#@in 42
	beqz	$25, .trax_main.37
	move	$f15, $9
.trax_main.36:
	xori	$f9, $25, 1
	move	$f15, $13
	movz	$f15, $10, $f9
.trax_main.37:
	.loc	8 89 59	#@in 43
	beqz	$15, .trax_main.40
	move	$f17, $9
.trax_main.39:
	xori	$f13, $15, 1
	move	$f17, $13
	movz	$f17, $10, $f13
.trax_main.40:
	sub_s	$f13, $9, $9
	sub_s	$f18, $10, $10
	sub_s	$f16, $13, $13
	add_s	$f18, $f13, $f18
	sub_s	$f13, $8, $8
	sw	$8, 36($sp)
	add_s	$f18, $f18, $f16
	lw	$8, 4($sp)
	lw	$20, 4($sp)
	sub_s	$f16, $20, $8
	add_s	$f13, $f18, $f13
	sub_s	$f18, $3, $3
	add_s	$f13, $f13, $f16
	add_s	$f13, $f13, $f18
	.loc	10 32 12	#@in 45
	c_eq_s	$f13, $zero
	bc1t	.trax_main.42
	lw	$8, 128($sp)
.trax_main.41:
	lw	$7, 244($sp)
	j	.trax_main.43
	lw	$f24, 128($sp)
.trax_main.42:
	add_s	$f12, $f12, $f14
	and_m	$f14, $3, $f10
	add_s	$f13, $f12, $f14
	c_olt_s	$zero, $f13
	lw	$f9, 148($sp)
	move	$8, $f9
	movf	$8, $zero, $fcc0
	lw	$7, 244($sp)
	lw	$f24, 128($sp)
.trax_main.43:
	move	$f14, $7
	movz	$f14, $f24, $8
	sw	$f24, 128($sp)
	.loc	6 32 10	#@in 36
	bnez	$f14, .trax_main.45
	sw	$7, 244($sp)
.trax_main.44:
	move	$14, $f0
	lw	$f5, 212($sp)
	lw	$f22, 240($sp)
	j	.trax_main.224
	lw	$f28, 208($sp)
.trax_main.45:
	lw	$6, 36($sp)
	FPINV	$1, $6
	lw	$20, 4($sp)
	FPINV	$5, $20
	FPINV	$f2, $3
	c_olt_s	$1, $zero
	lw	$f24, 128($sp)
	lw	$f31, 88($sp)
	move	$2, $f24
	movt	$2, $f31, $fcc0
	c_olt_s	$5, $zero
	move	$6, $f24
	movt	$6, $f31, $fcc0
	subu	$7, $f31, $2
	c_olt_s	$f2, $zero
	addu	$8, $4, $7
	lw	$f20, 224($sp)
	subu	$f3, $f20, $6
	move	$f4, $f24
	movt	$f4, $f31, $fcc0
	.loc	10 71 59	#@in 47
	LOAD	$f7, $8, 0
	addu	$12, $4, $f3
	lw	$27, 220($sp)
	subu	$f8, $27, $f4
	addu	$8, $4, $2
	.loc	10 72 63	#@in 47
	LOAD	$f12, $12, 0
	addu	$12, $4, $f8
	.loc	10 71 17	#@in 47
	LOAD	$14, $8, 0
	addu	$8, $4, $6
	.loc	10 73 63	#@in 47
	LOAD	$f19, $12, 0
	.loc	10 72 17	#@in 47
	LOAD	$12, $8, 1
	addu	$8, $4, $f4
	.loc	10 73 17	#@in 47
	LOAD	$8, $8, 2
	.loc	10 71 59	#@in 47
	sub_s	$f16, $f7, $9
	.loc	10 72 63	#@in 47
	sub_s	$f5, $f12, $10
	.loc	10 71 17	#@in 47
	sub_s	$14, $14, $9
	.loc	10 73 63	#@in 47
	sub_s	$24, $f19, $13
	.loc	10 71 58	#@in 47
	mul_s	$f19, $f16, $1
	.loc	10 72 17	#@in 47
	sub_s	$12, $12, $10
	.loc	10 72 62	#@in 47
	mul_s	$f5, $f5, $5
	.loc	10 73 17	#@in 47
	sub_s	$8, $8, $13
	.loc	10 71 16	#@in 47
	mul_s	$14, $14, $1
	.loc	10 73 62	#@in 47
	mul_s	$24, $24, $f2
	mul_s	$f7, $f19, $19
	.loc	10 72 16	#@in 47
	mul_s	$12, $12, $5
	mul_s	$f5, $f5, $19
	.loc	10 73 16	#@in 47
	mul_s	$8, $8, $f2
	FPMAX	$f9, $14, $zero
	mul_s	$14, $24, $19
	FPMIN	$24, $f7, $f0
	.loc	10 75 20	#@in 47
	FPMAX	$12, $12, $f9
	.loc	10 76 20	#@in 47
	FPMIN	$24, $f5, $24
	.loc	10 75 12	#@in 47
	FPMAX	$8, $8, $12
	.loc	10 76 12	#@in 47
	FPMIN	$12, $14, $24
	.loc	10 87 12	#@in 46
	c_ole_s	$8, $12
	bc1t	.trax_main.47.d
	.loc	4 10 17	#@in 36
	c_ole_s	$f0, $8
.trax_main.46:
	move	$14, $f0
	lw	$f5, 212($sp)
	lw	$f22, 240($sp)
	lw	$f28, 208($sp)
	sw	$f31, 88($sp)
	.loc	10 87 12	#@in 46
	j	.trax_main.224
	sw	$27, 220($sp)
.trax_main.47:
	.loc	4 10 17	#@in 36
	c_ole_s	$f0, $8
.trax_main.47.d:
	bc1f	.trax_main.49
	move	$14, $f0
.trax_main.48:
	lw	$f5, 212($sp)
	lw	$f22, 240($sp)
	lw	$f28, 208($sp)
	sw	$f31, 88($sp)
	j	.trax_main.224
	sw	$27, 220($sp)
.trax_main.49:
	.loc	11 48 12	#@in 48
	div_s	$f7, $f1, $11
	.loc	11 48 12	#@in 49
	div_s	$f12, $f6, $11
	FPINV	$f14, $11
	.loc	6 27 26	#@in 36
	addiu	$f16, $sp, 332
	addiu	$f18, $sp, 588
	move	$14, $f0
	lw	$24, 128($sp)
	lw	$f19, 128($sp)
	lw	$f22, 240($sp)
.trax_main.50:
	sll	$8, $24, 3
	.loc	6 35 20	#@in 36
	addu	$11, $4, $8
	.loc	6 36 21	#@in 36
	LOAD	$8, $11, 6
	.loc	6 38 21	#@in 36
	bgez	$8, .trax_main.64
	.loc	6 37 21	#@in 36
	LOAD	$16, $11, 7
.trax_main.51:
	sll	$24, $16, 3
	.loc	6 39 42	#@in 36
	addu	$11, $4, $24
	.loc	10 71 59	#@in 51
	addu	$12, $11, $7
	LOAD	$8, $12, 0
	.loc	10 72 63	#@in 51
	addu	$f1, $11, $f3
	.loc	10 71 17	#@in 51
	addu	$24, $11, $2
	.loc	10 72 63	#@in 51
	LOAD	$fp, $f1, 0
	.loc	10 73 63	#@in 51
	addu	$f21, $11, $f8
	.loc	10 71 17	#@in 51
	LOAD	$f13, $24, 0
	addu	$f20, $11, $6
	.loc	10 73 63	#@in 51
	LOAD	$f26, $f21, 0
	.loc	10 71 59	#@in 53
	LOAD	$23, $12, 8
	.loc	10 72 17	#@in 51
	LOAD	$f9, $f20, 1
	addu	$f5, $11, $f4
	.loc	10 72 63	#@in 53
	LOAD	$17, $f1, 8
	.loc	10 73 17	#@in 51
	LOAD	$f6, $f5, 2
	.loc	10 71 17	#@in 53
	LOAD	$24, $24, 8
	.loc	10 73 63	#@in 53
	LOAD	$f1, $f21, 8
	.loc	10 71 59	#@in 51
	sub_s	$f27, $8, $9
	.loc	10 72 17	#@in 53
	LOAD	$11, $f20, 9
	.loc	10 72 63	#@in 51
	sub_s	$20, $fp, $10
	.loc	10 73 17	#@in 53
	LOAD	$8, $f5, 10
	.loc	10 71 17	#@in 51
	sub_s	$f5, $f13, $9
	.loc	10 73 63	#@in 51
	sub_s	$12, $f26, $13
	.loc	10 71 58	#@in 51
	mul_s	$f13, $f27, $1
	sub_s	$23, $23, $9
	.loc	10 72 17	#@in 51
	sub_s	$f23, $f9, $10
	.loc	10 72 62	#@in 51
	mul_s	$f24, $20, $5
	sub_s	$f21, $17, $10
	.loc	10 73 17	#@in 51
	sub_s	$f6, $f6, $13
	.loc	10 71 16	#@in 51
	mul_s	$17, $f5, $1
	.loc	10 73 62	#@in 51
	mul_s	$fp, $12, $f2
	mul_s	$f20, $f13, $19
	sub_s	$f9, $24, $9
	sub_s	$f13, $f1, $13
	mul_s	$23, $23, $1
	.loc	10 72 16	#@in 51
	mul_s	$f1, $f23, $5
	mul_s	$24, $f24, $19
	sub_s	$11, $11, $10
	mul_s	$f21, $f21, $5
	.loc	10 73 16	#@in 51
	mul_s	$f6, $f6, $f2
	FPMAX	$12, $17, $zero
	mul_s	$17, $fp, $19
	.loc	10 76 28	#@in 51
	FPMIN	$f5, $f20, $14
	sub_s	$fp, $8, $13
	mul_s	$f9, $f9, $1
	mul_s	$f13, $f13, $f2
	mul_s	$f24, $23, $19
	.loc	10 75 20	#@in 51
	FPMAX	$8, $f1, $12
	.loc	10 76 20	#@in 51
	FPMIN	$f1, $24, $f5
	mul_s	$24, $11, $5
	mul_s	$11, $f21, $19
	.loc	10 75 12	#@in 51
	FPMAX	$8, $f6, $8
	.loc	10 76 12	#@in 51
	FPMIN	$f5, $17, $f1
	mul_s	$f1, $fp, $f2
	FPMAX	$f6, $f9, $zero
	mul_s	$12, $f13, $19
	FPMIN	$f9, $f24, $14
	c_ole_s	$8, $f5
	FPMAX	$f5, $24, $f6
	FPMIN	$24, $11, $f9
	movf	$8, $f0, $fcc0
	FPMAX	$11, $f1, $f5
	FPMIN	$12, $12, $24
	c_ole_s	$11, $12
	movf	$11, $f0, $fcc0
	.loc	4 10 17	#@in 36
	c_olt_s	$8, $f0
	bc1f	.trax_main.61
	c_olt_s	$11, $f0
.trax_main.52:
	bc1f	.trax_main.50
	move	$24, $16
.trax_main.54:
	.loc	6 43 28	#@in 36
	c_ole_s	$8, $11
	bc1t	.trax_main.57
	move	$24, $16
.trax_main.56:
	addiu	$24, $16, 1
.trax_main.57:
	.loc	6 44 34	#@in 36
	c_ole_s	$8, $11
	bc1f	.trax_main.60.d
	sll	$12, $f19, 2
.trax_main.59:
	addiu	$16, $16, 1
.trax_main.60:
	sll	$12, $f19, 2
.trax_main.60.d:
	.loc	6 44 17	#@in 36
	addu	$f1, $f16, $12
	c_ole_s	$8, $11
	sw	$16, 0($f1)
	movt	$8, $11, $fcc0
	.loc	6 45 17	#@in 36
	addu	$11, $f18, $12
	sw	$8, 0($11)
	.loc	6 47 17	#@in 36
	j	.trax_main.50
	addiu	$f19, $f19, 1
.trax_main.61:
	.loc	4 10 17	#@in 36
	c_olt_s	$11, $f0
	bc1f	.trax_main.110
	lw	$f23, 216($sp)
.trax_main.63:
	.loc	6 55 17	#@in 36
	j	.trax_main.50
	addiu	$24, $16, 1
.trax_main.64:
	lw	$f23, 216($sp)
	mul	$f5, $8, $f23
	addu	$f5, $16, $f5
	.loc	8 262 25	#@in 54
	blez	$8, .trax_main.110
	addiu	$17, $f5, -11
.trax_main.67:
	.loc	8 184 46	#@in 56
	addu	$f9, $16, $15
	.loc	8 186 57	#@in 56
	LOAD	$f5, $f9, 3
	.loc	8 187 57	#@in 56
	LOAD	$f6, $f9, 6
	.loc	8 184 14	#@in 56
	addu	$f13, $16, $26
	.loc	8 184 30	#@in 56
	addu	$8, $16, $25
	.loc	8 186 17	#@in 56
	LOAD	$f1, $f13, 3
	.loc	8 186 37	#@in 56
	LOAD	$20, $8, 3
	.loc	8 187 17	#@in 56
	LOAD	$11, $f13, 6
	.loc	8 187 37	#@in 56
	LOAD	$fp, $8, 6
	.loc	8 197 52	#@in 56
	sub_s	$23, $f6, $f17
	.loc	8 196 52	#@in 56
	sub_s	$24, $f5, $f17
	.loc	8 197 16	#@in 56
	sub_s	$11, $11, $f11
	.loc	8 200 21	#@in 56
	mul_s	$12, $f7, $23
	.loc	8 196 34	#@in 56
	sub_s	$f5, $20, $f15
	.loc	8 199 43	#@in 56
	mul_s	$f6, $f12, $24
	.loc	8 197 34	#@in 56
	sub_s	$20, $fp, $f15
	.loc	8 200 43	#@in 56
	mul_s	$f20, $f12, $23
	.loc	8 196 16	#@in 56
	sub_s	$f21, $f1, $f11
	.loc	8 199 21	#@in 56
	mul_s	$f24, $f7, $24
	.loc	8 200 16	#@in 56
	sub_s	$fp, $11, $12
	.loc	8 199 38	#@in 56
	sub_s	$f1, $f5, $f6
	.loc	8 200 38	#@in 56
	sub_s	$f20, $20, $f20
	.loc	8 199 16	#@in 56
	sub_s	$f6, $f21, $f24
	.loc	8 185 17	#@in 56
	LOAD	$f29, $f13, 0
	.loc	8 185 37	#@in 56
	LOAD	$f13, $8, 0
	.loc	8 185 57	#@in 56
	LOAD	$8, $f9, 0
	.loc	8 143 15	#@in 57
	mul_s	$f21, $fp, $f1
	.loc	8 143 23	#@in 57
	mul_s	$f9, $f20, $f6
	.loc	8 143 15	#@in 57
	sub_s	$11, $f21, $f9
	.loc	8 144 23	#@in 57
	c_eq_s	$11, $zero
	bc1f	.trax_main.70
	nop
.trax_main.69:
	.loc	8 133 16	#@in 58
	mul_s	$11, $18, $fp
	.loc	8 133 34	#@in 58
	mul_s	$12, $18, $f1
	.loc	8 133 16	#@in 59
	mul_s	$f5, $18, $f20
	.loc	8 133 34	#@in 59
	mul_s	$20, $18, $f6
	.loc	8 134 22	#@in 58
	sub_s	$f24, $11, $fp
	.loc	8 134 42	#@in 58
	sub_s	$f25, $12, $f1
	.loc	8 134 22	#@in 59
	sub_s	$f26, $f5, $f20
	.loc	8 134 42	#@in 59
	sub_s	$f27, $20, $f6
	.loc	8 134 16	#@in 58
	sub_s	$11, $11, $f24
	.loc	8 134 36	#@in 58
	sub_s	$12, $12, $f25
	.loc	8 134 16	#@in 59
	sub_s	$f24, $f5, $f26
	.loc	8 134 36	#@in 59
	sub_s	$f30, $20, $f27
	.loc	8 135 16	#@in 58
	sub_s	$f25, $fp, $11
	.loc	8 136 29	#@in 58
	mul_s	$f5, $11, $12
	.loc	8 135 16	#@in 59
	sub_s	$f26, $f20, $f24
	.loc	8 136 29	#@in 59
	mul_s	$20, $f24, $f30
	.loc	8 135 29	#@in 58
	sub_s	$f27, $f1, $12
	.loc	8 136 25	#@in 58
	sub_s	$f5, $f21, $f5
	.loc	8 136 40	#@in 58
	mul_s	$f21, $f25, $12
	.loc	8 135 29	#@in 59
	sub_s	$12, $f6, $f30
	.loc	8 136 25	#@in 59
	sub_s	$20, $f9, $20
	.loc	8 136 40	#@in 59
	mul_s	$f28, $f26, $f30
	.loc	8 136 24	#@in 58
	sub_s	$f5, $f5, $f21
	.loc	8 136 51	#@in 58
	mul_s	$f9, $11, $f27
	.loc	8 136 24	#@in 59
	sub_s	$11, $20, $f28
	.loc	8 136 51	#@in 59
	mul_s	$20, $f24, $12
	.loc	8 136 12	#@in 58
	mul_s	$f21, $f25, $f27
	.loc	8 136 23	#@in 58
	sub_s	$f5, $f5, $f9
	.loc	8 136 12	#@in 59
	mul_s	$12, $f26, $12
	.loc	8 136 23	#@in 59
	sub_s	$11, $11, $20
	.loc	8 136 12	#@in 58
	sub_s	$f5, $f21, $f5
	.loc	8 136 12	#@in 59
	sub_s	$11, $12, $11
	.loc	8 145 13	#@in 57
	sub_s	$11, $f5, $11
.trax_main.70:
	.loc	8 195 52	#@in 56
	sub_s	$8, $8, $f17
	.loc	8 195 16	#@in 56
	sub_s	$12, $f29, $f11
	.loc	8 198 21	#@in 56
	mul_s	$f5, $f7, $8
	.loc	8 195 34	#@in 56
	sub_s	$f13, $f13, $f15
	.loc	8 198 43	#@in 56
	mul_s	$f9, $f12, $8
	.loc	8 198 16	#@in 56
	sub_s	$f21, $12, $f5
	.loc	8 198 38	#@in 56
	sub_s	$f24, $f13, $f9
	.loc	8 143 15	#@in 60
	mul_s	$f25, $f21, $f20
	.loc	8 143 23	#@in 60
	mul_s	$f9, $f24, $fp
	.loc	8 143 15	#@in 60
	sub_s	$f13, $f25, $f9
	.loc	8 144 23	#@in 60
	c_eq_s	$f13, $zero
	bc1f	.trax_main.73
	nop
.trax_main.72:
	.loc	8 133 16	#@in 61
	mul_s	$12, $18, $f21
	mul_s	$f5, $18, $f20
	.loc	8 133 16	#@in 62
	mul_s	$20, $18, $f24
	mul_s	$f27, $18, $fp
	.loc	8 134 22	#@in 61
	sub_s	$f13, $12, $f21
	sub_s	$f26, $f5, $f20
	.loc	8 134 22	#@in 62
	sub_s	$f28, $20, $f24
	sub_s	$f29, $f27, $fp
	.loc	8 134 16	#@in 61
	sub_s	$f13, $12, $f13
	sub_s	$12, $f5, $f26
	.loc	8 134 16	#@in 62
	sub_s	$f26, $20, $f28
	sub_s	$f30, $f27, $f29
	.loc	8 135 16	#@in 61
	sub_s	$f27, $f21, $f13
	.loc	8 136 29	#@in 61
	mul_s	$f5, $f13, $12
	.loc	8 135 16	#@in 62
	sub_s	$f29, $f24, $f26
	.loc	8 136 29	#@in 62
	mul_s	$20, $f26, $f30
	sub_s	$f20, $f20, $12
	.loc	8 136 25	#@in 61
	sub_s	$f5, $f25, $f5
	.loc	8 136 40	#@in 61
	mul_s	$f25, $f27, $12
	sub_s	$12, $fp, $f30
	.loc	8 136 25	#@in 62
	sub_s	$20, $f9, $20
	.loc	8 136 40	#@in 62
	mul_s	$fp, $f29, $f30
	.loc	8 136 24	#@in 61
	sub_s	$f5, $f5, $f25
	.loc	8 136 51	#@in 61
	mul_s	$f9, $f13, $f20
	.loc	8 136 24	#@in 62
	sub_s	$f13, $20, $fp
	.loc	8 136 51	#@in 62
	mul_s	$20, $f26, $12
	.loc	8 136 12	#@in 61
	mul_s	$f20, $f27, $f20
	.loc	8 136 23	#@in 61
	sub_s	$f5, $f5, $f9
	.loc	8 136 12	#@in 62
	mul_s	$12, $f29, $12
	.loc	8 136 23	#@in 62
	sub_s	$f9, $f13, $20
	.loc	8 136 12	#@in 61
	sub_s	$f5, $f20, $f5
	.loc	8 136 12	#@in 62
	sub_s	$12, $12, $f9
	.loc	8 145 13	#@in 60
	sub_s	$f13, $f5, $12
.trax_main.73:
	.loc	8 143 15	#@in 63
	mul_s	$f20, $f6, $f24
	.loc	8 143 23	#@in 63
	mul_s	$f9, $f1, $f21
	.loc	8 143 15	#@in 63
	sub_s	$fp, $f20, $f9
	.loc	8 144 23	#@in 63
	c_eq_s	$fp, $zero
	bc1f	.trax_main.76.d
	.loc	8 204 14	#@in 56
	c_olt_s	$11, $zero
.trax_main.75:
	mul_s	$12, $18, $f6
	mul_s	$f5, $18, $f24
	mul_s	$20, $18, $f1
	mul_s	$f26, $18, $f21
	sub_s	$fp, $12, $f6
	sub_s	$f25, $f5, $f24
	sub_s	$f27, $20, $f1
	sub_s	$f28, $f26, $f21
	sub_s	$fp, $12, $fp
	sub_s	$12, $f5, $f25
	sub_s	$f25, $20, $f27
	sub_s	$f26, $f26, $f28
	sub_s	$f6, $f6, $fp
	.loc	8 136 29	#@in 64
	mul_s	$f5, $fp, $12
	sub_s	$f1, $f1, $f25
	.loc	8 136 29	#@in 65
	mul_s	$20, $f25, $f26
	sub_s	$f24, $f24, $12
	.loc	8 136 25	#@in 64
	sub_s	$f5, $f20, $f5
	.loc	8 136 40	#@in 64
	mul_s	$f20, $f6, $12
	sub_s	$12, $f21, $f26
	.loc	8 136 25	#@in 65
	sub_s	$f9, $f9, $20
	.loc	8 136 40	#@in 65
	mul_s	$20, $f1, $f26
	.loc	8 136 24	#@in 64
	sub_s	$f5, $f5, $f20
	.loc	8 136 51	#@in 64
	mul_s	$f20, $fp, $f24
	.loc	8 136 24	#@in 65
	sub_s	$f9, $f9, $20
	.loc	8 136 51	#@in 65
	mul_s	$20, $f25, $12
	.loc	8 136 12	#@in 64
	mul_s	$f6, $f6, $f24
	.loc	8 136 23	#@in 64
	sub_s	$f5, $f5, $f20
	.loc	8 136 12	#@in 65
	mul_s	$12, $f1, $12
	.loc	8 136 23	#@in 65
	sub_s	$f1, $f9, $20
	.loc	8 136 12	#@in 64
	sub_s	$f5, $f6, $f5
	.loc	8 136 12	#@in 65
	sub_s	$12, $12, $f1
	.loc	8 145 13	#@in 63
	sub_s	$fp, $f5, $12
.trax_main.76:
	.loc	8 204 14	#@in 56
	c_olt_s	$11, $zero
.trax_main.76.d:
	bc1t	.trax_main.83.d
	.loc	8 204 52	#@in 56
	c_olt_s	$zero, $11
.trax_main.78:
	.loc	8 204 26	#@in 56
	c_olt_s	$f13, $zero
	bc1t	.trax_main.83.d
	.loc	8 204 52	#@in 56
	c_olt_s	$zero, $11
.trax_main.80:
	.loc	8 204 38	#@in 56
	c_olt_s	$fp, $zero
	bc1f	.trax_main.90.d
	.loc	8 206 17	#@in 56
	add_s	$12, $11, $f13
.trax_main.83:
	.loc	8 204 52	#@in 56
	c_olt_s	$zero, $11
.trax_main.83.d:
	bc1f	.trax_main.85
	lw	$12, 128($sp)
.trax_main.84:
	move	$8, $f0
	lw	$11, 128($sp)
	j	.trax_main.103
	lw	$24, 128($sp)
.trax_main.85:
	.loc	8 204 64	#@in 56
	c_olt_s	$zero, $f13
	bc1f	.trax_main.87
	lw	$12, 128($sp)
.trax_main.86:
	move	$8, $f0
	lw	$11, 128($sp)
	j	.trax_main.103
	lw	$24, 128($sp)
.trax_main.87:
	.loc	8 204 76	#@in 56
	c_olt_s	$zero, $fp
	bc1f	.trax_main.90
	lw	$12, 128($sp)
.trax_main.88:
	move	$8, $f0
	lw	$11, 128($sp)
	j	.trax_main.103
	lw	$24, 128($sp)
.trax_main.90:
	.loc	8 206 17	#@in 56
	add_s	$12, $11, $f13
.trax_main.90.d:
	add_s	$f6, $12, $fp
	.loc	8 207 11	#@in 56
	and_m	$12, $f6, $f10
	.loc	8 207 24	#@in 56
	c_olt_s	$zero, $12
	bc1t	.trax_main.92.d
	mul_s	$12, $f14, $8
.trax_main.91:
	move	$8, $f0
	lw	$11, 128($sp)
	lw	$12, 128($sp)
	j	.trax_main.103
	lw	$24, 128($sp)
.trax_main.92:
	mul_s	$12, $f14, $8
.trax_main.92.d:
	mul_s	$f1, $f14, $24
	mul_s	$12, $11, $12
	mul_s	$f1, $f13, $f1
	mul_s	$f5, $f14, $23
	add_s	$12, $12, $f1
	mul_s	$f1, $fp, $f5
	.loc	8 211 16	#@in 56
	c_olt_s	$f6, $zero
	bc1f	.trax_main.95
	add_s	$f9, $12, $f1
.trax_main.93:
	.loc	8 211 29	#@in 56
	neg_s	$f9, $f9
.trax_main.95:
	.loc	8 212 16	#@in 56
	c_olt_s	$f6, $zero
	bc1f	.trax_main.98
	move	$12, $f6
.trax_main.97:
	.loc	8 212 29	#@in 56
	neg_s	$12, $f6
.trax_main.98:
	mul_s	$f1, $zero, $12
	.loc	8 213 16	#@in 56
	c_olt_s	$f1, $f9
	bc1t	.trax_main.100.d
	.loc	8 213 35	#@in 56
	mul_s	$12, $14, $12
.trax_main.99:
	move	$8, $f0
	lw	$11, 128($sp)
	lw	$12, 128($sp)
	.loc	8 213 16	#@in 56
	j	.trax_main.103
	lw	$24, 128($sp)
.trax_main.100:
	.loc	8 213 35	#@in 56
	mul_s	$12, $14, $12
.trax_main.100.d:
	c_ole_s	$f9, $12
	bc1t	.trax_main.102.d
	FPINV	$f1, $f6
.trax_main.101:
	move	$8, $f0
	lw	$11, 128($sp)
	lw	$12, 128($sp)
	j	.trax_main.103
	lw	$24, 128($sp)
.trax_main.102:
	FPINV	$f1, $f6
.trax_main.102.d:
	mul_s	$8, $f14, $8
	mul_s	$12, $f14, $24
	mul_s	$8, $11, $8
	mul_s	$12, $f13, $12
	mul_s	$24, $f14, $23
	add_s	$8, $8, $12
	mul_s	$12, $fp, $24
	add_s	$8, $8, $12
	.loc	8 216 15	#@in 56
	mul_s	$8, $8, $f1
	.loc	8 232 12	#@in 56
	mul_s	$11, $11, $f1
	.loc	8 233 12	#@in 56
	mul_s	$12, $f13, $f1
	.loc	8 234 12	#@in 56
	mul_s	$24, $fp, $f1
.trax_main.103:
	.loc	8 265 17	#@in 54
	c_olt_s	$8, $14
	bc1f	.trax_main.106
	nop
.trax_main.105:
	move	$14, $8
	move	$f22, $16
.trax_main.106:
	.loc	8 262 25	#@in 54
	bne	$16, $17, .trax_main.67
	addiu	$16, $16, 11
.trax_main.110:
	.loc	6 63 23	#@in 36
	bnez	$f19, .trax_main.112
	lw	$f5, 212($sp)
.trax_main.111:
	lw	$f28, 208($sp)
	sw	$f31, 88($sp)
	sw	$f23, 216($sp)
	j	.trax_main.224
	sw	$27, 220($sp)
.trax_main.112:
	sll	$8, $f19, 2
	addu	$11, $f18, $8
	.loc	6 66 17	#@in 36
	lw	$11, -4($11)
	.loc	6 66 31	#@in 36
	c_olt_s	$11, $14
	bc1f	.trax_main.110
	addiu	$f19, $f19, -1
.trax_main.113:
	addu	$8, $f16, $8
	.loc	6 69 16	#@in 36
	lw	$24, -4($8)
	.loc	6 69 9	#@in 36
	j	.trax_main.50
	sw	$f23, 216($sp)
.trax_main.115:
	lw	$27, 220($sp)
	lw	$f23, 216($sp)
	lw	$f31, 88($sp)
	sw	$f3, 0($sp)
	.loc	8 95 12	#@in 67
	c_ole_s	$f14, $f12
	bc1f	.trax_main.120
	sw	$8, 36($sp)
.trax_main.117:
	.loc	8 94 58	#@in 68
	and_m	$f13, $3, $f10
	.loc	8 95 12	#@in 67
	c_ole_s	$f13, $f12
	bc1f	.trax_main.120
	lw	$8, 184($sp)
.trax_main.118:
	j	.trax_main.121
	lw	$f17, 128($sp)
.trax_main.120:
	and_m	$f16, $3, $f10
	c_ole_s	$f16, $f14
	lw	$8, 184($sp)
	lw	$f9, 148($sp)
	move	$f17, $8
	movt	$f17, $f9, $fcc0
.trax_main.121:
	lw	$8, 184($sp)
	.loc	8 96 12	#@in 67
	bne	$f17, $8, .trax_main.123.d
	addiu	$f19, $f17, 1
.trax_main.122:
	lw	$8, 184($sp)
	j	.trax_main.124
	lw	$f19, 128($sp)
.trax_main.123:
	addiu	$f19, $f17, 1
.trax_main.123.d:
	lw	$8, 184($sp)
.trax_main.124:
	lw	$8, 184($sp)
	.loc	8 97 12	#@in 67
	beq	$f19, $8, .trax_main.127
	lw	$f18, 128($sp)
.trax_main.126:
	addiu	$f18, $f19, 1
.trax_main.127:
	.loc	8 89 59	#@in 69
	beqz	$f17, .trax_main.130
	lw	$8, 36($sp)
.trax_main.129:
	xori	$11, $f17, 1
	lw	$20, 4($sp)
	move	$8, $3
	movz	$8, $20, $11
.trax_main.130:
	c_olt_s	$8, $zero
	move	$15, $f19
	movt	$15, $f18, $fcc0
	.loc	8 89 59	#@in 70
	beqz	$15, .trax_main.133
	lw	$11, 36($sp)
.trax_main.132:
	xori	$12, $15, 1
	lw	$20, 4($sp)
	move	$11, $3
	movz	$11, $20, $12
.trax_main.133:
	c_olt_s	$8, $zero
	movt	$f18, $f19, $fcc0
	.loc	8 89 59	#@in 71
	beqz	$f18, .trax_main.136
	lw	$14, 36($sp)
.trax_main.135:
	xori	$12, $f18, 1
	lw	$20, 4($sp)
	move	$14, $3
	movz	$14, $20, $12
.trax_main.136:
	.loc	8 89 59	#@in 72
	beqz	$15, .trax_main.139
	move	$25, $9
.trax_main.138:
	xori	$12, $15, 1
	move	$25, $13
	movz	$25, $10, $12
.trax_main.139:
	.loc	8 89 59	#@in 73
	beqz	$f18, .trax_main.142
	move	$2, $9
.trax_main.141:
	xori	$12, $f18, 1
	move	$2, $13
	movz	$2, $10, $12
.trax_main.142:
	.loc	8 89 59	#@in 74
	beqz	$f17, .trax_main.145
	move	$f2, $9
.trax_main.144:
	xori	$12, $f17, 1
	move	$f2, $13
	movz	$f2, $10, $12
.trax_main.145:
	.loc	10 31 16	#@in 76
	sub_s	$12, $9, $9
	.loc	10 31 38	#@in 76
	sub_s	$26, $10, $10
	.loc	10 31 60	#@in 76
	sub_s	$24, $13, $13
	add_s	$26, $12, $26
	lw	$5, 36($sp)
	lw	$6, 36($sp)
	.loc	10 31 82	#@in 76
	sub_s	$12, $5, $6
	add_s	$26, $26, $24
	lw	$1, 4($sp)
	lw	$20, 4($sp)
	.loc	10 31 104	#@in 76
	sub_s	$24, $20, $1
	add_s	$12, $26, $12
	.loc	10 31 126	#@in 76
	sub_s	$26, $3, $3
	add_s	$12, $12, $24
	add_s	$12, $12, $26
	.loc	10 32 12	#@in 76
	c_eq_s	$12, $zero
	bc1t	.trax_main.147
	lw	$12, 128($sp)
.trax_main.146:
	lw	$7, 244($sp)
	j	.trax_main.148
	lw	$f24, 128($sp)
.trax_main.147:
	.loc	10 32 25	#@in 76
	add_s	$12, $f12, $f14
	and_m	$24, $3, $f10
	add_s	$12, $12, $24
	c_olt_s	$zero, $12
	lw	$f9, 148($sp)
	move	$12, $f9
	movf	$12, $zero, $fcc0
	lw	$7, 244($sp)
	lw	$f24, 128($sp)
.trax_main.148:
	lw	$f24, 128($sp)
	move	$24, $f24
	movn	$24, $7, $12
	.loc	6 32 10	#@in 66
	bnez	$24, .trax_main.150
	lw	$f5, 212($sp)
.trax_main.149:
	move	$14, $f0
	lw	$f22, 240($sp)
	lw	$f28, 208($sp)
	sw	$f31, 88($sp)
	sw	$f23, 216($sp)
	j	.trax_main.224
	sw	$27, 220($sp)
.trax_main.150:
	lw	$f14, 36($sp)
	FPINV	$26, $f14
	lw	$20, 4($sp)
	FPINV	$5, $20
	FPINV	$6, $3
	c_olt_s	$26, $zero
	lw	$f24, 128($sp)
	move	$7, $f24
	movt	$7, $f31, $fcc0
	c_olt_s	$5, $zero
	move	$f4, $f24
	movt	$f4, $f31, $fcc0
	subu	$f25, $f31, $7
	c_olt_s	$6, $zero
	.loc	10 71 59	#@in 78
	addu	$f1, $4, $f25
	lw	$f20, 224($sp)
	subu	$f26, $f20, $f4
	move	$f29, $f24
	movt	$f29, $f31, $fcc0
	sw	$f31, 88($sp)
	LOAD	$24, $f1, 0
	.loc	10 72 63	#@in 78
	addu	$f1, $4, $f26
	subu	$f30, $27, $f29
	sw	$27, 220($sp)
	.loc	10 71 17	#@in 78
	addu	$f5, $4, $7
	.loc	10 72 63	#@in 78
	LOAD	$12, $f1, 0
	.loc	10 73 63	#@in 78
	addu	$f3, $4, $f30
	.loc	10 71 17	#@in 78
	LOAD	$f1, $f5, 0
	addu	$f6, $4, $f4
	.loc	10 73 63	#@in 78
	LOAD	$27, $f3, 0
	.loc	10 72 17	#@in 78
	LOAD	$f3, $f6, 1
	addu	$f7, $4, $f29
	.loc	10 73 17	#@in 78
	LOAD	$f6, $f7, 2
	.loc	10 71 59	#@in 78
	sub_s	$24, $24, $9
	.loc	10 72 63	#@in 78
	sub_s	$1, $12, $10
	.loc	10 71 17	#@in 78
	sub_s	$f5, $f1, $9
	.loc	10 73 63	#@in 78
	sub_s	$f1, $27, $13
	.loc	10 71 58	#@in 78
	mul_s	$27, $24, $26
	.loc	10 72 17	#@in 78
	sub_s	$f9, $f3, $10
	.loc	10 72 62	#@in 78
	mul_s	$f7, $1, $5
	.loc	10 73 17	#@in 78
	sub_s	$f13, $f6, $13
	.loc	10 71 16	#@in 78
	mul_s	$f11, $f5, $26
	.loc	10 73 62	#@in 78
	mul_s	$f3, $f1, $6
	mul_s	$f1, $27, $19
	.loc	10 72 16	#@in 78
	mul_s	$f12, $f9, $5
	mul_s	$f5, $f7, $19
	.loc	10 73 16	#@in 78
	mul_s	$f13, $f13, $6
	FPMAX	$f14, $f11, $zero
	mul_s	$f3, $f3, $19
	FPMIN	$f6, $f1, $f0
	.loc	10 75 20	#@in 78
	FPMAX	$f15, $f12, $f14
	.loc	10 76 20	#@in 78
	FPMIN	$f5, $f5, $f6
	.loc	10 75 12	#@in 78
	FPMAX	$f1, $f13, $f15
	.loc	10 76 12	#@in 78
	FPMIN	$f3, $f3, $f5
	.loc	10 87 12	#@in 77
	c_ole_s	$f1, $f3
	bc1t	.trax_main.152.d
	.loc	4 10 17	#@in 66
	c_ole_s	$f0, $f1
.trax_main.151:
	move	$14, $f0
	lw	$f5, 212($sp)
	lw	$f22, 240($sp)
	lw	$f28, 208($sp)
	.loc	10 87 12	#@in 77
	j	.trax_main.224
	sw	$f23, 216($sp)
.trax_main.152:
	.loc	4 10 17	#@in 66
	c_ole_s	$f0, $f1
.trax_main.152.d:
	bc1f	.trax_main.154
	lw	$f5, 212($sp)
.trax_main.153:
	move	$14, $f0
	lw	$f22, 240($sp)
	lw	$f28, 208($sp)
	j	.trax_main.224
	sw	$f23, 216($sp)
.trax_main.154:
	.loc	11 48 12	#@in 79
	div_s	$27, $11, $8
	.loc	11 48 12	#@in 80
	div_s	$1, $14, $8
	FPINV	$f16, $8
	.loc	6 27 26	#@in 66
	addiu	$f3, $sp, 844
	addiu	$f11, $sp, 1100
	move	$14, $f0
	lw	$f15, 128($sp)
	lw	$f19, 128($sp)
	lw	$f22, 240($sp)
.trax_main.155:
	sll	$f12, $f19, 3
.trax_main.155.d:
	.loc	6 35 20	#@in 66
	addu	$f12, $4, $f12
	.loc	6 36 21	#@in 66
	LOAD	$f9, $f12, 6
	.loc	6 38 21	#@in 66
	bgez	$f9, .trax_main.169
	.loc	6 37 21	#@in 66
	LOAD	$f8, $f12, 7
.trax_main.156:
	sll	$8, $f8, 3
	.loc	6 39 42	#@in 66
	addu	$8, $4, $8
	.loc	10 71 59	#@in 82
	addu	$11, $8, $f25
	LOAD	$f6, $11, 0
	.loc	10 72 63	#@in 82
	addu	$24, $8, $f26
	.loc	10 71 17	#@in 82
	addu	$f1, $8, $7
	.loc	10 72 63	#@in 82
	LOAD	$f12, $24, 0
	.loc	10 73 63	#@in 82
	addu	$f9, $8, $f30
	.loc	10 71 17	#@in 82
	LOAD	$f19, $f1, 0
	addu	$f7, $8, $f4
	.loc	10 73 63	#@in 82
	LOAD	$f14, $f9, 0
	.loc	10 71 59	#@in 84
	LOAD	$f13, $11, 8
	.loc	10 72 17	#@in 82
	LOAD	$11, $f7, 1
	addu	$12, $8, $f29
	.loc	10 72 63	#@in 84
	LOAD	$24, $24, 8
	.loc	10 73 17	#@in 82
	LOAD	$8, $12, 2
	.loc	10 71 17	#@in 84
	LOAD	$f1, $f1, 8
	.loc	10 73 63	#@in 84
	LOAD	$f9, $f9, 8
	.loc	10 71 59	#@in 82
	sub_s	$17, $f6, $9
	.loc	10 72 17	#@in 84
	LOAD	$f7, $f7, 9
	.loc	10 72 63	#@in 82
	sub_s	$16, $f12, $10
	.loc	10 73 17	#@in 84
	LOAD	$f6, $12, 10
	.loc	10 71 17	#@in 82
	sub_s	$12, $f19, $9
	.loc	10 73 63	#@in 82
	sub_s	$f5, $f14, $13
	.loc	10 71 58	#@in 82
	mul_s	$17, $17, $26
	sub_s	$f12, $f13, $9
	.loc	10 72 17	#@in 82
	sub_s	$f27, $11, $10
	.loc	10 72 62	#@in 82
	mul_s	$fp, $16, $5
	sub_s	$16, $24, $10
	.loc	10 73 17	#@in 82
	sub_s	$11, $8, $13
	.loc	10 71 16	#@in 82
	mul_s	$f14, $12, $26
	.loc	10 73 62	#@in 82
	mul_s	$f19, $f5, $6
	mul_s	$23, $17, $19
	sub_s	$f13, $f1, $9
	sub_s	$f9, $f9, $13
	mul_s	$f12, $f12, $26
	.loc	10 72 16	#@in 82
	mul_s	$8, $f27, $5
	mul_s	$24, $fp, $19
	sub_s	$f1, $f7, $10
	mul_s	$f7, $16, $5
	.loc	10 73 16	#@in 82
	mul_s	$11, $11, $6
	FPMAX	$12, $f14, $zero
	mul_s	$f14, $f19, $19
	.loc	10 76 28	#@in 82
	FPMIN	$f5, $23, $14
	sub_s	$f6, $f6, $13
	mul_s	$f13, $f13, $26
	mul_s	$f19, $f9, $6
	mul_s	$f9, $f12, $19
	.loc	10 75 20	#@in 82
	FPMAX	$12, $8, $12
	.loc	10 76 20	#@in 82
	FPMIN	$24, $24, $f5
	mul_s	$8, $f1, $5
	mul_s	$f12, $f7, $19
	.loc	10 75 12	#@in 82
	FPMAX	$f1, $11, $12
	.loc	10 76 12	#@in 82
	FPMIN	$12, $f14, $24
	mul_s	$11, $f6, $6
	FPMAX	$24, $f13, $zero
	mul_s	$f14, $f19, $19
	FPMIN	$f19, $f9, $14
	c_ole_s	$f1, $12
	FPMAX	$8, $8, $24
	FPMIN	$f19, $f12, $f19
	movf	$f1, $f0, $fcc0
	FPMAX	$f6, $11, $8
	FPMIN	$8, $f14, $f19
	c_ole_s	$f6, $8
	movf	$f6, $f0, $fcc0
	.loc	4 10 17	#@in 66
	c_olt_s	$f1, $f0
	bc1f	.trax_main.166
	c_olt_s	$f6, $f0
.trax_main.157:
	bc1f	.trax_main.155
	move	$f19, $f8
.trax_main.159:
	.loc	6 43 28	#@in 66
	c_ole_s	$f1, $f6
	bc1t	.trax_main.162
	move	$f19, $f8
.trax_main.161:
	addiu	$f19, $f8, 1
.trax_main.162:
	.loc	6 44 34	#@in 66
	c_ole_s	$f1, $f6
	bc1f	.trax_main.165.d
	sll	$8, $f15, 2
.trax_main.164:
	addiu	$f8, $f8, 1
.trax_main.165:
	sll	$8, $f15, 2
.trax_main.165.d:
	.loc	6 44 17	#@in 66
	addu	$11, $f3, $8
	c_ole_s	$f1, $f6
	sw	$f8, 0($11)
	movt	$f1, $f6, $fcc0
	.loc	6 45 17	#@in 66
	addu	$8, $f11, $8
	sw	$f1, 0($8)
	.loc	6 47 17	#@in 66
	j	.trax_main.155
	addiu	$f15, $f15, 1
.trax_main.166:
	.loc	4 10 17	#@in 66
	c_olt_s	$f6, $f0
	bc1t	.trax_main.168.d
	addiu	$f19, $f8, 1
.trax_main.167:
	lw	$f5, 212($sp)
	lw	$f28, 208($sp)
	j	.trax_main.219
	sw	$f23, 216($sp)
.trax_main.168:
	addiu	$f19, $f8, 1
.trax_main.168.d:
	.loc	6 55 17	#@in 66
	j	.trax_main.155.d
	sll	$f12, $f19, 3
.trax_main.169:
	mul	$8, $f9, $f23
	sw	$f23, 216($sp)
	addu	$8, $f8, $8
	.loc	8 262 25	#@in 85
	bgtz	$f9, .trax_main.172
	addiu	$f7, $8, -11
.trax_main.171:
	lw	$f5, 212($sp)
	j	.trax_main.219
	lw	$f28, 208($sp)
.trax_main.172:
	.loc	8 184 14	#@in 87
	addu	$12, $f8, $15
	.loc	8 184 30	#@in 87
	addu	$24, $f8, $f18
	.loc	8 184 46	#@in 87
	addu	$f5, $f8, $f17
	.loc	8 185 17	#@in 87
	LOAD	$f6, $12, 0
	.loc	8 185 37	#@in 87
	LOAD	$8, $24, 0
	.loc	8 185 57	#@in 87
	LOAD	$f13, $f5, 0
	.loc	8 186 17	#@in 87
	LOAD	$f19, $12, 3
	.loc	8 186 37	#@in 87
	LOAD	$11, $24, 3
	.loc	8 186 57	#@in 87
	LOAD	$f9, $f5, 3
	.loc	8 187 17	#@in 87
	LOAD	$f1, $12, 6
	.loc	8 187 37	#@in 87
	LOAD	$24, $24, 6
	.loc	8 187 57	#@in 87
	LOAD	$f12, $f5, 6
	.loc	8 191 96	#@in 87
	sub_s	$12, $f9, $f13
	.loc	8 191 85	#@in 87
	sub_s	$f14, $11, $8
	.loc	8 191 48	#@in 87
	sub_s	$f31, $24, $8
	.loc	8 191 59	#@in 87
	sub_s	$17, $f12, $f13
	.loc	8 191 74	#@in 87
	sub_s	$f5, $f19, $f6
	.loc	8 191 37	#@in 87
	sub_s	$16, $f1, $f6
	.loc	3 31 15	#@in 88
	mul_s	$20, $f31, $12
	.loc	3 31 27	#@in 88
	mul_s	$23, $17, $f14
	.loc	3 31 38	#@in 88
	mul_s	$17, $17, $f5
	.loc	3 31 50	#@in 88
	mul_s	$fp, $16, $12
	.loc	3 31 15	#@in 88
	sub_s	$12, $20, $23
	.loc	3 31 38	#@in 88
	sub_s	$17, $17, $fp
	.loc	3 31 61	#@in 88
	mul_s	$f14, $16, $f14
	.loc	3 31 73	#@in 88
	mul_s	$16, $f31, $f5
	.loc	3 27 67	#@in 89
	mul_s	$f5, $12, $12
	.loc	3 27 79	#@in 89
	mul_s	$12, $17, $17
	.loc	3 31 61	#@in 88
	sub_s	$f14, $f14, $16
	.loc	3 27 67	#@in 89
	add_s	$f5, $f5, $12
	.loc	3 27 91	#@in 89
	mul_s	$f14, $f14, $f14
	.loc	3 27 67	#@in 89
	add_s	$f5, $f5, $f14
	.loc	8 192 29	#@in 87
	c_eq_s	$f5, $zero
	bc1f	.trax_main.174.d
	.loc	8 197 52	#@in 87
	sub_s	$f12, $f12, $f2
.trax_main.173:
	lw	$8, 128($sp)
	lw	$11, 128($sp)
	lw	$12, 128($sp)
	lw	$f5, 212($sp)
	move	$f19, $f0
	.loc	8 192 29	#@in 87
	j	.trax_main.212
	lw	$f28, 208($sp)
.trax_main.174:
	.loc	8 197 52	#@in 87
	sub_s	$f12, $f12, $f2
.trax_main.174.d:
	.loc	8 196 52	#@in 87
	sub_s	$f14, $f9, $f2
	.loc	8 197 16	#@in 87
	sub_s	$f1, $f1, $25
	.loc	8 200 21	#@in 87
	mul_s	$f5, $27, $f12
	.loc	8 196 34	#@in 87
	sub_s	$f9, $11, $2
	.loc	8 199 43	#@in 87
	mul_s	$11, $1, $f14
	.loc	8 197 34	#@in 87
	sub_s	$24, $24, $2
	.loc	8 200 43	#@in 87
	mul_s	$12, $1, $f12
	.loc	8 196 16	#@in 87
	sub_s	$16, $f19, $25
	.loc	8 199 21	#@in 87
	mul_s	$17, $27, $f14
	.loc	8 200 16	#@in 87
	sub_s	$f19, $f1, $f5
	.loc	8 199 38	#@in 87
	sub_s	$11, $f9, $11
	.loc	8 200 38	#@in 87
	sub_s	$f1, $24, $12
	.loc	8 199 16	#@in 87
	sub_s	$23, $16, $17
	.loc	8 143 15	#@in 90
	mul_s	$16, $f19, $11
	.loc	8 143 23	#@in 90
	mul_s	$f9, $f1, $23
	.loc	8 143 15	#@in 90
	sub_s	$24, $16, $f9
	.loc	8 144 23	#@in 90
	c_eq_s	$24, $zero
	bc1f	.trax_main.177
	nop
.trax_main.176:
	mul_s	$f5, $18, $f19
	mul_s	$12, $18, $11
	mul_s	$17, $18, $f1
	mul_s	$20, $18, $23
	.loc	8 134 22	#@in 91
	sub_s	$24, $f5, $f19
	.loc	8 134 42	#@in 91
	sub_s	$fp, $12, $11
	.loc	8 134 22	#@in 92
	sub_s	$f20, $17, $f1
	.loc	8 134 42	#@in 92
	sub_s	$f21, $20, $23
	.loc	8 134 16	#@in 91
	sub_s	$24, $f5, $24
	.loc	8 134 36	#@in 91
	sub_s	$f5, $12, $fp
	.loc	8 134 16	#@in 92
	sub_s	$f31, $17, $f20
	.loc	8 134 36	#@in 92
	sub_s	$f21, $20, $f21
	.loc	8 135 16	#@in 91
	sub_s	$17, $f19, $24
	.loc	8 136 29	#@in 91
	mul_s	$12, $24, $f5
	.loc	8 135 16	#@in 92
	sub_s	$fp, $f1, $f31
	.loc	8 136 29	#@in 92
	mul_s	$20, $f31, $f21
	.loc	8 135 29	#@in 91
	sub_s	$f20, $11, $f5
	.loc	8 136 25	#@in 91
	sub_s	$12, $16, $12
	.loc	8 136 40	#@in 91
	mul_s	$16, $17, $f5
	.loc	8 135 29	#@in 92
	sub_s	$f5, $23, $f21
	.loc	8 136 25	#@in 92
	sub_s	$20, $f9, $20
	.loc	8 136 40	#@in 92
	mul_s	$f21, $fp, $f21
	.loc	8 136 24	#@in 91
	sub_s	$f9, $12, $16
	.loc	8 136 51	#@in 91
	mul_s	$12, $24, $f20
	.loc	8 136 24	#@in 92
	sub_s	$24, $20, $f21
	.loc	8 136 51	#@in 92
	mul_s	$20, $f31, $f5
	.loc	8 136 12	#@in 91
	mul_s	$16, $17, $f20
	.loc	8 136 23	#@in 91
	sub_s	$f9, $f9, $12
	.loc	8 136 12	#@in 92
	mul_s	$f5, $fp, $f5
	.loc	8 136 23	#@in 92
	sub_s	$12, $24, $20
	.loc	8 136 12	#@in 91
	sub_s	$f9, $16, $f9
	.loc	8 136 12	#@in 92
	sub_s	$f5, $f5, $12
	.loc	8 145 13	#@in 90
	sub_s	$24, $f9, $f5
.trax_main.177:
	.loc	8 195 52	#@in 87
	sub_s	$f13, $f13, $f2
	.loc	8 195 16	#@in 87
	sub_s	$f5, $f6, $25
	.loc	8 198 21	#@in 87
	mul_s	$f6, $27, $f13
	.loc	8 195 34	#@in 87
	sub_s	$f9, $8, $2
	.loc	8 198 43	#@in 87
	mul_s	$8, $1, $f13
	.loc	8 198 16	#@in 87
	sub_s	$16, $f5, $f6
	.loc	8 198 38	#@in 87
	sub_s	$17, $f9, $8
	.loc	8 143 15	#@in 93
	mul_s	$f9, $16, $f1
	.loc	8 143 23	#@in 93
	mul_s	$f6, $17, $f19
	.loc	8 143 15	#@in 93
	sub_s	$8, $f9, $f6
	.loc	8 144 23	#@in 93
	c_eq_s	$8, $zero
	bc1f	.trax_main.180.d
	.loc	8 143 15	#@in 94
	mul_s	$fp, $23, $17
.trax_main.179:
	mul_s	$f5, $18, $16
	mul_s	$12, $18, $f1
	mul_s	$20, $18, $17
	mul_s	$f20, $18, $f19
	.loc	8 134 22	#@in 95
	sub_s	$8, $f5, $16
	sub_s	$fp, $12, $f1
	.loc	8 134 22	#@in 96
	sub_s	$f21, $20, $17
	sub_s	$f23, $f20, $f19
	.loc	8 134 16	#@in 95
	sub_s	$8, $f5, $8
	sub_s	$f5, $12, $fp
	.loc	8 134 16	#@in 96
	sub_s	$fp, $20, $f21
	sub_s	$f24, $f20, $f23
	.loc	8 135 16	#@in 95
	sub_s	$f20, $16, $8
	.loc	8 136 29	#@in 95
	mul_s	$20, $8, $f5
	.loc	8 135 16	#@in 96
	sub_s	$f21, $17, $fp
	.loc	8 136 29	#@in 96
	mul_s	$12, $fp, $f24
	sub_s	$f23, $f1, $f5
	.loc	8 136 25	#@in 95
	sub_s	$f9, $f9, $20
	.loc	8 136 40	#@in 95
	mul_s	$20, $f20, $f5
	sub_s	$f5, $f19, $f24
	.loc	8 136 25	#@in 96
	sub_s	$12, $f6, $12
	.loc	8 136 40	#@in 96
	mul_s	$f24, $f21, $f24
	.loc	8 136 24	#@in 95
	sub_s	$f6, $f9, $20
	.loc	8 136 51	#@in 95
	mul_s	$8, $8, $f23
	.loc	8 136 24	#@in 96
	sub_s	$f9, $12, $f24
	.loc	8 136 51	#@in 96
	mul_s	$20, $fp, $f5
	.loc	8 136 12	#@in 95
	mul_s	$12, $f20, $f23
	.loc	8 136 23	#@in 95
	sub_s	$8, $f6, $8
	.loc	8 136 12	#@in 96
	mul_s	$f5, $f21, $f5
	.loc	8 136 23	#@in 96
	sub_s	$f6, $f9, $20
	.loc	8 136 12	#@in 95
	sub_s	$f9, $12, $8
	.loc	8 136 12	#@in 96
	sub_s	$f5, $f5, $f6
	.loc	8 145 13	#@in 93
	sub_s	$8, $f9, $f5
.trax_main.180:
	.loc	8 143 15	#@in 94
	mul_s	$fp, $23, $17
.trax_main.180.d:
	.loc	8 143 23	#@in 94
	mul_s	$f9, $11, $16
	.loc	8 143 15	#@in 94
	sub_s	$f6, $fp, $f9
	.loc	8 144 23	#@in 94
	c_eq_s	$f6, $zero
	bc1f	.trax_main.183.d
	.loc	8 204 14	#@in 87
	c_olt_s	$24, $zero
.trax_main.182:
	mul_s	$f5, $18, $23
	mul_s	$12, $18, $17
	mul_s	$20, $18, $11
	mul_s	$f21, $18, $16
	sub_s	$f6, $f5, $23
	sub_s	$f20, $12, $17
	sub_s	$f23, $20, $11
	sub_s	$f24, $f21, $16
	sub_s	$f6, $f5, $f6
	sub_s	$f5, $12, $f20
	sub_s	$f20, $20, $f23
	sub_s	$f27, $f21, $f24
	sub_s	$f21, $23, $f6
	.loc	8 136 29	#@in 97
	mul_s	$12, $f6, $f5
	sub_s	$f23, $11, $f20
	.loc	8 136 29	#@in 98
	mul_s	$20, $f20, $f27
	sub_s	$f24, $17, $f5
	.loc	8 136 25	#@in 97
	sub_s	$12, $fp, $12
	.loc	8 136 40	#@in 97
	mul_s	$fp, $f21, $f5
	sub_s	$f5, $16, $f27
	.loc	8 136 25	#@in 98
	sub_s	$20, $f9, $20
	.loc	8 136 40	#@in 98
	mul_s	$f27, $f23, $f27
	.loc	8 136 24	#@in 97
	sub_s	$f9, $12, $fp
	.loc	8 136 51	#@in 97
	mul_s	$12, $f6, $f24
	.loc	8 136 24	#@in 98
	sub_s	$f6, $20, $f27
	.loc	8 136 51	#@in 98
	mul_s	$fp, $f20, $f5
	.loc	8 136 12	#@in 97
	mul_s	$20, $f21, $f24
	.loc	8 136 23	#@in 97
	sub_s	$12, $f9, $12
	.loc	8 136 12	#@in 98
	mul_s	$f5, $f23, $f5
	.loc	8 136 23	#@in 98
	sub_s	$f6, $f6, $fp
	.loc	8 136 12	#@in 97
	sub_s	$f9, $20, $12
	.loc	8 136 12	#@in 98
	sub_s	$f5, $f5, $f6
	.loc	8 145 13	#@in 94
	sub_s	$f6, $f9, $f5
.trax_main.183:
	.loc	8 204 14	#@in 87
	c_olt_s	$24, $zero
.trax_main.183.d:
	bc1t	.trax_main.190.d
	.loc	8 204 52	#@in 87
	c_olt_s	$zero, $24
.trax_main.185:
	.loc	8 204 26	#@in 87
	c_olt_s	$8, $zero
	bc1t	.trax_main.190.d
	.loc	8 204 52	#@in 87
	c_olt_s	$zero, $24
.trax_main.187:
	.loc	8 204 38	#@in 87
	c_olt_s	$f6, $zero
	bc1f	.trax_main.197.d
	.loc	8 206 17	#@in 87
	add_s	$12, $24, $8
.trax_main.190:
	.loc	8 204 52	#@in 87
	c_olt_s	$zero, $24
.trax_main.190.d:
	bc1f	.trax_main.192
	lw	$12, 128($sp)
.trax_main.191:
	lw	$8, 128($sp)
	lw	$11, 128($sp)
	lw	$f5, 212($sp)
	move	$f19, $f0
	j	.trax_main.212
	lw	$f28, 208($sp)
.trax_main.192:
	.loc	8 204 64	#@in 87
	c_olt_s	$zero, $8
	bc1f	.trax_main.194
	lw	$12, 128($sp)
.trax_main.193:
	lw	$8, 128($sp)
	lw	$11, 128($sp)
	lw	$f5, 212($sp)
	move	$f19, $f0
	j	.trax_main.212
	lw	$f28, 208($sp)
.trax_main.194:
	.loc	8 204 76	#@in 87
	c_olt_s	$zero, $f6
	bc1f	.trax_main.197
	lw	$12, 128($sp)
.trax_main.195:
	lw	$8, 128($sp)
	lw	$11, 128($sp)
	lw	$f5, 212($sp)
	move	$f19, $f0
	j	.trax_main.212
	lw	$f28, 208($sp)
.trax_main.197:
	.loc	8 206 17	#@in 87
	add_s	$12, $24, $8
.trax_main.197.d:
	add_s	$fp, $12, $f6
	.loc	8 207 11	#@in 87
	and_m	$12, $fp, $f10
	.loc	8 207 24	#@in 87
	c_olt_s	$zero, $12
	bc1t	.trax_main.199.d
	mul_s	$12, $f16, $f13
.trax_main.198:
	lw	$8, 128($sp)
	lw	$11, 128($sp)
	lw	$12, 128($sp)
	lw	$f5, 212($sp)
	move	$f19, $f0
	j	.trax_main.212
	lw	$f28, 208($sp)
.trax_main.199:
	mul_s	$12, $f16, $f13
.trax_main.199.d:
	mul_s	$f5, $f16, $f14
	mul_s	$12, $24, $12
	mul_s	$f5, $8, $f5
	mul_s	$f9, $f16, $f12
	add_s	$12, $12, $f5
	mul_s	$f5, $f6, $f9
	.loc	8 211 16	#@in 87
	c_olt_s	$fp, $zero
	bc1f	.trax_main.202
	add_s	$f9, $12, $f5
.trax_main.200:
	.loc	8 211 29	#@in 87
	neg_s	$f9, $f9
.trax_main.202:
	.loc	8 212 16	#@in 87
	c_olt_s	$fp, $zero
	bc1f	.trax_main.205
	move	$12, $fp
.trax_main.204:
	.loc	8 212 29	#@in 87
	neg_s	$12, $fp
.trax_main.205:
	mul_s	$f5, $zero, $12
	.loc	8 213 16	#@in 87
	c_olt_s	$f5, $f9
	bc1t	.trax_main.207.d
	.loc	8 213 35	#@in 87
	mul_s	$12, $14, $12
.trax_main.206:
	lw	$8, 128($sp)
	lw	$11, 128($sp)
	lw	$12, 128($sp)
	lw	$f5, 212($sp)
	move	$f19, $f0
	.loc	8 213 16	#@in 87
	j	.trax_main.212
	lw	$f28, 208($sp)
.trax_main.207:
	.loc	8 213 35	#@in 87
	mul_s	$12, $14, $12
.trax_main.207.d:
	c_ole_s	$f9, $12
	bc1t	.trax_main.209.d
	mul_s	$f13, $f16, $f13
.trax_main.208:
	lw	$8, 128($sp)
	lw	$11, 128($sp)
	lw	$12, 128($sp)
	lw	$f5, 212($sp)
	move	$f19, $f0
	j	.trax_main.212
	lw	$f28, 208($sp)
.trax_main.209:
	mul_s	$f13, $f16, $f13
.trax_main.209.d:
	mul_s	$f14, $f16, $f14
	mul_s	$f12, $f16, $f12
	.loc	8 219 32	#@in 87
	and_m	$12, $f13, $f10
	.loc	8 219 43	#@in 87
	and_m	$f9, $f14, $f10
	.loc	8 221 32	#@in 87
	and_m	$f5, $17, $f10
	.loc	8 221 43	#@in 87
	and_m	$17, $11, $f10
	.loc	8 219 28	#@in 87
	FPMAX	$11, $12, $f9
	.loc	8 219 55	#@in 87
	and_m	$12, $f12, $f10
	.loc	8 221 28	#@in 87
	FPMAX	$f5, $f5, $17
	.loc	8 221 55	#@in 87
	and_m	$f1, $f1, $f10
	.loc	8 219 24	#@in 87
	FPMAX	$11, $11, $12
	.loc	8 220 32	#@in 87
	and_m	$12, $16, $f10
	.loc	8 220 43	#@in 87
	and_m	$16, $23, $f10
	.loc	8 221 24	#@in 87
	FPMAX	$f9, $f5, $f1
	.loc	8 220 28	#@in 87
	FPMAX	$12, $12, $16
	.loc	8 220 55	#@in 87
	and_m	$f19, $f19, $f10
	.loc	8 224 40	#@in 87
	add_s	$f1, $f9, $11
	.loc	8 220 24	#@in 87
	FPMAX	$f19, $12, $f19
	lw	$f5, 212($sp)
	mul_s	$12, $f5, $f19
	mul_s	$16, $22, $f1
	.loc	8 223 40	#@in 87
	add_s	$17, $f19, $11
	FPINV	$f1, $fp
	.loc	8 52 21	#@in 87
	mul_s	$12, $12, $f9
	.loc	8 225 65	#@in 87
	mul_s	$f19, $16, $f19
	mul_s	$16, $22, $17
	.loc	8 52 21	#@in 87
	add_s	$f19, $12, $f19
	.loc	8 225 84	#@in 87
	mul_s	$f9, $16, $f9
	.loc	8 226 31	#@in 87
	and_m	$12, $24, $f10
	.loc	8 226 41	#@in 87
	and_m	$16, $8, $f10
	.loc	8 226 27	#@in 87
	FPMAX	$12, $12, $16
	.loc	8 226 52	#@in 87
	and_m	$16, $f6, $f10
	.loc	8 52 21	#@in 87
	add_s	$f19, $f19, $f9
	.loc	8 226 23	#@in 87
	FPMAX	$f9, $12, $16
	mul_s	$12, $21, $f9
	lw	$16, 140($sp)
	mul_s	$16, $16, $f19
	.loc	8 53 21	#@in 87
	mul_s	$f19, $12, $11
	.loc	8 227 64	#@in 87
	mul_s	$12, $16, $11
	mul_s	$11, $21, $11
	mul_s	$f13, $24, $f13
	mul_s	$16, $8, $f14
	.loc	8 53 21	#@in 87
	add_s	$f14, $f19, $12
	.loc	8 227 83	#@in 87
	mul_s	$f19, $11, $f9
	add_s	$f9, $f13, $16
	mul_s	$f12, $f6, $f12
	.loc	8 53 21	#@in 87
	add_s	$f13, $f14, $f19
	add_s	$f9, $f9, $f12
	lw	$f28, 208($sp)
	mul_s	$f13, $f28, $f13
	.loc	8 227 102	#@in 87
	and_m	$11, $f1, $f10
	.loc	8 216 15	#@in 87
	mul_s	$f19, $f9, $f1
	.loc	8 227 25	#@in 87
	mul_s	$11, $f13, $11
	.loc	8 228 19	#@in 87
	c_olt_s	$11, $f19
	bc1t	.trax_main.211.d
	.loc	8 232 12	#@in 87
	mul_s	$11, $24, $f1
.trax_main.210:
	lw	$8, 128($sp)
	lw	$11, 128($sp)
	lw	$12, 128($sp)
	.loc	8 228 19	#@in 87
	j	.trax_main.212
	move	$f19, $f0
.trax_main.211:
	.loc	8 232 12	#@in 87
	mul_s	$11, $24, $f1
.trax_main.211.d:
	.loc	8 233 12	#@in 87
	mul_s	$8, $8, $f1
	.loc	8 234 12	#@in 87
	mul_s	$12, $f6, $f1
.trax_main.212:
	.loc	8 265 17	#@in 85
	c_olt_s	$f19, $14
	bc1f	.trax_main.215
	nop
.trax_main.214:
	move	$14, $f19
	move	$f22, $f8
.trax_main.215:
	.loc	8 262 25	#@in 85
	beq	$f8, $f7, .trax_main.219
	addiu	$f19, $f8, 11
.trax_main.216:
	move	$f8, $f19
	sw	$f28, 208($sp)
	j	.trax_main.172
	sw	$f5, 212($sp)
.trax_main.219:
	.loc	6 63 23	#@in 66
	beqz	$f15, .trax_main.224
	sll	$f13, $f15, 2
.trax_main.221:
	addu	$f19, $f11, $f13
	.loc	6 66 17	#@in 66
	lw	$f19, -4($f19)
	.loc	6 66 31	#@in 66
	c_olt_s	$f19, $14
	bc1f	.trax_main.219
	addiu	$f15, $f15, -1
.trax_main.222:
	addu	$f19, $f3, $f13
	.loc	6 69 16	#@in 66
	lw	$f19, -4($f19)
	lw	$f23, 216($sp)
	sw	$f28, 208($sp)
	.loc	6 69 9	#@in 66
	j	.trax_main.155
	sw	$f5, 212($sp)
.trax_main.224:
	.loc	2 67 29
	bgez	$f22, .trax_main.226
	lw	$f16, 8($sp)
.trax_main.225:
	lw	$f21, 108($sp)
	.loc	3 24 76	#@in 99
	mul_s	$11, $f16, $f21
	lw	$6, 104($sp)
	lw	$fp, 12($sp)
	.loc	3 24 87	#@in 99
	mul_s	$10, $fp, $6
	lw	$f2, 100($sp)
	lw	$f19, 16($sp)
	.loc	3 24 98	#@in 99
	mul_s	$9, $f19, $f2
	lw	$f18, 44($sp)
	.loc	3 22 76	#@in 100
	add_s	$f18, $f18, $11
	lw	$17, 48($sp)
	sw	$f18, 44($sp)
	.loc	3 22 87	#@in 100
	add_s	$17, $17, $10
	lw	$f27, 52($sp)
	sw	$17, 48($sp)
	.loc	3 22 98	#@in 100
	add_s	$f27, $f27, $9
	sw	$f27, 52($sp)
	lw	$15, 44($sp)
	lw	$2, 56($sp)
	lw	$5, 112($sp)
	lw	$f7, 156($sp)
	.loc	2 68 21
	j	.trax_main.558
	lw	$f18, 136($sp)
.trax_main.226:
	.loc	3 53 57	#@in 103
	LOAD	$8, $f22, 0
	.loc	3 53 73	#@in 103
	LOAD	$24, $f22, 1
	.loc	3 53 89	#@in 103
	LOAD	$15, $f22, 2
	.loc	3 53 57	#@in 104
	LOAD	$14, $f22, 3
	.loc	3 53 73	#@in 104
	LOAD	$27, $f22, 4
	.loc	3 53 89	#@in 104
	LOAD	$26, $f22, 5
	.loc	3 53 57	#@in 105
	LOAD	$25, $f22, 6
	.loc	3 53 73	#@in 105
	LOAD	$1, $f22, 7
	.loc	3 53 89	#@in 105
	LOAD	$5, $f22, 8
	.loc	3 23 87	#@in 106
	sub_s	$11, $27, $24
	.loc	3 23 98	#@in 106
	sub_s	$26, $26, $15
	.loc	3 23 87	#@in 107
	sub_s	$24, $1, $24
	.loc	3 23 98	#@in 107
	sub_s	$27, $5, $15
	.loc	3 23 76	#@in 107
	sub_s	$12, $25, $8
	.loc	3 23 76	#@in 106
	sub_s	$15, $14, $8
	.loc	3 31 15	#@in 108
	mul_s	$5, $11, $27
	.loc	3 31 27	#@in 108
	mul_s	$6, $26, $24
	.loc	3 31 38	#@in 108
	mul_s	$26, $26, $12
	.loc	3 31 50	#@in 108
	mul_s	$1, $15, $27
	.loc	3 31 15	#@in 108
	sub_s	$8, $5, $6
	.loc	3 31 38	#@in 108
	sub_s	$14, $26, $1
	.loc	3 31 61	#@in 108
	mul_s	$15, $15, $24
	.loc	3 31 73	#@in 108
	mul_s	$24, $11, $12
	.loc	3 27 67	#@in 110
	mul_s	$5, $8, $8
	.loc	3 27 79	#@in 110
	mul_s	$6, $14, $14
	.loc	3 31 61	#@in 108
	sub_s	$11, $15, $24
	.loc	3 27 67	#@in 110
	add_s	$25, $5, $6
	.loc	3 27 91	#@in 110
	mul_s	$27, $11, $11
	.loc	3 27 67	#@in 110
	add_s	$26, $25, $27
	FPINVSQRT	$15, $26
	.loc	3 25 72	#@in 111
	mul_s	$f9, $8, $15
	sw	$f9, 20($sp)
	.loc	3 25 81	#@in 111
	mul_s	$f26, $14, $15
	lw	$5, 36($sp)
	sw	$f26, 24($sp)
	.loc	3 27 67	#@in 113
	mul_s	$26, $f9, $5
	lw	$20, 4($sp)
	.loc	3 27 79	#@in 113
	mul_s	$1, $f26, $20
	.loc	3 25 90	#@in 111
	mul_s	$f25, $11, $15
	.loc	3 27 67	#@in 113
	add_s	$25, $26, $1
	.loc	3 27 91	#@in 113
	mul_s	$27, $f25, $3
	.loc	3 27 67	#@in 113
	add_s	$26, $25, $27
	.loc	5 35 81	#@in 112
	c_olt_s	$zero, $26
	bc1f	.trax_main.229
	sw	$f25, 28($sp)
.trax_main.228:
	lw	$f9, 20($sp)
	.loc	3 26 61	#@in 114
	neg_s	$f9, $f9
	lw	$f26, 24($sp)
	sw	$f9, 20($sp)
	.loc	3 26 67	#@in 114
	neg_s	$f26, $f26
	lw	$f25, 28($sp)
	sw	$f26, 24($sp)
	.loc	3 26 73	#@in 114
	neg_s	$f25, $f25
	sw	$f25, 28($sp)
.trax_main.229:
	.loc	8 70 48	#@in 115
	LOAD	$25, $f22, 10
	lw	$11, 36($sp)
	and_m	$f1, $11, $f10
	lw	$20, 4($sp)
	sw	$f1, 192($sp)
	and_m	$f4, $20, $f10
	lw	$5, 236($sp)
	sw	$f4, 188($sp)
	mul	$27, $25, $5
	lw	$f29, 232($sp)
	.loc	5 28 68	#@in 116
	addu	$26, $f29, $27
	.loc	3 53 57	#@in 117
	LOAD	$27, $26, 4
	sw	$27, 124($sp)
	.loc	3 53 73	#@in 117
	LOAD	$f11, $26, 5
	sw	$f11, 120($sp)
	.loc	3 53 89	#@in 117
	LOAD	$15, $26, 6
	.loc	8 95 12	#@in 119
	c_ole_s	$f4, $f1
	bc1t	.trax_main.231
	sw	$15, 116($sp)
.trax_main.230:
	sw	$f4, 188($sp)
	j	.trax_main.234
	sw	$f1, 192($sp)
.trax_main.231:
	sw	$f4, 188($sp)
	and_m	$5, $3, $f10
	c_ole_s	$5, $f1
	bc1f	.trax_main.234
	sw	$f1, 192($sp)
.trax_main.232:
	lw	$8, 184($sp)
	j	.trax_main.235
	lw	$f1, 128($sp)
.trax_main.234:
	and_m	$7, $3, $f10
	lw	$f4, 188($sp)
	c_ole_s	$7, $f4
	lw	$8, 184($sp)
	lw	$f9, 148($sp)
	move	$f1, $8
	movt	$f1, $f9, $fcc0
.trax_main.235:
	lw	$8, 184($sp)
	.loc	8 96 12	#@in 119
	bne	$f1, $8, .trax_main.237.d
	addiu	$f6, $f1, 1
.trax_main.236:
	lw	$8, 184($sp)
	j	.trax_main.238
	lw	$f6, 128($sp)
.trax_main.237:
	addiu	$f6, $f1, 1
.trax_main.237.d:
	lw	$8, 184($sp)
.trax_main.238:
	lw	$8, 184($sp)
	.loc	8 97 12	#@in 119
	beq	$f6, $8, .trax_main.241
	lw	$2, 128($sp)
.trax_main.240:
	addiu	$2, $f6, 1
.trax_main.241:
	.loc	8 89 59	#@in 120
	beqz	$f1, .trax_main.244
	lw	$f16, 36($sp)
.trax_main.243:
	xori	$f9, $f1, 1
	lw	$20, 4($sp)
	move	$f16, $3
	movz	$f16, $20, $f9
.trax_main.244:
	c_olt_s	$f16, $zero
	move	$f2, $f6
	movt	$f2, $2, $fcc0
	.loc	8 89 59	#@in 121
	beqz	$f2, .trax_main.247
	lw	$8, 36($sp)
.trax_main.246:
	xori	$f14, $f2, 1
	lw	$20, 4($sp)
	move	$8, $3
	movz	$8, $20, $f14
.trax_main.247:
	c_olt_s	$f16, $zero
	movt	$2, $f6, $fcc0
	.loc	8 89 59	#@in 122
	beqz	$2, .trax_main.250
	lw	$15, 36($sp)
.trax_main.249:
	xori	$f19, $2, 1
	lw	$20, 4($sp)
	move	$15, $3
	movz	$15, $20, $f19
.trax_main.250:
	.loc	8 89 59	#@in 123
	beqz	$f2, .trax_main.253
	move	$11, $9
.trax_main.252:
	xori	$12, $f2, 1
	move	$11, $13
	movz	$11, $10, $12
.trax_main.253:
	.loc	8 89 59	#@in 124
	beqz	$2, .trax_main.256
	move	$14, $9
.trax_main.255:
	xori	$12, $2, 1
	move	$14, $13
	movz	$14, $10, $12
.trax_main.256:
	.loc	8 89 59	#@in 125
	beqz	$f1, .trax_main.259
	move	$1, $9
.trax_main.258:
	xori	$12, $f1, 1
	move	$1, $13
	movz	$1, $10, $12
.trax_main.259:
	.loc	11 48 12	#@in 126
	div_s	$27, $8, $f16
	.loc	11 48 12	#@in 127
	div_s	$25, $15, $f16
	.loc	8 184 46	#@in 130
	addu	$8, $f22, $f1
	.loc	8 186 57	#@in 130
	LOAD	$12, $8, 3
	.loc	8 187 57	#@in 130
	LOAD	$24, $8, 6
	.loc	8 184 14	#@in 130
	addu	$5, $f22, $f2
	.loc	8 184 30	#@in 130
	addu	$2, $f22, $2
	.loc	8 186 17	#@in 130
	LOAD	$15, $5, 3
	.loc	8 186 37	#@in 130
	LOAD	$26, $2, 3
	.loc	8 187 17	#@in 130
	LOAD	$7, $5, 6
	.loc	8 187 37	#@in 130
	LOAD	$6, $2, 6
	.loc	8 197 52	#@in 130
	sub_s	$f3, $24, $1
	.loc	8 196 52	#@in 130
	sub_s	$f8, $12, $1
	.loc	8 197 16	#@in 130
	sub_s	$12, $7, $11
	.loc	8 196 34	#@in 130
	sub_s	$24, $26, $14
	.loc	8 197 34	#@in 130
	sub_s	$6, $6, $14
	.loc	8 200 21	#@in 130
	mul_s	$26, $27, $f3
	.loc	8 199 43	#@in 130
	mul_s	$7, $25, $f8
	.loc	8 200 43	#@in 130
	mul_s	$f1, $25, $f3
	.loc	8 196 16	#@in 130
	sub_s	$f2, $15, $11
	.loc	8 199 21	#@in 130
	mul_s	$f4, $27, $f8
	.loc	8 200 16	#@in 130
	sub_s	$15, $12, $26
	.loc	8 199 38	#@in 130
	sub_s	$26, $24, $7
	.loc	8 200 38	#@in 130
	sub_s	$24, $6, $f1
	.loc	8 199 16	#@in 130
	sub_s	$f11, $f2, $f4
	.loc	8 185 17	#@in 130
	LOAD	$7, $5, 0
	.loc	8 185 37	#@in 130
	LOAD	$5, $2, 0
	.loc	8 185 57	#@in 130
	LOAD	$f1, $8, 0
	.loc	8 143 15	#@in 131
	mul_s	$2, $15, $26
	.loc	8 143 23	#@in 131
	mul_s	$f17, $24, $f11
	.loc	8 143 15	#@in 131
	sub_s	$8, $2, $f17
	.loc	8 144 23	#@in 131
	c_eq_s	$8, $zero
	bc1f	.trax_main.262.d
	.loc	8 195 52	#@in 130
	sub_s	$f2, $f1, $1
.trax_main.261:
	.loc	8 133 16	#@in 132
	mul_s	$8, $18, $15
	.loc	8 133 34	#@in 132
	mul_s	$12, $18, $26
	.loc	8 133 16	#@in 133
	mul_s	$6, $18, $24
	.loc	8 133 34	#@in 133
	mul_s	$f2, $18, $f11
	.loc	8 134 22	#@in 132
	sub_s	$f4, $8, $15
	.loc	8 134 42	#@in 132
	sub_s	$f6, $12, $26
	.loc	8 134 22	#@in 133
	sub_s	$f7, $6, $24
	.loc	8 134 42	#@in 133
	sub_s	$f9, $f2, $f11
	.loc	8 134 16	#@in 132
	sub_s	$8, $8, $f4
	.loc	8 134 36	#@in 132
	sub_s	$12, $12, $f6
	.loc	8 134 16	#@in 133
	sub_s	$6, $6, $f7
	.loc	8 134 36	#@in 133
	sub_s	$f7, $f2, $f9
	.loc	8 135 16	#@in 132
	sub_s	$f2, $15, $8
	.loc	8 136 29	#@in 132
	mul_s	$f12, $8, $12
	.loc	8 135 16	#@in 133
	sub_s	$f4, $24, $6
	.loc	8 136 29	#@in 133
	mul_s	$f9, $6, $f7
	.loc	8 135 29	#@in 132
	sub_s	$f6, $26, $12
	.loc	8 136 25	#@in 132
	sub_s	$2, $2, $f12
	.loc	8 136 40	#@in 132
	mul_s	$f12, $f2, $12
	.loc	8 135 29	#@in 133
	sub_s	$12, $f11, $f7
	.loc	8 136 25	#@in 133
	sub_s	$f9, $f17, $f9
	.loc	8 136 40	#@in 133
	mul_s	$f13, $f4, $f7
	.loc	8 136 24	#@in 132
	sub_s	$2, $2, $f12
	.loc	8 136 51	#@in 132
	mul_s	$f7, $8, $f6
	.loc	8 136 24	#@in 133
	sub_s	$8, $f9, $f13
	.loc	8 136 51	#@in 133
	mul_s	$f9, $6, $12
	.loc	8 136 12	#@in 132
	mul_s	$6, $f2, $f6
	.loc	8 136 23	#@in 132
	sub_s	$2, $2, $f7
	.loc	8 136 12	#@in 133
	mul_s	$12, $f4, $12
	.loc	8 136 23	#@in 133
	sub_s	$8, $8, $f9
	.loc	8 136 12	#@in 132
	sub_s	$2, $6, $2
	.loc	8 136 12	#@in 133
	sub_s	$8, $12, $8
	.loc	8 145 13	#@in 131
	sub_s	$8, $2, $8
.trax_main.262:
	.loc	8 195 52	#@in 130
	sub_s	$f2, $f1, $1
.trax_main.262.d:
	.loc	8 195 16	#@in 130
	sub_s	$11, $7, $11
	.loc	8 198 21	#@in 130
	mul_s	$12, $27, $f2
	.loc	8 195 34	#@in 130
	sub_s	$14, $5, $14
	.loc	8 198 43	#@in 130
	mul_s	$25, $25, $f2
	.loc	8 198 16	#@in 130
	sub_s	$11, $11, $12
	.loc	8 198 38	#@in 130
	sub_s	$2, $14, $25
	.loc	8 143 15	#@in 134
	mul_s	$14, $11, $24
	.loc	8 143 23	#@in 134
	mul_s	$f17, $2, $15
	.loc	8 143 15	#@in 134
	sub_s	$f4, $14, $f17
	.loc	8 144 23	#@in 134
	c_eq_s	$f4, $zero
	bc1f	.trax_main.265
	nop
.trax_main.264:
	.loc	8 133 16	#@in 135
	mul_s	$12, $18, $11
	mul_s	$27, $18, $24
	.loc	8 133 16	#@in 136
	mul_s	$1, $18, $2
	mul_s	$5, $18, $15
	.loc	8 134 22	#@in 135
	sub_s	$25, $12, $11
	sub_s	$6, $27, $24
	.loc	8 134 22	#@in 136
	sub_s	$7, $1, $2
	sub_s	$f1, $5, $15
	.loc	8 134 16	#@in 135
	sub_s	$25, $12, $25
	sub_s	$12, $27, $6
	.loc	8 134 16	#@in 136
	sub_s	$27, $1, $7
	sub_s	$6, $5, $f1
	.loc	8 135 16	#@in 135
	sub_s	$1, $11, $25
	.loc	8 136 29	#@in 135
	mul_s	$f1, $25, $12
	.loc	8 135 16	#@in 136
	sub_s	$5, $2, $27
	.loc	8 136 29	#@in 136
	mul_s	$7, $27, $6
	sub_s	$24, $24, $12
	.loc	8 136 25	#@in 135
	sub_s	$14, $14, $f1
	.loc	8 136 40	#@in 135
	mul_s	$f1, $1, $12
	sub_s	$12, $15, $6
	.loc	8 136 25	#@in 136
	sub_s	$7, $f17, $7
	.loc	8 136 40	#@in 136
	mul_s	$6, $5, $6
	.loc	8 136 24	#@in 135
	sub_s	$15, $14, $f1
	.loc	8 136 51	#@in 135
	mul_s	$25, $25, $24
	.loc	8 136 24	#@in 136
	sub_s	$14, $7, $6
	.loc	8 136 51	#@in 136
	mul_s	$6, $27, $12
	.loc	8 136 12	#@in 135
	mul_s	$27, $1, $24
	.loc	8 136 23	#@in 135
	sub_s	$1, $15, $25
	.loc	8 136 12	#@in 136
	mul_s	$12, $5, $12
	.loc	8 136 23	#@in 136
	sub_s	$14, $14, $6
	.loc	8 136 12	#@in 135
	sub_s	$15, $27, $1
	.loc	8 136 12	#@in 136
	sub_s	$12, $12, $14
	.loc	8 145 13	#@in 134
	sub_s	$f4, $15, $12
.trax_main.265:
	.loc	8 143 15	#@in 137
	mul_s	$15, $f11, $2
	.loc	8 143 23	#@in 137
	mul_s	$f15, $26, $11
	.loc	8 143 15	#@in 137
	sub_s	$14, $15, $f15
	.loc	8 144 23	#@in 137
	c_eq_s	$14, $zero
	bc1f	.trax_main.268.d
	.loc	8 204 14	#@in 130
	c_olt_s	$8, $zero
.trax_main.267:
	mul_s	$12, $18, $f11
	mul_s	$24, $18, $2
	mul_s	$25, $18, $26
	mul_s	$27, $18, $11
	sub_s	$14, $12, $f11
	sub_s	$1, $24, $2
	sub_s	$5, $25, $26
	sub_s	$6, $27, $11
	sub_s	$14, $12, $14
	sub_s	$12, $24, $1
	sub_s	$24, $25, $5
	sub_s	$1, $27, $6
	sub_s	$25, $f11, $14
	.loc	8 136 29	#@in 138
	mul_s	$6, $14, $12
	sub_s	$26, $26, $24
	.loc	8 136 29	#@in 139
	mul_s	$5, $24, $1
	sub_s	$27, $2, $12
	.loc	8 136 25	#@in 138
	sub_s	$15, $15, $6
	.loc	8 136 40	#@in 138
	mul_s	$2, $25, $12
	sub_s	$11, $11, $1
	.loc	8 136 25	#@in 139
	sub_s	$12, $f15, $5
	.loc	8 136 40	#@in 139
	mul_s	$5, $26, $1
	.loc	8 136 24	#@in 138
	sub_s	$15, $15, $2
	.loc	8 136 51	#@in 138
	mul_s	$1, $14, $27
	.loc	8 136 24	#@in 139
	sub_s	$12, $12, $5
	.loc	8 136 51	#@in 139
	mul_s	$14, $24, $11
	.loc	8 136 12	#@in 138
	mul_s	$25, $25, $27
	.loc	8 136 23	#@in 138
	sub_s	$27, $15, $1
	.loc	8 136 12	#@in 139
	mul_s	$11, $26, $11
	.loc	8 136 23	#@in 139
	sub_s	$12, $12, $14
	.loc	8 136 12	#@in 138
	sub_s	$14, $25, $27
	.loc	8 136 12	#@in 139
	sub_s	$11, $11, $12
	.loc	8 145 13	#@in 137
	sub_s	$14, $14, $11
.trax_main.268:
	.loc	8 204 14	#@in 130
	c_olt_s	$8, $zero
.trax_main.268.d:
	bc1t	.trax_main.275.d
	.loc	8 204 52	#@in 130
	c_olt_s	$zero, $8
.trax_main.270:
	.loc	8 204 26	#@in 130
	c_olt_s	$f4, $zero
	bc1t	.trax_main.275.d
	.loc	8 204 52	#@in 130
	c_olt_s	$zero, $8
.trax_main.272:
	.loc	8 204 38	#@in 130
	c_olt_s	$14, $zero
	bc1f	.trax_main.282.d
	.loc	8 206 17	#@in 130
	add_s	$25, $8, $f4
.trax_main.275:
	.loc	8 204 52	#@in 130
	c_olt_s	$zero, $8
.trax_main.275.d:
	bc1f	.trax_main.277
	lw	$f11, 128($sp)
.trax_main.276:
	move	$f12, $f0
	lw	$f13, 128($sp)
	j	.trax_main.295
	lw	$f16, 128($sp)
.trax_main.277:
	.loc	8 204 64	#@in 130
	c_olt_s	$zero, $f4
	bc1f	.trax_main.279
	lw	$f11, 128($sp)
.trax_main.278:
	move	$f12, $f0
	lw	$f13, 128($sp)
	j	.trax_main.295
	lw	$f16, 128($sp)
.trax_main.279:
	.loc	8 204 76	#@in 130
	c_olt_s	$zero, $14
	bc1f	.trax_main.282
	lw	$f11, 128($sp)
.trax_main.280:
	move	$f12, $f0
	lw	$f13, 128($sp)
	j	.trax_main.295
	lw	$f16, 128($sp)
.trax_main.282:
	.loc	8 206 17	#@in 130
	add_s	$25, $8, $f4
.trax_main.282.d:
	add_s	$11, $25, $14
	.loc	8 207 11	#@in 130
	and_m	$26, $11, $f10
	.loc	8 207 24	#@in 130
	c_olt_s	$zero, $26
	bc1t	.trax_main.284.d
	FPINV	$24, $f16
.trax_main.283:
	lw	$f11, 128($sp)
	move	$f12, $f0
	lw	$f13, 128($sp)
	j	.trax_main.295
	lw	$f16, 128($sp)
.trax_main.284:
	FPINV	$24, $f16
.trax_main.284.d:
	mul_s	$2, $24, $f2
	mul_s	$5, $24, $f8
	mul_s	$1, $8, $2
	mul_s	$5, $f4, $5
	mul_s	$2, $24, $f3
	add_s	$27, $1, $5
	mul_s	$2, $14, $2
	.loc	8 211 16	#@in 130
	c_olt_s	$11, $zero
	bc1f	.trax_main.287
	add_s	$15, $27, $2
.trax_main.285:
	.loc	8 211 29	#@in 130
	neg_s	$15, $15
.trax_main.287:
	.loc	8 212 16	#@in 130
	c_olt_s	$11, $zero
	bc1f	.trax_main.290
	move	$26, $11
.trax_main.289:
	.loc	8 212 29	#@in 130
	neg_s	$26, $11
.trax_main.290:
	mul_s	$7, $zero, $26
	.loc	8 213 16	#@in 130
	c_olt_s	$7, $15
	bc1t	.trax_main.292.d
	mul_s	$f1, $f0, $26
.trax_main.291:
	lw	$f11, 128($sp)
	move	$f12, $f0
	lw	$f13, 128($sp)
	j	.trax_main.295
	lw	$f16, 128($sp)
.trax_main.292:
	mul_s	$f1, $f0, $26
.trax_main.292.d:
	.loc	8 213 35	#@in 130
	c_ole_s	$15, $f1
	bc1t	.trax_main.294.d
	FPINV	$5, $f16
.trax_main.293:
	lw	$f11, 128($sp)
	move	$f12, $f0
	lw	$f13, 128($sp)
	j	.trax_main.295
	lw	$f16, 128($sp)
.trax_main.294:
	FPINV	$5, $f16
.trax_main.294.d:
	FPINV	$26, $11
	mul_s	$f6, $5, $f2
	mul_s	$f7, $5, $f8
	mul_s	$f2, $8, $f6
	mul_s	$f6, $f4, $f7
	mul_s	$f3, $5, $f3
	add_s	$f1, $f2, $f6
	mul_s	$f2, $14, $f3
	.loc	8 232 12	#@in 130
	mul_s	$f11, $8, $26
	add_s	$f1, $f1, $f2
	.loc	8 233 12	#@in 130
	mul_s	$f13, $f4, $26
	.loc	8 216 15	#@in 130
	mul_s	$f12, $f1, $26
	.loc	8 234 12	#@in 130
	mul_s	$f16, $14, $26
.trax_main.295:
	.loc	3 53 57	#@in 141
	LOAD	$f1, $f22, 0
	.loc	3 53 73	#@in 141
	LOAD	$27, $f22, 1
	.loc	3 53 57	#@in 142
	LOAD	$f3, $f22, 3
	.loc	3 53 73	#@in 142
	LOAD	$1, $f22, 4
	.loc	3 53 89	#@in 141
	LOAD	$25, $f22, 2
	.loc	3 53 89	#@in 142
	LOAD	$26, $f22, 5
	.loc	3 53 57	#@in 143
	LOAD	$f2, $f22, 6
	.loc	3 53 73	#@in 143
	LOAD	$2, $f22, 7
	.loc	3 53 89	#@in 143
	LOAD	$24, $f22, 8
	.loc	3 25 72	#@in 144
	mul_s	$8, $f1, $f11
	.loc	3 25 72	#@in 145
	mul_s	$14, $f3, $f13
	.loc	3 25 81	#@in 144
	mul_s	$f15, $27, $f11
	.loc	3 25 81	#@in 145
	mul_s	$f17, $1, $f13
	.loc	5 81 31	#@in 118
	and_m	$f12, $8, $f10
	.loc	5 81 45	#@in 118
	and_m	$f14, $14, $f10
	.loc	3 25 72	#@in 146
	mul_s	$15, $f2, $f16
	.loc	5 82 31	#@in 118
	and_m	$f4, $f15, $f10
	.loc	5 82 45	#@in 118
	and_m	$f6, $f17, $f10
	.loc	3 25 81	#@in 146
	mul_s	$11, $2, $f16
	.loc	3 25 90	#@in 144
	mul_s	$5, $25, $f11
	.loc	3 25 90	#@in 145
	mul_s	$6, $26, $f13
	.loc	5 81 31	#@in 118
	add_s	$f18, $f12, $f14
	.loc	5 82 31	#@in 118
	add_s	$f7, $f4, $f6
	.loc	5 81 59	#@in 118
	and_m	$f19, $15, $f10
	.loc	5 82 59	#@in 118
	and_m	$f11, $11, $f10
	.loc	5 83 31	#@in 118
	and_m	$f3, $5, $f10
	.loc	5 83 45	#@in 118
	and_m	$f4, $6, $f10
	.loc	3 25 90	#@in 146
	mul_s	$f2, $24, $f16
	.loc	5 81 31	#@in 118
	add_s	$12, $f18, $f19
	.loc	5 82 31	#@in 118
	add_s	$f13, $f7, $f11
	.loc	5 83 31	#@in 118
	add_s	$f4, $f3, $f4
	.loc	5 83 59	#@in 118
	and_m	$f6, $f2, $f10
	lw	$24, 176($sp)
	mul_s	$12, $24, $12
	mul_s	$f16, $24, $f13
	.loc	5 83 31	#@in 118
	add_s	$f7, $f4, $f6
	lw	$f9, 20($sp)
	.loc	5 84 15	#@in 118
	and_m	$23, $f9, $f10
	lw	$f26, 24($sp)
	sw	$23, 132($sp)
	.loc	5 84 33	#@in 118
	and_m	$25, $f26, $f10
	.loc	5 84 15	#@in 118
	mul_s	$f18, $23, $12
	.loc	5 84 33	#@in 118
	mul_s	$12, $25, $f16
	sw	$25, 180($sp)
	mul_s	$f11, $24, $f7
	lw	$f25, 28($sp)
	.loc	5 84 51	#@in 118
	and_m	$f8, $f25, $f10
	sw	$f8, 172($sp)
	.loc	5 84 15	#@in 118
	add_s	$f12, $f18, $12
	.loc	5 84 51	#@in 118
	mul_s	$f13, $f8, $f11
	add_s	$f9, $8, $14
	.loc	5 84 15	#@in 118
	add_s	$8, $f12, $f13
	add_s	$f12, $f9, $15
	lw	$f9, 20($sp)
	.loc	5 85 33	#@in 118
	mul_s	$f11, $8, $f9
	.loc	5 60 12	#@in 147
	c_olt_s	$zero, $f11
	bc1f	.trax_main.301
	add_s	$2, $f12, $f11
.trax_main.296:
	.loc	5 44 15	#@in 148
	and_m	$f1, $2, $f10
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 148
	c_olt_s	$f1, $16
	bc1f	.trax_main.298
	lw	$f9, 148($sp)
.trax_main.297:
	sw	$16, 168($sp)
	add_s	$2, $2, $f9
	.loc	5 46 16	#@in 148
	j	.trax_main.309
	lw	$f7, 156($sp)
.trax_main.298:
	lw	$f14, 164($sp)
	.loc	5 47 13	#@in 148
	c_olt_s	$f1, $f14
	bc1f	.trax_main.300
	sw	$16, 168($sp)
.trax_main.299:
	lw	$f12, 160($sp)
	sw	$f14, 164($sp)
	mul_s	$f1, $2, $f12
	.loc	5 49 21	#@in 148
	and_m	$f4, $f1, $f10
	lw	$f7, 156($sp)
	mul_s	$f4, $f4, $f7
	.loc	5 49 17	#@in 148
	add_s	$f3, $f1, $f4
	lw	$20, 152($sp)
	.loc	5 49 16	#@in 148
	j	.trax_main.309
	mul_s	$2, $f3, $20
.trax_main.300:
	lw	$f7, 156($sp)
	sw	$f14, 164($sp)
	mul_s	$f11, $f1, $f7
	.loc	5 51 12	#@in 148
	j	.trax_main.309
	add_s	$2, $2, $f11
.trax_main.301:
	.loc	5 60 45	#@in 147
	c_olt_s	$f11, $zero
	bc1f	.trax_main.309
	lw	$f7, 156($sp)
.trax_main.302:
	.loc	5 54 70	#@in 149
	neg_s	$f19, $2
	.loc	5 44 15	#@in 150
	and_m	$12, $f19, $f10
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 150
	c_olt_s	$12, $16
	bc1f	.trax_main.304
	lw	$f9, 148($sp)
.trax_main.303:
	.loc	5 46 16	#@in 150
	j	.trax_main.307
	add_s	$12, $f19, $f9
.trax_main.304:
	lw	$f14, 164($sp)
	.loc	5 47 13	#@in 150
	c_olt_s	$12, $f14
	bc1f	.trax_main.306
	lw	$f12, 160($sp)
.trax_main.305:
	mul_s	$12, $f19, $f12
	.loc	5 49 21	#@in 150
	and_m	$14, $12, $f10
	mul_s	$14, $14, $f7
	.loc	5 49 17	#@in 150
	add_s	$12, $12, $14
	lw	$20, 152($sp)
	.loc	5 49 16	#@in 150
	j	.trax_main.307
	mul_s	$12, $12, $20
.trax_main.306:
	mul_s	$12, $12, $f7
	.loc	5 51 12	#@in 150
	add_s	$12, $f19, $12
.trax_main.307:
	.loc	5 54 55	#@in 149
	neg_s	$2, $12
.trax_main.309:
	add_s	$14, $f15, $f17
	lw	$f26, 24($sp)
	.loc	5 85 61	#@in 118
	mul_s	$12, $8, $f26
	add_s	$11, $14, $11
	.loc	5 60 12	#@in 151
	c_olt_s	$zero, $12
	bc1f	.trax_main.315
	add_s	$14, $11, $12
.trax_main.310:
	.loc	5 44 15	#@in 152
	and_m	$f12, $14, $f10
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 152
	c_olt_s	$f12, $16
	bc1f	.trax_main.312
	lw	$f9, 148($sp)
.trax_main.311:
	.loc	5 46 16	#@in 152
	j	.trax_main.323
	add_s	$14, $14, $f9
.trax_main.312:
	lw	$f14, 164($sp)
	.loc	5 47 13	#@in 152
	c_olt_s	$f12, $f14
	bc1f	.trax_main.314
	lw	$20, 152($sp)
.trax_main.313:
	lw	$f12, 160($sp)
	mul_s	$f12, $14, $f12
	.loc	5 49 21	#@in 152
	and_m	$f15, $f12, $f10
	mul_s	$f15, $f15, $f7
	.loc	5 49 17	#@in 152
	add_s	$f14, $f12, $f15
	.loc	5 49 16	#@in 152
	j	.trax_main.323
	mul_s	$14, $f14, $20
.trax_main.314:
	mul_s	$11, $f12, $f7
	.loc	5 51 12	#@in 152
	j	.trax_main.323
	add_s	$14, $14, $11
.trax_main.315:
	.loc	5 60 45	#@in 151
	c_olt_s	$12, $zero
	bc1f	.trax_main.323
	.loc	5 54 70	#@in 153
	neg_s	$11, $14
.trax_main.316:
	.loc	5 44 15	#@in 154
	and_m	$12, $11, $f10
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 154
	c_olt_s	$12, $16
	bc1f	.trax_main.318
	lw	$f9, 148($sp)
.trax_main.317:
	.loc	5 46 16	#@in 154
	j	.trax_main.321
	add_s	$f1, $11, $f9
.trax_main.318:
	lw	$f14, 164($sp)
	.loc	5 47 13	#@in 154
	c_olt_s	$12, $f14
	bc1f	.trax_main.320
	lw	$f12, 160($sp)
.trax_main.319:
	mul_s	$11, $11, $f12
	.loc	5 49 21	#@in 154
	and_m	$12, $11, $f10
	mul_s	$12, $12, $f7
	.loc	5 49 17	#@in 154
	add_s	$11, $11, $12
	lw	$20, 152($sp)
	.loc	5 49 16	#@in 154
	j	.trax_main.321
	mul_s	$f1, $11, $20
.trax_main.320:
	mul_s	$14, $12, $f7
	.loc	5 51 12	#@in 154
	add_s	$f1, $11, $14
.trax_main.321:
	.loc	5 54 55	#@in 153
	neg_s	$14, $f1
.trax_main.323:
	add_s	$11, $5, $6
	lw	$f25, 28($sp)
	.loc	5 85 89	#@in 118
	mul_s	$8, $8, $f25
	add_s	$11, $11, $f2
	.loc	5 60 12	#@in 155
	c_olt_s	$zero, $8
	bc1f	.trax_main.329
	add_s	$6, $11, $8
.trax_main.324:
	.loc	5 44 15	#@in 156
	and_m	$8, $6, $f10
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 156
	c_olt_s	$8, $16
	bc1f	.trax_main.326
	lw	$f9, 148($sp)
.trax_main.325:
	add_s	$6, $6, $f9
	.loc	5 46 16	#@in 156
	j	.trax_main.337
	lw	$f3, 228($sp)
.trax_main.326:
	lw	$f14, 164($sp)
	.loc	5 47 13	#@in 156
	c_olt_s	$8, $f14
	bc1f	.trax_main.328
	lw	$f12, 160($sp)
.trax_main.327:
	mul_s	$8, $6, $f12
	.loc	5 49 21	#@in 156
	and_m	$11, $8, $f10
	mul_s	$11, $11, $f7
	.loc	5 49 17	#@in 156
	add_s	$8, $8, $11
	lw	$20, 152($sp)
	mul_s	$6, $8, $20
	.loc	5 49 16	#@in 156
	j	.trax_main.337
	lw	$f3, 228($sp)
.trax_main.328:
	mul_s	$8, $8, $f7
	.loc	5 51 12	#@in 156
	add_s	$6, $6, $8
	j	.trax_main.337
	lw	$f3, 228($sp)
.trax_main.329:
	.loc	5 60 45	#@in 155
	c_olt_s	$8, $zero
	bc1f	.trax_main.336
	.loc	5 54 70	#@in 157
	neg_s	$8, $6
.trax_main.330:
	.loc	5 44 15	#@in 158
	and_m	$15, $8, $f10
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 158
	c_olt_s	$15, $16
	bc1f	.trax_main.332
	lw	$f9, 148($sp)
.trax_main.331:
	.loc	5 46 16	#@in 158
	j	.trax_main.335
	add_s	$8, $8, $f9
.trax_main.332:
	lw	$f14, 164($sp)
	.loc	5 47 13	#@in 158
	c_olt_s	$15, $f14
	bc1f	.trax_main.334
	lw	$f12, 160($sp)
.trax_main.333:
	mul_s	$15, $8, $f12
	.loc	5 49 21	#@in 158
	and_m	$24, $15, $f10
	mul_s	$24, $24, $f7
	.loc	5 49 17	#@in 158
	add_s	$15, $15, $24
	lw	$20, 152($sp)
	.loc	5 49 16	#@in 158
	j	.trax_main.335
	mul_s	$8, $15, $20
.trax_main.334:
	mul_s	$5, $15, $f7
	.loc	5 51 12	#@in 158
	add_s	$8, $8, $5
.trax_main.335:
	.loc	5 54 55	#@in 157
	neg_s	$6, $8
	.loc	5 60 45	#@in 155
	j	.trax_main.337
	lw	$f3, 228($sp)
.trax_main.336:
	lw	$f3, 228($sp)
.trax_main.337:
	.loc	3 53 57	#@in 160
	LOAD	$8, $f3, 0
	sw	$f3, 228($sp)
	.loc	3 53 73	#@in 160
	LOAD	$11, $f3, 1
	.loc	3 53 89	#@in 160
	LOAD	$12, $f3, 2
	.loc	3 23 76	#@in 162
	sub_s	$8, $8, $2
	.loc	3 23 87	#@in 162
	sub_s	$11, $11, $14
	.loc	3 27 67	#@in 164
	mul_s	$24, $8, $8
	.loc	3 27 79	#@in 164
	mul_s	$25, $11, $11
	.loc	3 23 98	#@in 162
	sub_s	$15, $12, $6
	.loc	3 27 67	#@in 164
	add_s	$12, $24, $25
	.loc	3 27 91	#@in 164
	mul_s	$24, $15, $15
	.loc	3 27 67	#@in 164
	add_s	$24, $12, $24
	FPINVSQRT	$12, $24
	.loc	11 58 12	#@in 165
	FPSQRT	$f21, $24
	.loc	3 25 72	#@in 166
	mul_s	$f6, $8, $12
	.loc	3 25 81	#@in 166
	mul_s	$f4, $11, $12
	lw	$f9, 20($sp)
	.loc	3 27 67	#@in 167
	mul_s	$24, $f9, $f6
	lw	$f26, 24($sp)
	.loc	3 27 79	#@in 167
	mul_s	$25, $f26, $f4
	.loc	3 25 90	#@in 166
	mul_s	$f3, $15, $12
	.loc	3 27 67	#@in 167
	add_s	$11, $24, $25
	lw	$f25, 28($sp)
	.loc	3 27 91	#@in 167
	mul_s	$15, $f25, $f3
	.loc	3 27 67	#@in 167
	add_s	$8, $11, $15
	move	$f8, $8
	.loc	7 85 16	#@in 9
	c_ole_s	$f8, $zero
	bc1f	.trax_main.339
	lw	$f1, 192($sp)
.trax_main.338:
	lw	$f4, 188($sp)
	j	.trax_main.444
	lw	$f11, 128($sp)
.trax_main.339:
	.loc	8 94 16	#@in 168
	and_m	$11, $f6, $f10
	.loc	8 94 37	#@in 168
	and_m	$15, $f4, $f10
	.loc	8 95 12	#@in 169
	c_ole_s	$15, $11
	bc1f	.trax_main.344
	sw	$f8, 32($sp)
.trax_main.341:
	.loc	8 94 58	#@in 168
	and_m	$27, $f3, $f10
	.loc	8 95 12	#@in 169
	c_ole_s	$27, $11
	bc1f	.trax_main.344
	lw	$8, 184($sp)
.trax_main.342:
	j	.trax_main.345
	lw	$f2, 128($sp)
.trax_main.344:
	and_m	$5, $f3, $f10
	c_ole_s	$5, $15
	lw	$8, 184($sp)
	lw	$f9, 148($sp)
	move	$f2, $8
	movt	$f2, $f9, $fcc0
.trax_main.345:
	lw	$8, 184($sp)
	.loc	8 96 12	#@in 169
	bne	$f2, $8, .trax_main.347.d
	addiu	$25, $f2, 1
.trax_main.346:
	lw	$8, 184($sp)
	j	.trax_main.348
	lw	$25, 128($sp)
.trax_main.347:
	addiu	$25, $f2, 1
.trax_main.347.d:
	lw	$8, 184($sp)
.trax_main.348:
	lw	$8, 184($sp)
	.loc	8 97 12	#@in 169
	beq	$25, $8, .trax_main.351
	lw	$f29, 128($sp)
.trax_main.350:
	addiu	$f29, $25, 1
.trax_main.351:
	.loc	8 89 59	#@in 170
	beqz	$f2, .trax_main.354
	move	$8, $f6
.trax_main.353:
	xori	$f8, $f2, 1
	move	$8, $f3
	movz	$8, $f4, $f8
.trax_main.354:
	c_olt_s	$8, $zero
	move	$5, $25
	movt	$5, $f29, $fcc0
	.loc	8 89 59	#@in 171
	beqz	$5, .trax_main.357
	move	$24, $f6
.trax_main.356:
	xori	$f11, $5, 1
	move	$24, $f3
	movz	$24, $f4, $f11
.trax_main.357:
	c_olt_s	$8, $zero
	movt	$f29, $25, $fcc0
	.loc	8 89 59	#@in 172
	beqz	$f29, .trax_main.360
	move	$f1, $f6
.trax_main.359:
	xori	$f15, $f29, 1
	move	$f1, $f3
	movz	$f1, $f4, $f15
.trax_main.360:
	.loc	8 89 59	#@in 173
	beqz	$5, .trax_main.363
	move	$7, $2
.trax_main.362:
	xori	$f18, $5, 1
	move	$7, $6
	movz	$7, $14, $f18
.trax_main.363:
	.loc	8 89 59	#@in 174
	beqz	$f29, .trax_main.366
	move	$f20, $2
.trax_main.365:
	xori	$12, $f29, 1
	move	$f20, $6
	movz	$f20, $14, $12
.trax_main.366:
	.loc	8 89 59	#@in 175
	beqz	$f2, .trax_main.369
	move	$f17, $2
.trax_main.368:
	xori	$12, $f2, 1
	move	$f17, $6
	movz	$f17, $14, $12
.trax_main.369:
	.loc	10 31 16	#@in 177
	sub_s	$12, $2, $2
	.loc	10 31 38	#@in 177
	sub_s	$26, $14, $14
	.loc	10 31 60	#@in 177
	sub_s	$25, $6, $6
	add_s	$26, $12, $26
	.loc	10 31 82	#@in 177
	sub_s	$12, $f6, $f6
	add_s	$26, $26, $25
	.loc	10 31 104	#@in 177
	sub_s	$25, $f4, $f4
	add_s	$12, $26, $12
	.loc	10 31 126	#@in 177
	sub_s	$26, $f3, $f3
	add_s	$12, $12, $25
	add_s	$12, $12, $26
	.loc	10 32 12	#@in 177
	c_eq_s	$12, $zero
	bc1t	.trax_main.371.d
	.loc	10 32 25	#@in 177
	add_s	$11, $11, $15
.trax_main.370:
	.loc	10 32 12	#@in 177
	j	.trax_main.372
	lw	$11, 128($sp)
.trax_main.371:
	.loc	10 32 25	#@in 177
	add_s	$11, $11, $15
.trax_main.371.d:
	and_m	$12, $f3, $f10
	add_s	$11, $11, $12
	c_olt_s	$zero, $11
	lw	$f9, 148($sp)
	move	$11, $f9
	movf	$11, $zero, $fcc0
.trax_main.372:
	.loc	10 44 12	#@in 176
	beqz	$11, .trax_main.375
	lw	$11, 128($sp)
.trax_main.374:
	c_ole_s	$zero, $f21
	lw	$f9, 148($sp)
	move	$11, $f9
	movf	$11, $zero, $fcc0
.trax_main.375:
	.loc	6 84 10	#@in 11
	bnez	$11, .trax_main.377
	lw	$f11, 32($sp)
.trax_main.376:
	lw	$8, 128($sp)
	j	.trax_main.443
	lw	$f24, 128($sp)
.trax_main.377:
	FPINV	$15, $f6
	FPINV	$27, $f4
	FPINV	$f15, $f3
	c_olt_s	$15, $zero
	lw	$f11, 88($sp)
	lw	$f24, 128($sp)
	move	$1, $f24
	movt	$1, $f11, $fcc0
	c_olt_s	$27, $zero
	move	$f16, $f24
	movt	$f16, $f11, $fcc0
	subu	$fp, $f11, $1
	c_olt_s	$f15, $zero
	.loc	10 71 59	#@in 179
	addu	$11, $4, $fp
	lw	$f11, 224($sp)
	sw	$fp, 204($sp)
	subu	$17, $f11, $f16
	lw	$f11, 88($sp)
	move	$f3, $f24
	movt	$f3, $f11, $fcc0
	LOAD	$f18, $11, 0
	.loc	10 72 63	#@in 179
	addu	$11, $4, $17
	lw	$f19, 220($sp)
	sw	$17, 200($sp)
	subu	$f11, $f19, $f3
	sw	$f11, 196($sp)
	.loc	10 71 17	#@in 179
	addu	$12, $4, $1
	.loc	10 72 63	#@in 179
	LOAD	$11, $11, 0
	lw	$f12, 196($sp)
	.loc	10 73 63	#@in 179
	addu	$25, $4, $f12
	.loc	10 71 17	#@in 179
	LOAD	$26, $12, 0
	addu	$12, $4, $f16
	.loc	10 73 63	#@in 179
	LOAD	$f4, $25, 0
	.loc	10 72 17	#@in 179
	LOAD	$25, $12, 1
	addu	$12, $4, $f3
	.loc	10 73 17	#@in 179
	LOAD	$12, $12, 2
	.loc	10 71 59	#@in 179
	sub_s	$f8, $f18, $2
	.loc	10 72 63	#@in 179
	sub_s	$f6, $11, $14
	.loc	10 71 17	#@in 179
	sub_s	$11, $26, $2
	.loc	10 73 63	#@in 179
	sub_s	$f4, $f4, $6
	.loc	10 71 58	#@in 179
	mul_s	$f8, $f8, $15
	.loc	10 72 17	#@in 179
	sub_s	$26, $25, $14
	.loc	10 72 62	#@in 179
	mul_s	$f6, $f6, $27
	.loc	10 73 17	#@in 179
	sub_s	$25, $12, $6
	.loc	10 71 16	#@in 179
	mul_s	$12, $11, $15
	.loc	10 73 62	#@in 179
	mul_s	$11, $f4, $f15
	mul_s	$f4, $f8, $19
	.loc	10 72 16	#@in 179
	mul_s	$26, $26, $27
	mul_s	$f6, $f6, $19
	.loc	10 73 16	#@in 179
	mul_s	$25, $25, $f15
	FPMAX	$f8, $12, $zero
	mul_s	$11, $11, $19
	.loc	10 76 28	#@in 179
	FPMIN	$12, $f4, $f21
	.loc	10 75 20	#@in 179
	FPMAX	$26, $26, $f8
	.loc	10 76 20	#@in 179
	FPMIN	$f4, $f6, $12
	.loc	10 75 12	#@in 179
	FPMAX	$12, $25, $26
	.loc	10 76 12	#@in 179
	FPMIN	$11, $11, $f4
	.loc	10 87 12	#@in 178
	c_ole_s	$12, $11
	bc1t	.trax_main.379.d
	.loc	4 10 17	#@in 11
	c_ole_s	$f0, $12
.trax_main.378:
	lw	$8, 128($sp)
	lw	$f11, 32($sp)
	.loc	10 87 12	#@in 178
	j	.trax_main.443
	lw	$f24, 128($sp)
.trax_main.379:
	.loc	4 10 17	#@in 11
	c_ole_s	$f0, $12
.trax_main.379.d:
	bc1f	.trax_main.381
	lw	$f11, 32($sp)
.trax_main.380:
	lw	$8, 128($sp)
	j	.trax_main.443
	lw	$f24, 128($sp)
.trax_main.381:
	.loc	11 48 12	#@in 180
	div_s	$f27, $24, $8
	.loc	11 48 12	#@in 181
	div_s	$26, $f1, $8
	FPINV	$f18, $8
	.loc	6 80 26	#@in 11
	addiu	$f8, $sp, 1356
	lw	$25, 128($sp)
	lw	$23, 128($sp)
.trax_main.382:
	sll	$24, $23, 3
.trax_main.382.d:
	.loc	6 87 20	#@in 11
	addu	$24, $4, $24
	.loc	6 88 21	#@in 11
	LOAD	$11, $24, 6
	.loc	6 90 21	#@in 11
	bgez	$11, .trax_main.392
	.loc	6 89 21	#@in 11
	LOAD	$23, $24, 7
.trax_main.383:
	sll	$f1, $23, 3
	.loc	6 91 41	#@in 11
	addu	$f1, $4, $f1
	lw	$fp, 204($sp)
	.loc	10 71 59	#@in 183
	addu	$f6, $f1, $fp
	LOAD	$8, $f6, 0
	lw	$17, 200($sp)
	.loc	10 72 63	#@in 183
	addu	$f4, $f1, $17
	.loc	10 71 17	#@in 183
	addu	$11, $f1, $1
	.loc	10 72 63	#@in 183
	LOAD	$f11, $f4, 0
	lw	$f9, 196($sp)
	.loc	10 73 63	#@in 183
	addu	$16, $f1, $f9
	.loc	10 71 17	#@in 183
	LOAD	$f9, $11, 0
	addu	$12, $f1, $f16
	.loc	10 73 63	#@in 183
	LOAD	$f14, $16, 0
	.loc	10 71 59	#@in 185
	LOAD	$f13, $f6, 8
	.loc	10 72 17	#@in 183
	LOAD	$f6, $12, 1
	addu	$f19, $f1, $f3
	.loc	10 72 63	#@in 185
	LOAD	$f12, $f4, 8
	.loc	10 73 17	#@in 183
	LOAD	$f4, $f19, 2
	.loc	10 71 17	#@in 185
	LOAD	$24, $11, 8
	.loc	10 73 63	#@in 185
	LOAD	$f1, $16, 8
	.loc	10 71 59	#@in 183
	sub_s	$20, $8, $2
	.loc	10 72 17	#@in 185
	LOAD	$11, $12, 9
	.loc	10 72 63	#@in 183
	sub_s	$16, $f11, $14
	.loc	10 73 17	#@in 185
	LOAD	$8, $f19, 10
	.loc	10 71 17	#@in 183
	sub_s	$f11, $f9, $2
	.loc	10 73 63	#@in 183
	sub_s	$f19, $f14, $6
	.loc	10 71 58	#@in 183
	mul_s	$f23, $20, $15
	sub_s	$f9, $f13, $2
	.loc	10 72 17	#@in 183
	sub_s	$12, $f6, $14
	.loc	10 72 62	#@in 183
	mul_s	$20, $16, $27
	sub_s	$f14, $f12, $14
	.loc	10 73 17	#@in 183
	sub_s	$f13, $f4, $6
	.loc	10 71 16	#@in 183
	mul_s	$f11, $f11, $15
	.loc	10 73 62	#@in 183
	mul_s	$16, $f19, $f15
	mul_s	$f23, $f23, $19
	sub_s	$24, $24, $2
	sub_s	$f6, $f1, $6
	mul_s	$f9, $f9, $15
	.loc	10 72 16	#@in 183
	mul_s	$f12, $12, $27
	mul_s	$f1, $20, $19
	sub_s	$f4, $11, $14
	mul_s	$11, $f14, $27
	.loc	10 73 16	#@in 183
	mul_s	$f14, $f13, $f15
	FPMAX	$f19, $f11, $zero
	mul_s	$f11, $16, $19
	.loc	10 76 28	#@in 183
	FPMIN	$16, $f23, $f21
	sub_s	$f13, $8, $6
	mul_s	$12, $24, $15
	mul_s	$24, $f6, $f15
	mul_s	$f6, $f9, $19
	.loc	10 75 20	#@in 183
	FPMAX	$8, $f12, $f19
	.loc	10 76 20	#@in 183
	FPMIN	$f12, $f1, $16
	mul_s	$f1, $f4, $27
	mul_s	$11, $11, $19
	.loc	10 75 12	#@in 183
	FPMAX	$8, $f14, $8
	.loc	10 76 12	#@in 183
	FPMIN	$f12, $f11, $f12
	mul_s	$f4, $f13, $f15
	FPMAX	$f9, $12, $zero
	mul_s	$12, $24, $19
	FPMIN	$24, $f6, $f21
	c_ole_s	$8, $f12
	FPMAX	$f9, $f1, $f9
	FPMIN	$24, $11, $24
	movf	$8, $f0, $fcc0
	FPMAX	$f1, $f4, $f9
	FPMIN	$f4, $12, $24
	c_ole_s	$f1, $f4
	movf	$f1, $f0, $fcc0
	.loc	6 93 17	#@in 11
	c_olt_s	$8, $f0
	bc1f	.trax_main.387
	.loc	6 93 23	#@in 11
	c_olt_s	$f1, $f0
.trax_main.384:
	bc1f	.trax_main.382.d
	sll	$24, $23, 3
.trax_main.386:
	sll	$f9, $25, 2
	addiu	$f6, $23, 1
	.loc	6 94 17	#@in 11
	addu	$f9, $f8, $f9
	sw	$f6, 0($f9)
	.loc	6 95 17	#@in 11
	j	.trax_main.382
	addiu	$25, $25, 1
.trax_main.387:
	.loc	6 98 23	#@in 11
	c_olt_s	$f1, $f0
	bc1f	.trax_main.440
	.loc	6 99 24	#@in 11
	c_olt_s	$8, $f0
.trax_main.389:
	bc1t	.trax_main.382.d
	sll	$24, $23, 3
.trax_main.391:
	j	.trax_main.382
	addiu	$23, $23, 1
.trax_main.392:
	lw	$f31, 216($sp)
	mul	$f6, $11, $f31
	addu	$f6, $23, $f6
	.loc	6 103 33	#@in 11
	blez	$11, .trax_main.440
	addiu	$f11, $f6, -11
.trax_main.395:
	.loc	8 184 14	#@in 18
	addu	$f9, $23, $5
	.loc	8 184 30	#@in 18
	addu	$f12, $23, $f29
	.loc	8 184 46	#@in 18
	addu	$f14, $23, $f2
	.loc	8 185 17	#@in 18
	LOAD	$f13, $f9, 0
	.loc	8 185 37	#@in 18
	LOAD	$f6, $f12, 0
	.loc	8 185 57	#@in 18
	LOAD	$f23, $f14, 0
	.loc	8 186 17	#@in 18
	LOAD	$8, $f9, 3
	.loc	8 186 37	#@in 18
	LOAD	$24, $f12, 3
	.loc	8 186 57	#@in 18
	LOAD	$f4, $f14, 3
	.loc	8 187 17	#@in 18
	LOAD	$f9, $f9, 6
	.loc	8 187 37	#@in 18
	LOAD	$f1, $f12, 6
	.loc	8 187 57	#@in 18
	LOAD	$11, $f14, 6
	.loc	8 191 96	#@in 18
	sub_s	$12, $f4, $f23
	.loc	8 191 85	#@in 18
	sub_s	$f12, $24, $f6
	.loc	8 191 48	#@in 18
	sub_s	$f14, $f1, $f6
	.loc	8 191 59	#@in 18
	sub_s	$20, $11, $f23
	.loc	8 191 74	#@in 18
	sub_s	$16, $8, $f13
	.loc	8 191 37	#@in 18
	sub_s	$f19, $f9, $f13
	.loc	3 31 15	#@in 186
	mul_s	$fp, $f14, $12
	.loc	3 31 27	#@in 186
	mul_s	$f24, $20, $f12
	.loc	3 31 38	#@in 186
	mul_s	$17, $20, $16
	.loc	3 31 50	#@in 186
	mul_s	$20, $f19, $12
	.loc	3 31 15	#@in 186
	sub_s	$12, $fp, $f24
	.loc	3 31 38	#@in 186
	sub_s	$20, $17, $20
	.loc	3 31 61	#@in 186
	mul_s	$f19, $f19, $f12
	.loc	3 31 73	#@in 186
	mul_s	$f12, $f14, $16
	.loc	3 27 67	#@in 187
	mul_s	$12, $12, $12
	.loc	3 27 79	#@in 187
	mul_s	$f14, $20, $20
	.loc	3 31 61	#@in 186
	sub_s	$f19, $f19, $f12
	.loc	3 27 67	#@in 187
	add_s	$12, $12, $f14
	.loc	3 27 91	#@in 187
	mul_s	$f19, $f19, $f19
	.loc	3 27 67	#@in 187
	add_s	$f19, $12, $f19
	.loc	8 192 29	#@in 18
	c_eq_s	$f19, $zero
	bc1t	.trax_main.437
	.loc	8 197 52	#@in 18
	sub_s	$f31, $11, $f17
.trax_main.397:
	.loc	8 196 52	#@in 18
	sub_s	$f4, $f4, $f17
	.loc	8 197 16	#@in 18
	sub_s	$f19, $f9, $7
	.loc	8 200 21	#@in 18
	mul_s	$11, $f27, $f31
	.loc	8 196 34	#@in 18
	sub_s	$12, $24, $f20
	.loc	8 199 43	#@in 18
	mul_s	$f9, $26, $f4
	.loc	8 197 34	#@in 18
	sub_s	$f14, $f1, $f20
	.loc	8 200 43	#@in 18
	mul_s	$f1, $26, $f31
	.loc	8 196 16	#@in 18
	sub_s	$8, $8, $7
	.loc	8 199 21	#@in 18
	mul_s	$f12, $f27, $f4
	.loc	8 200 16	#@in 18
	sub_s	$24, $f19, $11
	.loc	8 199 38	#@in 18
	sub_s	$f24, $12, $f9
	.loc	8 200 38	#@in 18
	sub_s	$11, $f14, $f1
	.loc	8 199 16	#@in 18
	sub_s	$f1, $8, $f12
	.loc	8 143 15	#@in 188
	mul_s	$f25, $24, $f24
	.loc	8 143 23	#@in 188
	mul_s	$f9, $11, $f1
	.loc	8 143 15	#@in 188
	sub_s	$8, $f25, $f9
	.loc	8 144 23	#@in 188
	c_eq_s	$8, $zero
	bc1f	.trax_main.400.d
	.loc	8 195 52	#@in 18
	sub_s	$f30, $f23, $f17
.trax_main.399:
	.loc	8 133 16	#@in 189
	mul_s	$8, $18, $24
	.loc	8 133 34	#@in 189
	mul_s	$12, $18, $f24
	.loc	8 133 16	#@in 190
	mul_s	$f12, $18, $11
	.loc	8 133 34	#@in 190
	mul_s	$f14, $18, $f1
	.loc	8 134 22	#@in 189
	sub_s	$f19, $8, $24
	.loc	8 134 42	#@in 189
	sub_s	$fp, $12, $f24
	.loc	8 134 22	#@in 190
	sub_s	$16, $f12, $11
	.loc	8 134 42	#@in 190
	sub_s	$20, $f14, $f1
	.loc	8 134 16	#@in 189
	sub_s	$8, $8, $f19
	.loc	8 134 36	#@in 189
	sub_s	$12, $12, $fp
	.loc	8 134 16	#@in 190
	sub_s	$f26, $f12, $16
	.loc	8 134 36	#@in 190
	sub_s	$f14, $f14, $20
	.loc	8 135 16	#@in 189
	sub_s	$f30, $24, $8
	.loc	8 136 29	#@in 189
	mul_s	$f19, $8, $12
	.loc	8 135 16	#@in 190
	sub_s	$16, $11, $f26
	.loc	8 136 29	#@in 190
	mul_s	$20, $f26, $f14
	.loc	8 135 29	#@in 189
	sub_s	$f12, $f24, $12
	.loc	8 136 25	#@in 189
	sub_s	$f19, $f25, $f19
	.loc	8 136 40	#@in 189
	mul_s	$f25, $f30, $12
	.loc	8 135 29	#@in 190
	sub_s	$12, $f1, $f14
	.loc	8 136 25	#@in 190
	sub_s	$20, $f9, $20
	.loc	8 136 40	#@in 190
	mul_s	$f14, $16, $f14
	.loc	8 136 24	#@in 189
	sub_s	$f9, $f19, $f25
	.loc	8 136 51	#@in 189
	mul_s	$8, $8, $f12
	.loc	8 136 24	#@in 190
	sub_s	$f19, $20, $f14
	.loc	8 136 51	#@in 190
	mul_s	$f14, $f26, $12
	.loc	8 136 12	#@in 189
	mul_s	$f12, $f30, $f12
	.loc	8 136 23	#@in 189
	sub_s	$8, $f9, $8
	.loc	8 136 12	#@in 190
	mul_s	$12, $16, $12
	.loc	8 136 23	#@in 190
	sub_s	$f9, $f19, $f14
	.loc	8 136 12	#@in 189
	sub_s	$f19, $f12, $8
	.loc	8 136 12	#@in 190
	sub_s	$8, $12, $f9
	.loc	8 145 13	#@in 188
	sub_s	$8, $f19, $8
.trax_main.400:
	.loc	8 195 52	#@in 18
	sub_s	$f30, $f23, $f17
.trax_main.400.d:
	.loc	8 195 16	#@in 18
	sub_s	$f19, $f13, $7
	.loc	8 198 21	#@in 18
	mul_s	$12, $f27, $f30
	.loc	8 195 34	#@in 18
	sub_s	$f6, $f6, $f20
	.loc	8 198 43	#@in 18
	mul_s	$f9, $26, $f30
	.loc	8 198 16	#@in 18
	sub_s	$f13, $f19, $12
	.loc	8 198 38	#@in 18
	sub_s	$f6, $f6, $f9
	.loc	8 143 15	#@in 191
	mul_s	$f25, $f13, $11
	.loc	8 143 23	#@in 191
	mul_s	$f9, $f6, $24
	.loc	8 143 15	#@in 191
	sub_s	$f23, $f25, $f9
	.loc	8 144 23	#@in 191
	c_eq_s	$f23, $zero
	bc1f	.trax_main.403.d
	.loc	8 143 15	#@in 192
	mul_s	$f26, $f1, $f6
.trax_main.402:
	.loc	8 133 16	#@in 193
	mul_s	$12, $18, $f13
	mul_s	$f12, $18, $11
	.loc	8 133 16	#@in 194
	mul_s	$f14, $18, $f6
	mul_s	$f19, $18, $24
	.loc	8 134 22	#@in 193
	sub_s	$fp, $12, $f13
	sub_s	$f26, $f12, $11
	.loc	8 134 22	#@in 194
	sub_s	$16, $f14, $f6
	sub_s	$17, $f19, $24
	.loc	8 134 16	#@in 193
	sub_s	$f23, $12, $fp
	sub_s	$20, $f12, $f26
	.loc	8 134 16	#@in 194
	sub_s	$f26, $f14, $16
	sub_s	$12, $f19, $17
	.loc	8 135 16	#@in 193
	sub_s	$16, $f13, $f23
	.loc	8 136 29	#@in 193
	mul_s	$f19, $f23, $20
	.loc	8 135 16	#@in 194
	sub_s	$f14, $f6, $f26
	.loc	8 136 29	#@in 194
	mul_s	$fp, $f26, $12
	sub_s	$f12, $11, $20
	.loc	8 136 25	#@in 193
	sub_s	$f19, $f25, $f19
	.loc	8 136 40	#@in 193
	mul_s	$f25, $16, $20
	sub_s	$20, $24, $12
	.loc	8 136 25	#@in 194
	sub_s	$17, $f9, $fp
	.loc	8 136 40	#@in 194
	mul_s	$fp, $f14, $12
	.loc	8 136 24	#@in 193
	sub_s	$12, $f19, $f25
	.loc	8 136 51	#@in 193
	mul_s	$f9, $f23, $f12
	.loc	8 136 24	#@in 194
	sub_s	$f19, $17, $fp
	.loc	8 136 51	#@in 194
	mul_s	$17, $f26, $20
	.loc	8 136 12	#@in 193
	mul_s	$f12, $16, $f12
	.loc	8 136 23	#@in 193
	sub_s	$12, $12, $f9
	.loc	8 136 12	#@in 194
	mul_s	$f9, $f14, $20
	.loc	8 136 23	#@in 194
	sub_s	$f14, $f19, $17
	.loc	8 136 12	#@in 193
	sub_s	$12, $f12, $12
	.loc	8 136 12	#@in 194
	sub_s	$f9, $f9, $f14
	.loc	8 145 13	#@in 191
	sub_s	$f23, $12, $f9
.trax_main.403:
	.loc	8 143 15	#@in 192
	mul_s	$f26, $f1, $f6
.trax_main.403.d:
	.loc	8 143 23	#@in 192
	mul_s	$f9, $f24, $f13
	.loc	8 143 15	#@in 192
	sub_s	$f25, $f26, $f9
	.loc	8 144 23	#@in 192
	c_eq_s	$f25, $zero
	bc1f	.trax_main.406.d
	.loc	8 204 14	#@in 18
	c_olt_s	$8, $zero
.trax_main.405:
	mul_s	$12, $18, $f1
	mul_s	$f12, $18, $f6
	mul_s	$f14, $18, $f24
	mul_s	$20, $18, $f13
	sub_s	$f19, $12, $f1
	sub_s	$16, $f12, $f6
	sub_s	$17, $f14, $f24
	sub_s	$fp, $20, $f13
	sub_s	$f25, $12, $f19
	sub_s	$f19, $f12, $16
	sub_s	$16, $f14, $17
	sub_s	$20, $20, $fp
	sub_s	$f14, $f1, $f25
	.loc	8 136 29	#@in 195
	mul_s	$17, $f25, $f19
	sub_s	$f12, $f24, $16
	.loc	8 136 29	#@in 196
	mul_s	$fp, $16, $20
	sub_s	$12, $f6, $f19
	.loc	8 136 25	#@in 195
	sub_s	$f26, $f26, $17
	.loc	8 136 40	#@in 195
	mul_s	$17, $f14, $f19
	sub_s	$f19, $f13, $20
	.loc	8 136 25	#@in 196
	sub_s	$fp, $f9, $fp
	.loc	8 136 40	#@in 196
	mul_s	$20, $f12, $20
	.loc	8 136 24	#@in 195
	sub_s	$f9, $f26, $17
	.loc	8 136 51	#@in 195
	mul_s	$17, $f25, $12
	.loc	8 136 24	#@in 196
	sub_s	$20, $fp, $20
	.loc	8 136 51	#@in 196
	mul_s	$fp, $16, $f19
	.loc	8 136 12	#@in 195
	mul_s	$12, $f14, $12
	.loc	8 136 23	#@in 195
	sub_s	$f9, $f9, $17
	.loc	8 136 12	#@in 196
	mul_s	$f12, $f12, $f19
	.loc	8 136 23	#@in 196
	sub_s	$f14, $20, $fp
	.loc	8 136 12	#@in 195
	sub_s	$12, $12, $f9
	.loc	8 136 12	#@in 196
	sub_s	$f9, $f12, $f14
	.loc	8 145 13	#@in 192
	sub_s	$f25, $12, $f9
.trax_main.406:
	.loc	8 204 14	#@in 18
	c_olt_s	$8, $zero
.trax_main.406.d:
	bc1t	.trax_main.413.d
	.loc	8 204 52	#@in 18
	c_olt_s	$zero, $8
.trax_main.408:
	.loc	8 204 26	#@in 18
	c_olt_s	$f23, $zero
	bc1t	.trax_main.413.d
	.loc	8 204 52	#@in 18
	c_olt_s	$zero, $8
.trax_main.410:
	.loc	8 204 38	#@in 18
	c_olt_s	$f25, $zero
	bc1f	.trax_main.420.d
	.loc	8 206 17	#@in 18
	add_s	$12, $8, $f23
.trax_main.413:
	.loc	8 204 52	#@in 18
	c_olt_s	$zero, $8
.trax_main.413.d:
	bc1t	.trax_main.437
	.loc	8 204 64	#@in 18
	c_olt_s	$zero, $f23
.trax_main.415:
	bc1t	.trax_main.437
	.loc	8 204 76	#@in 18
	c_olt_s	$zero, $f25
.trax_main.417:
	bc1t	.trax_main.437
	nop
.trax_main.420:
	.loc	8 206 17	#@in 18
	add_s	$12, $8, $f23
.trax_main.420.d:
	add_s	$f26, $12, $f25
	.loc	8 207 11	#@in 18
	and_m	$12, $f26, $f10
	.loc	8 207 24	#@in 18
	c_olt_s	$zero, $12
	bc1f	.trax_main.437
	mul_s	$12, $f18, $f30
.trax_main.422:
	mul_s	$f9, $f18, $f4
	mul_s	$12, $8, $12
	mul_s	$f9, $f23, $f9
	mul_s	$f12, $f18, $f31
	add_s	$12, $12, $f9
	mul_s	$f9, $f25, $f12
	.loc	8 211 16	#@in 18
	c_olt_s	$f26, $zero
	bc1f	.trax_main.425
	add_s	$f9, $12, $f9
.trax_main.423:
	.loc	8 211 29	#@in 18
	neg_s	$f9, $f9
.trax_main.425:
	.loc	8 212 16	#@in 18
	c_olt_s	$f26, $zero
	bc1f	.trax_main.428
	move	$12, $f26
.trax_main.427:
	.loc	8 212 29	#@in 18
	neg_s	$12, $f26
.trax_main.428:
	mul_s	$f12, $zero, $12
	.loc	8 213 16	#@in 18
	c_olt_s	$f12, $f9
	bc1f	.trax_main.437
	.loc	8 213 35	#@in 18
	mul_s	$f12, $f21, $12
.trax_main.430:
	c_ole_s	$f9, $f12
	bc1f	.trax_main.437
	mul_s	$f30, $f18, $f30
.trax_main.432:
	mul_s	$f9, $f18, $f4
	mul_s	$f4, $f18, $f31
	.loc	8 219 32	#@in 18
	and_m	$12, $f30, $f10
	.loc	8 219 43	#@in 18
	and_m	$f14, $f9, $f10
	.loc	8 221 32	#@in 18
	and_m	$f12, $f6, $f10
	.loc	8 221 43	#@in 18
	and_m	$f19, $f24, $f10
	.loc	8 219 28	#@in 18
	FPMAX	$f6, $12, $f14
	.loc	8 219 55	#@in 18
	and_m	$f14, $f4, $f10
	.loc	8 221 28	#@in 18
	FPMAX	$12, $f12, $f19
	.loc	8 221 55	#@in 18
	and_m	$f12, $11, $f10
	.loc	8 219 24	#@in 18
	FPMAX	$11, $f6, $f14
	.loc	8 220 32	#@in 18
	and_m	$f6, $f13, $f10
	.loc	8 220 43	#@in 18
	and_m	$f13, $f1, $f10
	.loc	8 221 24	#@in 18
	FPMAX	$f1, $12, $f12
	.loc	8 220 28	#@in 18
	FPMAX	$12, $f6, $f13
	.loc	8 220 55	#@in 18
	and_m	$24, $24, $f10
	.loc	8 224 40	#@in 18
	add_s	$f6, $f1, $11
	.loc	8 220 24	#@in 18
	FPMAX	$12, $12, $24
	.loc	8 52 21	#@in 18
	mul_s	$24, $f5, $12
	.loc	8 54 21	#@in 18
	mul_s	$f6, $22, $f6
	.loc	8 223 40	#@in 18
	add_s	$f12, $12, $11
	FPINV	$f13, $f26
	.loc	8 52 21	#@in 18
	mul_s	$24, $24, $f1
	.loc	8 225 65	#@in 18
	mul_s	$12, $f6, $12
	.loc	8 54 21	#@in 18
	mul_s	$f6, $22, $f12
	.loc	8 52 21	#@in 18
	add_s	$12, $24, $12
	.loc	8 225 84	#@in 18
	mul_s	$24, $f6, $f1
	.loc	8 226 31	#@in 18
	and_m	$f6, $8, $f10
	.loc	8 226 41	#@in 18
	and_m	$f12, $f23, $f10
	.loc	8 226 27	#@in 18
	FPMAX	$f6, $f6, $f12
	.loc	8 226 52	#@in 18
	and_m	$f12, $f25, $f10
	.loc	8 52 21	#@in 18
	add_s	$24, $12, $24
	.loc	8 226 23	#@in 18
	FPMAX	$12, $f6, $f12
	.loc	8 53 21	#@in 18
	mul_s	$f6, $21, $12
	lw	$f12, 140($sp)
	mul_s	$f1, $f12, $24
	mul_s	$24, $f6, $11
	.loc	8 227 64	#@in 18
	mul_s	$f1, $f1, $11
	.loc	8 53 21	#@in 18
	mul_s	$11, $21, $11
	mul_s	$8, $8, $f30
	mul_s	$f6, $f23, $f9
	add_s	$24, $24, $f1
	.loc	8 227 83	#@in 18
	mul_s	$11, $11, $12
	add_s	$8, $8, $f6
	mul_s	$12, $f25, $f4
	.loc	8 53 21	#@in 18
	add_s	$11, $24, $11
	add_s	$8, $8, $12
	.loc	8 227 25	#@in 18
	mul_s	$11, $f28, $11
	.loc	8 227 102	#@in 18
	and_m	$12, $f13, $f10
	.loc	8 216 15	#@in 18
	mul_s	$8, $8, $f13
	.loc	8 227 25	#@in 18
	mul_s	$11, $11, $12
	.loc	8 228 19	#@in 18
	c_olt_s	$11, $8
	bc1f	.trax_main.437
	.loc	4 10 17	#@in 11
	c_olt_s	$8, $f0
.trax_main.434:
	bc1f	.trax_main.437
	lw	$8, 148($sp)
.trax_main.435:
	lw	$f11, 32($sp)
	j	.trax_main.443
	lw	$f24, 128($sp)
.trax_main.437:
	.loc	6 103 33	#@in 11
	bne	$23, $f11, .trax_main.395
	addiu	$23, $23, 11
.trax_main.440:
	.loc	6 108 19	#@in 11
	bnez	$25, .trax_main.442
	lw	$8, 128($sp)
.trax_main.441:
	lw	$f11, 32($sp)
	j	.trax_main.443
	lw	$f24, 128($sp)
.trax_main.442:
	sll	$f1, $25, 2
	addu	$f1, $f8, $f1
	.loc	6 110 16	#@in 11
	lw	$23, -4($f1)
	.loc	6 110 9	#@in 11
	j	.trax_main.382
	.loc	6 110 22	#@in 11
	addiu	$25, $25, -1
.trax_main.443:
	lw	$f24, 128($sp)
	movn	$f11, $f24, $8
	lw	$f1, 192($sp)
	lw	$f4, 188($sp)
.trax_main.444:
	lw	$f1, 192($sp)
	lw	$f4, 188($sp)
	.loc	8 95 12	#@in 15
	c_ole_s	$f4, $f1
	bc1f	.trax_main.449
	and_m	$8, $3, $f10
.trax_main.446:
	lw	$f1, 192($sp)
	c_ole_s	$8, $f1
	bc1f	.trax_main.449
	lw	$8, 184($sp)
.trax_main.447:
	j	.trax_main.450
	lw	$24, 128($sp)
.trax_main.449:
	and_m	$8, $3, $f10
	lw	$f4, 188($sp)
	c_ole_s	$8, $f4
	lw	$8, 184($sp)
	lw	$f9, 148($sp)
	move	$24, $8
	movt	$24, $f9, $fcc0
.trax_main.450:
	lw	$8, 184($sp)
	.loc	8 96 12	#@in 15
	bne	$24, $8, .trax_main.452.d
	addiu	$27, $24, 1
.trax_main.451:
	lw	$8, 184($sp)
	j	.trax_main.453
	lw	$27, 128($sp)
.trax_main.452:
	addiu	$27, $24, 1
.trax_main.452.d:
	lw	$8, 184($sp)
.trax_main.453:
	lw	$8, 184($sp)
	.loc	8 97 12	#@in 15
	beq	$27, $8, .trax_main.456
	lw	$8, 128($sp)
.trax_main.455:
	addiu	$8, $27, 1
.trax_main.456:
	.loc	8 89 59	#@in 197
	beqz	$24, .trax_main.459
	lw	$f3, 36($sp)
.trax_main.458:
	xori	$14, $24, 1
	lw	$20, 4($sp)
	move	$f3, $3
	movz	$f3, $20, $14
.trax_main.459:
	c_olt_s	$f3, $zero
	move	$11, $27
	movt	$11, $8, $fcc0
	.loc	8 89 59	#@in 198
	beqz	$11, .trax_main.462
	lw	$f13, 36($sp)
.trax_main.461:
	xori	$1, $11, 1
	lw	$20, 4($sp)
	move	$f13, $3
	movz	$f13, $20, $1
.trax_main.462:
	c_olt_s	$f3, $zero
	movt	$8, $27, $fcc0
	.loc	8 89 59	#@in 199
	beqz	$8, .trax_main.465
	xori	$5, $8, 1
.trax_main.464:
	lw	$20, 4($sp)
	movz	$3, $20, $5
	sw	$3, 36($sp)
.trax_main.465:
	.loc	8 89 59	#@in 200
	beqz	$11, .trax_main.468
	move	$14, $9
.trax_main.467:
	xori	$f1, $11, 1
	move	$14, $13
	movz	$14, $10, $f1
.trax_main.468:
	.loc	8 89 59	#@in 201
	beqz	$8, .trax_main.471
	move	$15, $9
.trax_main.470:
	xori	$f4, $8, 1
	move	$15, $13
	movz	$15, $10, $f4
.trax_main.471:
	.loc	8 89 59	#@in 202
	beqz	$24, .trax_main.474
	xori	$f6, $24, 1
.trax_main.473:
	movz	$13, $10, $f6
	move	$9, $13
.trax_main.474:
	.loc	11 48 12	#@in 203
	div_s	$f15, $f13, $f3
	lw	$f13, 36($sp)
	.loc	11 48 12	#@in 204
	div_s	$f13, $f13, $f3
	.loc	8 184 46	#@in 207
	addu	$f8, $f22, $24
	.loc	8 186 57	#@in 207
	LOAD	$f1, $f8, 3
	.loc	8 187 57	#@in 207
	LOAD	$f6, $f8, 6
	.loc	8 184 14	#@in 207
	addu	$f16, $f22, $11
	.loc	8 184 30	#@in 207
	addu	$f17, $f22, $8
	.loc	8 186 17	#@in 207
	LOAD	$6, $f16, 3
	.loc	8 186 37	#@in 207
	LOAD	$f9, $f17, 3
	.loc	8 187 17	#@in 207
	LOAD	$f12, $f16, 6
	.loc	8 187 37	#@in 207
	LOAD	$f4, $f17, 6
	.loc	8 197 52	#@in 207
	sub_s	$10, $f6, $9
	.loc	8 196 52	#@in 207
	sub_s	$12, $f1, $9
	.loc	8 197 16	#@in 207
	sub_s	$f12, $f12, $14
	.loc	8 196 34	#@in 207
	sub_s	$f9, $f9, $15
	.loc	8 197 34	#@in 207
	sub_s	$f14, $f4, $15
	.loc	8 200 21	#@in 207
	mul_s	$f18, $f15, $10
	.loc	8 199 43	#@in 207
	mul_s	$f19, $f13, $12
	.loc	8 200 43	#@in 207
	mul_s	$8, $f13, $10
	.loc	8 196 16	#@in 207
	sub_s	$24, $6, $14
	.loc	8 199 21	#@in 207
	mul_s	$25, $f15, $12
	.loc	8 200 16	#@in 207
	sub_s	$f6, $f12, $f18
	.loc	8 199 38	#@in 207
	sub_s	$11, $f9, $f19
	.loc	8 200 38	#@in 207
	sub_s	$13, $f14, $8
	.loc	8 199 16	#@in 207
	sub_s	$24, $24, $25
	.loc	8 185 17	#@in 207
	LOAD	$26, $f16, 0
	.loc	8 185 57	#@in 207
	LOAD	$8, $f8, 0
	.loc	8 143 15	#@in 208
	mul_s	$f16, $f6, $11
	.loc	8 143 23	#@in 208
	mul_s	$3, $13, $24
	.loc	8 143 15	#@in 208
	sub_s	$f8, $f16, $3
	.loc	8 144 23	#@in 208
	c_eq_s	$f8, $zero
	bc1f	.trax_main.477
	.loc	8 185 37	#@in 207
	LOAD	$25, $f17, 0
.trax_main.476:
	.loc	8 133 16	#@in 209
	mul_s	$f19, $18, $f6
	.loc	8 133 34	#@in 209
	mul_s	$f18, $18, $11
	.loc	8 133 16	#@in 210
	mul_s	$f8, $18, $13
	.loc	8 133 34	#@in 210
	mul_s	$f9, $18, $24
	.loc	8 134 22	#@in 209
	sub_s	$27, $f19, $f6
	.loc	8 134 42	#@in 209
	sub_s	$1, $f18, $11
	.loc	8 134 22	#@in 210
	sub_s	$f12, $f8, $13
	.loc	8 134 42	#@in 210
	sub_s	$f14, $f9, $24
	.loc	8 134 16	#@in 209
	sub_s	$f17, $f19, $27
	.loc	8 134 36	#@in 209
	sub_s	$2, $f18, $1
	.loc	8 134 16	#@in 210
	sub_s	$f4, $f8, $f12
	.loc	8 134 36	#@in 210
	sub_s	$f9, $f9, $f14
	.loc	8 135 16	#@in 209
	sub_s	$27, $f6, $f17
	.loc	8 136 29	#@in 209
	mul_s	$5, $f17, $2
	.loc	8 135 16	#@in 210
	sub_s	$f12, $13, $f4
	.loc	8 136 29	#@in 210
	mul_s	$f18, $f4, $f9
	.loc	8 135 29	#@in 209
	sub_s	$1, $11, $2
	.loc	8 136 25	#@in 209
	sub_s	$5, $f16, $5
	.loc	8 136 40	#@in 209
	mul_s	$2, $27, $2
	.loc	8 135 29	#@in 210
	sub_s	$f14, $24, $f9
	.loc	8 136 25	#@in 210
	sub_s	$f16, $3, $f18
	.loc	8 136 40	#@in 210
	mul_s	$f18, $f12, $f9
	.loc	8 136 24	#@in 209
	sub_s	$2, $5, $2
	.loc	8 136 51	#@in 209
	mul_s	$3, $f17, $1
	.loc	8 136 24	#@in 210
	sub_s	$f16, $f16, $f18
	.loc	8 136 51	#@in 210
	mul_s	$f17, $f4, $f14
	.loc	8 136 12	#@in 209
	mul_s	$27, $27, $1
	.loc	8 136 23	#@in 209
	sub_s	$1, $2, $3
	.loc	8 136 12	#@in 210
	mul_s	$f18, $f12, $f14
	.loc	8 136 23	#@in 210
	sub_s	$f19, $f16, $f17
	.loc	8 136 12	#@in 209
	sub_s	$f17, $27, $1
	.loc	8 136 12	#@in 210
	sub_s	$f19, $f18, $f19
	.loc	8 145 13	#@in 208
	sub_s	$f8, $f17, $f19
.trax_main.477:
	.loc	8 195 52	#@in 207
	sub_s	$8, $8, $9
	.loc	8 195 16	#@in 207
	sub_s	$f16, $26, $14
	.loc	8 198 21	#@in 207
	mul_s	$f18, $f15, $8
	.loc	8 195 34	#@in 207
	sub_s	$f14, $25, $15
	.loc	8 198 43	#@in 207
	mul_s	$f17, $f13, $8
	.loc	8 198 16	#@in 207
	sub_s	$f15, $f16, $f18
	.loc	8 198 38	#@in 207
	sub_s	$9, $f14, $f17
	.loc	8 143 15	#@in 211
	mul_s	$f13, $f15, $13
	.loc	8 143 23	#@in 211
	mul_s	$2, $9, $f6
	.loc	8 143 15	#@in 211
	sub_s	$26, $f13, $2
	.loc	8 144 23	#@in 211
	c_eq_s	$26, $zero
	bc1f	.trax_main.480
	nop
.trax_main.479:
	.loc	8 133 16	#@in 212
	mul_s	$14, $18, $f15
	mul_s	$f19, $18, $13
	.loc	8 133 16	#@in 213
	mul_s	$f9, $18, $9
	mul_s	$f4, $18, $f6
	.loc	8 134 22	#@in 212
	sub_s	$15, $14, $f15
	sub_s	$25, $f19, $13
	.loc	8 134 22	#@in 213
	sub_s	$f12, $f9, $9
	sub_s	$f14, $f4, $f6
	.loc	8 134 16	#@in 212
	sub_s	$f17, $14, $15
	sub_s	$15, $f19, $25
	.loc	8 134 16	#@in 213
	sub_s	$f2, $f9, $f12
	sub_s	$f9, $f4, $f14
	.loc	8 135 16	#@in 212
	sub_s	$14, $f15, $f17
	.loc	8 136 29	#@in 212
	mul_s	$25, $f17, $15
	.loc	8 135 16	#@in 213
	sub_s	$f12, $9, $f2
	.loc	8 136 29	#@in 213
	mul_s	$f14, $f2, $f9
	sub_s	$13, $13, $15
	.loc	8 136 25	#@in 212
	sub_s	$25, $f13, $25
	.loc	8 136 40	#@in 212
	mul_s	$15, $14, $15
	sub_s	$f13, $f6, $f9
	.loc	8 136 25	#@in 213
	sub_s	$f14, $2, $f14
	.loc	8 136 40	#@in 213
	mul_s	$f16, $f12, $f9
	.loc	8 136 24	#@in 212
	sub_s	$15, $25, $15
	.loc	8 136 51	#@in 212
	mul_s	$25, $f17, $13
	.loc	8 136 24	#@in 213
	sub_s	$f14, $f14, $f16
	.loc	8 136 51	#@in 213
	mul_s	$f16, $f2, $f13
	.loc	8 136 12	#@in 212
	mul_s	$13, $14, $13
	.loc	8 136 23	#@in 212
	sub_s	$14, $15, $25
	.loc	8 136 12	#@in 213
	mul_s	$f17, $f12, $f13
	.loc	8 136 23	#@in 213
	sub_s	$f18, $f14, $f16
	.loc	8 136 12	#@in 212
	sub_s	$f16, $13, $14
	.loc	8 136 12	#@in 213
	sub_s	$f18, $f17, $f18
	.loc	8 145 13	#@in 211
	sub_s	$26, $f16, $f18
.trax_main.480:
	.loc	8 143 15	#@in 214
	mul_s	$f13, $24, $9
	.loc	8 143 23	#@in 214
	mul_s	$27, $11, $f15
	.loc	8 143 15	#@in 214
	sub_s	$13, $f13, $27
	.loc	8 144 23	#@in 214
	c_eq_s	$13, $zero
	bc1f	.trax_main.483.d
	.loc	8 204 14	#@in 207
	c_olt_s	$f8, $zero
.trax_main.482:
	mul_s	$13, $18, $24
	mul_s	$f19, $18, $9
	mul_s	$f6, $18, $11
	mul_s	$f2, $18, $f15
	sub_s	$14, $13, $24
	sub_s	$15, $f19, $9
	sub_s	$f12, $f6, $11
	sub_s	$f9, $f2, $f15
	sub_s	$f17, $13, $14
	sub_s	$14, $f19, $15
	sub_s	$f1, $f6, $f12
	sub_s	$f6, $f2, $f9
	sub_s	$13, $24, $f17
	.loc	8 136 29	#@in 215
	mul_s	$15, $f17, $14
	sub_s	$f9, $11, $f1
	.loc	8 136 29	#@in 216
	mul_s	$f14, $f1, $f6
	sub_s	$9, $9, $14
	.loc	8 136 25	#@in 215
	sub_s	$11, $f13, $15
	.loc	8 136 40	#@in 215
	mul_s	$14, $13, $14
	sub_s	$f12, $f15, $f6
	.loc	8 136 25	#@in 216
	sub_s	$f13, $27, $f14
	.loc	8 136 40	#@in 216
	mul_s	$f14, $f9, $f6
	.loc	8 136 24	#@in 215
	sub_s	$11, $11, $14
	.loc	8 136 51	#@in 215
	mul_s	$14, $f17, $9
	.loc	8 136 24	#@in 216
	sub_s	$f13, $f13, $f14
	.loc	8 136 51	#@in 216
	mul_s	$f14, $f1, $f12
	.loc	8 136 12	#@in 215
	mul_s	$9, $13, $9
	.loc	8 136 23	#@in 215
	sub_s	$11, $11, $14
	.loc	8 136 12	#@in 216
	mul_s	$f15, $f9, $f12
	.loc	8 136 23	#@in 216
	sub_s	$f16, $f13, $f14
	.loc	8 136 12	#@in 215
	sub_s	$f14, $9, $11
	.loc	8 136 12	#@in 216
	sub_s	$f16, $f15, $f16
	.loc	8 145 13	#@in 214
	sub_s	$13, $f14, $f16
.trax_main.483:
	.loc	8 204 14	#@in 207
	c_olt_s	$f8, $zero
.trax_main.483.d:
	bc1t	.trax_main.490.d
	.loc	8 204 52	#@in 207
	c_olt_s	$zero, $f8
.trax_main.485:
	.loc	8 204 26	#@in 207
	c_olt_s	$26, $zero
	bc1t	.trax_main.490.d
	.loc	8 204 52	#@in 207
	c_olt_s	$zero, $f8
.trax_main.487:
	.loc	8 204 38	#@in 207
	c_olt_s	$13, $zero
	bc1f	.trax_main.497.d
	.loc	8 206 17	#@in 207
	add_s	$9, $f8, $26
.trax_main.490:
	.loc	8 204 52	#@in 207
	c_olt_s	$zero, $f8
.trax_main.490.d:
	bc1f	.trax_main.492
	lw	$5, 128($sp)
.trax_main.491:
	move	$7, $f0
	lw	$f1, 128($sp)
	j	.trax_main.510
	lw	$f3, 128($sp)
.trax_main.492:
	.loc	8 204 64	#@in 207
	c_olt_s	$zero, $26
	bc1f	.trax_main.494
	lw	$5, 128($sp)
.trax_main.493:
	move	$7, $f0
	lw	$f1, 128($sp)
	j	.trax_main.510
	lw	$f3, 128($sp)
.trax_main.494:
	.loc	8 204 76	#@in 207
	c_olt_s	$zero, $13
	bc1f	.trax_main.497
	lw	$5, 128($sp)
.trax_main.495:
	move	$7, $f0
	lw	$f1, 128($sp)
	j	.trax_main.510
	lw	$f3, 128($sp)
.trax_main.497:
	.loc	8 206 17	#@in 207
	add_s	$9, $f8, $26
.trax_main.497.d:
	add_s	$f6, $9, $13
	.loc	8 207 11	#@in 207
	and_m	$9, $f6, $f10
	.loc	8 207 24	#@in 207
	c_olt_s	$zero, $9
	bc1t	.trax_main.499.d
	FPINV	$9, $f3
.trax_main.498:
	lw	$5, 128($sp)
	move	$7, $f0
	lw	$f1, 128($sp)
	j	.trax_main.510
	lw	$f3, 128($sp)
.trax_main.499:
	FPINV	$9, $f3
.trax_main.499.d:
	mul_s	$11, $9, $8
	mul_s	$14, $9, $12
	mul_s	$11, $f8, $11
	mul_s	$14, $26, $14
	mul_s	$9, $9, $10
	add_s	$11, $11, $14
	mul_s	$9, $13, $9
	.loc	8 211 16	#@in 207
	c_olt_s	$f6, $zero
	bc1f	.trax_main.502
	add_s	$9, $11, $9
.trax_main.500:
	.loc	8 211 29	#@in 207
	neg_s	$9, $9
.trax_main.502:
	.loc	8 212 16	#@in 207
	c_olt_s	$f6, $zero
	bc1f	.trax_main.505
	move	$11, $f6
.trax_main.504:
	.loc	8 212 29	#@in 207
	neg_s	$11, $f6
.trax_main.505:
	mul_s	$14, $zero, $11
	.loc	8 213 16	#@in 207
	c_olt_s	$14, $9
	bc1t	.trax_main.507.d
	mul_s	$11, $f0, $11
.trax_main.506:
	lw	$5, 128($sp)
	move	$7, $f0
	lw	$f1, 128($sp)
	j	.trax_main.510
	lw	$f3, 128($sp)
.trax_main.507:
	mul_s	$11, $f0, $11
.trax_main.507.d:
	.loc	8 213 35	#@in 207
	c_ole_s	$9, $11
	bc1t	.trax_main.509.d
	FPINV	$11, $f3
.trax_main.508:
	lw	$5, 128($sp)
	move	$7, $f0
	lw	$f1, 128($sp)
	j	.trax_main.510
	lw	$f3, 128($sp)
.trax_main.509:
	FPINV	$11, $f3
.trax_main.509.d:
	FPINV	$9, $f6
	mul_s	$8, $11, $8
	mul_s	$12, $11, $12
	mul_s	$8, $f8, $8
	mul_s	$12, $26, $12
	mul_s	$10, $11, $10
	add_s	$8, $8, $12
	mul_s	$10, $13, $10
	.loc	8 232 12	#@in 207
	mul_s	$5, $f8, $9
	add_s	$8, $8, $10
	.loc	8 233 12	#@in 207
	mul_s	$f1, $26, $9
	.loc	8 216 15	#@in 207
	mul_s	$7, $8, $9
	.loc	8 234 12	#@in 207
	mul_s	$f3, $13, $9
.trax_main.510:
	.loc	3 53 57	#@in 218
	LOAD	$13, $f22, 0
	.loc	3 53 73	#@in 218
	LOAD	$12, $f22, 1
	.loc	3 53 57	#@in 219
	LOAD	$24, $f22, 3
	.loc	3 53 73	#@in 219
	LOAD	$15, $f22, 4
	.loc	3 53 89	#@in 218
	LOAD	$8, $f22, 2
	.loc	3 53 89	#@in 219
	LOAD	$10, $f22, 5
	.loc	3 53 57	#@in 220
	LOAD	$14, $f22, 6
	.loc	3 53 73	#@in 220
	LOAD	$11, $f22, 7
	.loc	3 53 89	#@in 220
	LOAD	$9, $f22, 8
	.loc	3 25 72	#@in 221
	mul_s	$f15, $13, $5
	.loc	3 25 72	#@in 222
	mul_s	$f16, $24, $f1
	.loc	3 25 81	#@in 221
	mul_s	$24, $12, $5
	.loc	3 25 81	#@in 222
	mul_s	$26, $15, $f1
	.loc	5 81 31	#@in 12
	and_m	$15, $f15, $f10
	.loc	5 81 45	#@in 12
	and_m	$25, $f16, $f10
	.loc	3 25 72	#@in 223
	mul_s	$f19, $14, $f3
	.loc	5 82 31	#@in 12
	and_m	$12, $24, $f10
	.loc	5 82 45	#@in 12
	and_m	$13, $26, $f10
	.loc	3 25 81	#@in 223
	mul_s	$3, $11, $f3
	.loc	3 25 90	#@in 221
	mul_s	$8, $8, $5
	.loc	3 25 90	#@in 222
	mul_s	$11, $10, $f1
	.loc	5 81 31	#@in 12
	add_s	$27, $15, $25
	.loc	5 82 31	#@in 12
	add_s	$13, $12, $13
	.loc	5 81 59	#@in 12
	and_m	$5, $f19, $f10
	.loc	5 82 59	#@in 12
	and_m	$14, $3, $f10
	.loc	5 83 31	#@in 12
	and_m	$10, $8, $f10
	.loc	5 83 45	#@in 12
	and_m	$15, $11, $f10
	.loc	3 25 90	#@in 223
	mul_s	$12, $9, $f3
	.loc	5 81 31	#@in 12
	add_s	$6, $27, $5
	.loc	5 82 31	#@in 12
	add_s	$25, $13, $14
	.loc	5 83 31	#@in 12
	add_s	$9, $10, $15
	.loc	5 83 59	#@in 12
	and_m	$10, $12, $f10
	lw	$13, 176($sp)
	mul_s	$f1, $13, $6
	mul_s	$1, $13, $25
	.loc	5 83 31	#@in 12
	add_s	$10, $9, $10
	lw	$23, 132($sp)
	.loc	5 84 15	#@in 12
	mul_s	$27, $23, $f1
	lw	$f18, 180($sp)
	.loc	5 84 33	#@in 12
	mul_s	$2, $f18, $1
	lw	$9, 176($sp)
	mul_s	$13, $9, $10
	.loc	5 84 15	#@in 12
	add_s	$9, $27, $2
	lw	$f8, 172($sp)
	.loc	5 84 51	#@in 12
	mul_s	$13, $f8, $13
	add_s	$10, $f15, $f16
	.loc	5 84 15	#@in 12
	add_s	$1, $9, $13
	add_s	$9, $10, $f19
	lw	$f9, 20($sp)
	.loc	5 85 33	#@in 12
	mul_s	$10, $1, $f9
	.loc	5 60 12	#@in 224
	c_olt_s	$zero, $10
	bc1f	.trax_main.516
	add_s	$9, $9, $10
.trax_main.511:
	.loc	5 44 15	#@in 225
	and_m	$10, $9, $f10
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 225
	c_olt_s	$10, $16
	bc1f	.trax_main.513
	lw	$f9, 148($sp)
.trax_main.512:
	.loc	5 46 16	#@in 225
	j	.trax_main.524
	add_s	$9, $9, $f9
.trax_main.513:
	lw	$f14, 164($sp)
	.loc	5 47 13	#@in 225
	c_olt_s	$10, $f14
	bc1f	.trax_main.515
	lw	$f12, 160($sp)
.trax_main.514:
	mul_s	$9, $9, $f12
	.loc	5 49 21	#@in 225
	and_m	$10, $9, $f10
	mul_s	$10, $10, $f7
	.loc	5 49 17	#@in 225
	add_s	$9, $9, $10
	lw	$20, 152($sp)
	.loc	5 49 16	#@in 225
	j	.trax_main.524
	mul_s	$9, $9, $20
.trax_main.515:
	mul_s	$10, $10, $f7
	.loc	5 51 12	#@in 225
	j	.trax_main.524
	add_s	$9, $9, $10
.trax_main.516:
	.loc	5 60 45	#@in 224
	c_olt_s	$10, $zero
	bc1f	.trax_main.524
	.loc	5 54 70	#@in 226
	neg_s	$25, $9
.trax_main.517:
	.loc	5 44 15	#@in 227
	and_m	$7, $25, $f10
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 227
	c_olt_s	$7, $16
	bc1f	.trax_main.519
	lw	$f9, 148($sp)
.trax_main.518:
	.loc	5 46 16	#@in 227
	j	.trax_main.522
	add_s	$f8, $25, $f9
.trax_main.519:
	lw	$f14, 164($sp)
	.loc	5 47 13	#@in 227
	c_olt_s	$7, $f14
	bc1f	.trax_main.521
	lw	$f12, 160($sp)
.trax_main.520:
	mul_s	$7, $25, $f12
	.loc	5 49 21	#@in 227
	and_m	$f2, $7, $f10
	mul_s	$f2, $f2, $f7
	.loc	5 49 17	#@in 227
	add_s	$f1, $7, $f2
	lw	$20, 152($sp)
	.loc	5 49 16	#@in 227
	j	.trax_main.522
	mul_s	$f8, $f1, $20
.trax_main.521:
	mul_s	$f9, $7, $f7
	.loc	5 51 12	#@in 227
	add_s	$f8, $25, $f9
.trax_main.522:
	.loc	5 54 55	#@in 226
	neg_s	$9, $f8
.trax_main.524:
	add_s	$27, $24, $26
	lw	$f26, 24($sp)
	.loc	5 85 61	#@in 12
	mul_s	$26, $1, $f26
	add_s	$2, $27, $3
	.loc	5 60 12	#@in 228
	c_olt_s	$zero, $26
	bc1f	.trax_main.530
	add_s	$10, $2, $26
.trax_main.525:
	.loc	5 44 15	#@in 229
	and_m	$13, $10, $f10
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 229
	c_olt_s	$13, $16
	bc1f	.trax_main.527
	lw	$f9, 148($sp)
.trax_main.526:
	.loc	5 46 16	#@in 229
	j	.trax_main.538
	add_s	$10, $10, $f9
.trax_main.527:
	lw	$f14, 164($sp)
	.loc	5 47 13	#@in 229
	c_olt_s	$13, $f14
	bc1f	.trax_main.529
	lw	$f12, 160($sp)
.trax_main.528:
	mul_s	$10, $10, $f12
	.loc	5 49 21	#@in 229
	and_m	$13, $10, $f10
	mul_s	$13, $13, $f7
	.loc	5 49 17	#@in 229
	add_s	$13, $10, $13
	lw	$20, 152($sp)
	.loc	5 49 16	#@in 229
	j	.trax_main.538
	mul_s	$10, $13, $20
.trax_main.529:
	mul_s	$2, $13, $f7
	.loc	5 51 12	#@in 229
	j	.trax_main.538
	add_s	$10, $10, $2
.trax_main.530:
	.loc	5 60 45	#@in 228
	c_olt_s	$26, $zero
	bc1f	.trax_main.538
	.loc	5 54 70	#@in 230
	neg_s	$f1, $10
.trax_main.531:
	.loc	5 44 15	#@in 231
	and_m	$f12, $f1, $f10
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 231
	c_olt_s	$f12, $16
	bc1f	.trax_main.533
	lw	$f9, 148($sp)
.trax_main.532:
	.loc	5 46 16	#@in 231
	j	.trax_main.536
	add_s	$13, $f1, $f9
.trax_main.533:
	lw	$f14, 164($sp)
	.loc	5 47 13	#@in 231
	c_olt_s	$f12, $f14
	bc1f	.trax_main.535
	lw	$20, 152($sp)
.trax_main.534:
	lw	$f12, 160($sp)
	mul_s	$f12, $f1, $f12
	.loc	5 49 21	#@in 231
	and_m	$f13, $f12, $f10
	mul_s	$f13, $f13, $f7
	.loc	5 49 17	#@in 231
	add_s	$f12, $f12, $f13
	.loc	5 49 16	#@in 231
	j	.trax_main.536
	mul_s	$13, $f12, $20
.trax_main.535:
	mul_s	$10, $f12, $f7
	.loc	5 51 12	#@in 231
	add_s	$13, $f1, $10
.trax_main.536:
	.loc	5 54 55	#@in 230
	neg_s	$10, $13
.trax_main.538:
	add_s	$f2, $8, $11
	lw	$f25, 28($sp)
	.loc	5 85 89	#@in 12
	mul_s	$f1, $1, $f25
	add_s	$f3, $f2, $12
	.loc	5 60 12	#@in 13
	c_olt_s	$zero, $f1
	bc1f	.trax_main.544
	add_s	$13, $f3, $f1
.trax_main.539:
	.loc	5 44 15	#@in 14
	and_m	$26, $13, $f10
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 14
	c_olt_s	$26, $16
	bc1f	.trax_main.541
	lw	$f9, 148($sp)
.trax_main.540:
	.loc	5 46 16	#@in 14
	j	.trax_main.552
	add_s	$13, $13, $f9
.trax_main.541:
	lw	$f14, 164($sp)
	.loc	5 47 13	#@in 14
	c_olt_s	$26, $f14
	bc1f	.trax_main.543
	lw	$f12, 160($sp)
.trax_main.542:
	mul_s	$15, $13, $f12
	.loc	5 49 21	#@in 14
	and_m	$26, $15, $f10
	mul_s	$26, $26, $f7
	.loc	5 49 17	#@in 14
	add_s	$24, $15, $26
	lw	$20, 152($sp)
	.loc	5 49 16	#@in 14
	j	.trax_main.552
	mul_s	$13, $24, $20
.trax_main.543:
	mul_s	$f1, $26, $f7
	.loc	5 51 12	#@in 14
	j	.trax_main.552
	add_s	$13, $13, $f1
.trax_main.544:
	.loc	5 60 45	#@in 13
	c_olt_s	$f1, $zero
	bc1f	.trax_main.552
	.loc	5 54 70	#@in 232
	neg_s	$f12, $13
.trax_main.545:
	.loc	5 44 15	#@in 233
	and_m	$8, $f12, $f10
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 233
	c_olt_s	$8, $16
	bc1f	.trax_main.547
	lw	$f9, 148($sp)
.trax_main.546:
	.loc	5 46 16	#@in 233
	j	.trax_main.550
	add_s	$8, $f12, $f9
.trax_main.547:
	lw	$f14, 164($sp)
	.loc	5 47 13	#@in 233
	c_olt_s	$8, $f14
	bc1f	.trax_main.549
	lw	$f16, 160($sp)
.trax_main.548:
	mul_s	$8, $f12, $f16
	.loc	5 49 21	#@in 233
	and_m	$11, $8, $f10
	mul_s	$11, $11, $f7
	.loc	5 49 17	#@in 233
	add_s	$8, $8, $11
	lw	$20, 152($sp)
	.loc	5 49 16	#@in 233
	j	.trax_main.550
	mul_s	$8, $8, $20
.trax_main.549:
	mul_s	$8, $8, $f7
	.loc	5 51 12	#@in 233
	add_s	$8, $f12, $8
.trax_main.550:
	.loc	5 54 55	#@in 232
	neg_s	$13, $8
.trax_main.552:
	lw	$f6, 40($sp)
.trax_main.553:
	sll	$f12, $f6, 13
	.loc	9 36 5	#@in 235
	xor_m	$f9, $f6, $f12
	srl_m	$f12, $f9, 17
	.loc	9 37 5	#@in 235
	xor_m	$f9, $f9, $f12
	sll	$f12, $f9, 5
	.loc	9 38 5	#@in 235
	xor_m	$f8, $f9, $f12
	sll	$f9, $f8, 13
	.loc	9 36 5	#@in 236
	xor_m	$f6, $f8, $f9
	srl_m	$f9, $f6, 17
	.loc	9 37 5	#@in 236
	xor_m	$f6, $f6, $f9
	sll	$f9, $f6, 5
	.loc	9 38 5	#@in 236
	xor_m	$f6, $f6, $f9
	srl_m	$f17, $f8, 8
	srl_m	$f8, $f6, 8
	.loc	9 40 12	#@in 235
	cvt_s_w	$f18, $f17
	.loc	9 40 12	#@in 236
	cvt_s_w	$f8, $f8
	lw	$8, 144($sp)
	mul_s	$f19, $f18, $8
	mul_s	$f9, $f8, $8
	lw	$8, 140($sp)
	mul_s	$8, $8, $f19
	lw	$11, 140($sp)
	mul_s	$f9, $11, $f9
	lw	$f13, 80($sp)
	sub_s	$8, $8, $f13
	sub_s	$11, $f9, $f13
	.loc	2 32 13	#@in 234
	mul_s	$f12, $8, $8
	.loc	2 32 21	#@in 234
	mul_s	$f13, $11, $11
	.loc	2 32 13	#@in 234
	add_s	$14, $f12, $f13
	lw	$f13, 80($sp)
	.loc	2 33 19	#@in 234
	c_ole_s	$f13, $14
	bc1t	.trax_main.553
	lw	$f18, 136($sp)
.trax_main.555:
	c_olt_s	$f18, $23
	lw	$f13, 80($sp)
	lw	$f24, 128($sp)
	move	$f9, $f24
	movt	$f9, $f13, $fcc0
	move	$f12, $f13
	movt	$f12, $f24, $fcc0
	lw	$f25, 28($sp)
	.loc	3 31 15	#@in 237
	mul_s	$f16, $f9, $f25
	lw	$f26, 24($sp)
	mul_s	$f19, $zero, $f26
	lw	$12, 20($sp)
	mul_s	$f13, $zero, $12
	.loc	3 31 50	#@in 237
	mul_s	$f15, $f12, $f25
	.loc	3 31 15	#@in 237
	sub_s	$f8, $f16, $f19
	.loc	3 31 38	#@in 237
	sub_s	$f4, $f13, $f15
	.loc	3 31 61	#@in 237
	mul_s	$f12, $f12, $f26
	.loc	3 31 73	#@in 237
	mul_s	$f13, $f9, $12
	.loc	3 27 67	#@in 239
	mul_s	$f17, $f8, $f8
	.loc	3 27 79	#@in 239
	mul_s	$f19, $f4, $f4
	.loc	3 31 61	#@in 237
	sub_s	$f13, $f12, $f13
	.loc	3 27 67	#@in 239
	add_s	$f14, $f17, $f19
	.loc	3 27 91	#@in 239
	mul_s	$f16, $f13, $f13
	lw	$12, 80($sp)
	sub_s	$f9, $12, $14
	.loc	3 27 67	#@in 239
	add_s	$f16, $f14, $f16
	.loc	11 58 12	#@in 240
	FPSQRT	$12, $f9
	FPINVSQRT	$f15, $f16
	lw	$27, 124($sp)
	lw	$f16, 8($sp)
	.loc	3 24 76	#@in 241
	mul_s	$f16, $f16, $27
	lw	$f19, 120($sp)
	lw	$fp, 12($sp)
	.loc	3 24 87	#@in 241
	mul_s	$fp, $fp, $f19
	lw	$15, 116($sp)
	lw	$f19, 16($sp)
	.loc	3 24 98	#@in 241
	mul_s	$f19, $f19, $15
	.loc	3 25 72	#@in 242
	mul_s	$14, $f16, $f11
	.loc	3 25 81	#@in 242
	mul_s	$24, $fp, $f11
	.loc	3 25 90	#@in 242
	mul_s	$25, $f19, $f11
	lw	$15, 44($sp)
	.loc	3 22 76	#@in 243
	add_s	$15, $15, $14
	lw	$17, 48($sp)
	.loc	3 22 87	#@in 243
	add_s	$17, $17, $24
	lw	$f27, 52($sp)
	.loc	3 22 98	#@in 243
	add_s	$f27, $f27, $25
	lw	$f3, 0($sp)
	addiu	$f3, $f3, 1
	.loc	3 25 72	#@in 244
	mul_s	$f11, $f8, $f15
	.loc	3 25 90	#@in 244
	mul_s	$f8, $f13, $f15
	.loc	3 25 81	#@in 244
	mul_s	$f9, $f4, $f15
	.loc	3 31 15	#@in 245
	mul_s	$14, $f26, $f8
	.loc	3 31 27	#@in 245
	mul_s	$24, $f25, $f9
	.loc	3 31 38	#@in 245
	mul_s	$25, $f25, $f11
	lw	$26, 20($sp)
	.loc	3 31 50	#@in 245
	mul_s	$26, $26, $f8
	.loc	3 31 15	#@in 245
	sub_s	$24, $14, $24
	.loc	3 31 38	#@in 245
	sub_s	$14, $25, $26
	lw	$1, 20($sp)
	.loc	3 31 61	#@in 245
	mul_s	$f12, $1, $f9
	.loc	3 31 73	#@in 245
	mul_s	$f13, $f26, $f11
	.loc	3 25 72	#@in 246
	mul_s	$25, $f11, $8
	.loc	3 25 72	#@in 247
	mul_s	$24, $24, $11
	.loc	3 25 81	#@in 246
	mul_s	$26, $f9, $8
	.loc	3 25 81	#@in 247
	mul_s	$27, $14, $11
	.loc	3 31 61	#@in 245
	sub_s	$f14, $f12, $f13
	.loc	3 22 76	#@in 248
	add_s	$14, $25, $24
	lw	$f9, 20($sp)
	.loc	3 25 72	#@in 249
	mul_s	$24, $f9, $12
	.loc	3 22 87	#@in 248
	add_s	$25, $26, $27
	.loc	3 25 81	#@in 249
	mul_s	$26, $f26, $12
	.loc	3 25 90	#@in 246
	mul_s	$f17, $f8, $8
	.loc	3 25 90	#@in 247
	mul_s	$8, $f14, $11
	.loc	3 22 76	#@in 250
	add_s	$f12, $14, $24
	.loc	3 22 87	#@in 250
	add_s	$f13, $25, $26
	.loc	3 22 98	#@in 248
	add_s	$8, $f17, $8
	.loc	3 25 90	#@in 249
	mul_s	$12, $f25, $12
	.loc	3 27 67	#@in 252
	mul_s	$11, $f12, $f12
	.loc	3 27 79	#@in 252
	mul_s	$14, $f13, $f13
	.loc	3 22 98	#@in 250
	add_s	$f15, $8, $12
	.loc	3 27 67	#@in 252
	add_s	$8, $11, $14
	.loc	3 27 91	#@in 252
	mul_s	$11, $f15, $f15
	.loc	3 27 67	#@in 252
	add_s	$8, $8, $11
	FPINVSQRT	$8, $8
	.loc	3 25 72	#@in 253
	mul_s	$11, $f12, $8
	sw	$11, 36($sp)
	.loc	3 25 81	#@in 253
	mul_s	$20, $f13, $8
	sw	$20, 4($sp)
	lw	$5, 112($sp)
	.loc	2 64 43
	beq	$f3, $5, .trax_main.557
	.loc	3 25 90	#@in 253
	mul_s	$3, $f15, $8
.trax_main.556:
	lw	$8, 36($sp)
	sw	$f3, 0($sp)
	sw	$f16, 8($sp)
	sw	$fp, 12($sp)
	sw	$f19, 16($sp)
	sw	$f6, 40($sp)
	sw	$15, 44($sp)
	sw	$17, 48($sp)
	sw	$f27, 52($sp)
	sw	$5, 112($sp)
	sw	$f18, 136($sp)
	sw	$f7, 156($sp)
	sw	$f28, 208($sp)
	.loc	2 64 43
	j	.trax_main.9
	sw	$f5, 212($sp)
.trax_main.557:
	lw	$2, 56($sp)
.trax_main.558:
	addiu	$2, $2, 1
	lw	$f30, 64($sp)
	.loc	3 22 76	#@in 254
	add_s	$f30, $f30, $15
	lw	$f4, 68($sp)
	.loc	3 22 87	#@in 254
	add_s	$f4, $f4, $17
	lw	$f31, 72($sp)
	lw	$f14, 96($sp)
	.loc	2 58 29
	slt	$24, $2, $f14
	beqz	$24, .trax_main.560
	.loc	3 22 98	#@in 254
	add_s	$f31, $f31, $f27
.trax_main.559:
	lw	$14, 60($sp)
	lw	$15, 324($sp)
	sw	$2, 56($sp)
	sw	$f30, 64($sp)
	sw	$f4, 68($sp)
	sw	$f31, 72($sp)
	sw	$5, 112($sp)
	sw	$f18, 136($sp)
	sw	$f7, 156($sp)
	sw	$f28, 208($sp)
	.loc	2 58 29
	j	.trax_main.6
	sw	$f5, 212($sp)
.trax_main.560:
	lw	$1, 92($sp)
.trax_main.561:
	FPINV	$9, $1
	lw	$14, 60($sp)
	lw	$f11, 88($sp)
	mul	$12, $14, $f11
	lw	$f27, 84($sp)
	.loc	3 58 13	#@in 255
	addu	$8, $f27, $12
	.loc	3 25 72	#@in 256
	mul_s	$25, $f30, $9
	.loc	3 25 81	#@in 256
	mul_s	$12, $f4, $9
	lw	$f13, 80($sp)
	FPMIN	$26, $25, $f13
	.loc	3 25 90	#@in 256
	mul_s	$9, $f31, $9
	FPMAX	$24, $26, $zero
	FPMIN	$15, $12, $f13
	.loc	3 59 5	#@in 255
	STORE	$8, $24, 0
	FPMAX	$24, $15, $zero
	FPMIN	$13, $9, $f13
	.loc	3 60 5	#@in 255
	STORE	$8, $24, 1
	FPMAX	$14, $13, $zero
	.loc	3 61 5	#@in 255
	STORE	$8, $14, 2
	.loc	2 51 59
	ATOMIC_INC	$14, $zero
	lw	$f11, 76($sp)
	sw	$14, 60($sp)
	.loc	2 51 40
	slt	$14, $14, $f11
	beqz	$14, .trax_main.564
	lw	$14, 60($sp)
.trax_main.562:
	lw	$f3, 328($sp)
	sw	$f11, 76($sp)
	sw	$f27, 84($sp)
	sw	$1, 92($sp)
	sw	$5, 112($sp)
	sw	$f18, 136($sp)
	sw	$f7, 156($sp)
	sw	$f28, 208($sp)
	j	.trax_main.3
	sw	$f5, 212($sp)
.trax_main.564:
	jr	$ra
	addiu	$sp, $sp, 1616
.TRaX_INIT:
