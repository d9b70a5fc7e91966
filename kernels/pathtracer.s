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
	.file	6 "runtime/triangle.h"
	.file	7 "runtime/bvh.h"
	.file	8 "runtime/scene.h"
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
	#@inline	9 spawn_origin 2 75 25 0
	#@inline	10 offset_coord 5 85 71 9
	#@inline	11 next_float_up 5 60 25 10
	#@inline	12 ray_frame_make 5 75 26 9
	#@inline	13 lambert 2 73 78 0
	#@inline	14 scene_occluded 8 87 12 13
	#@inline	15 bvh_any 8 53 16 14
	#@inline	16 tri_intersect_shadow 7 104 21 15
	#@inline	17 tri_test 6 255 12 16
	#@inline	18 tri_watertight 6 243 12 17
	#@inline	19 scene_closest_from_surface 2 66 69 0
	#@inline	20 scene_closest_with 8 47 99 19
	#@inline	21 no_hit 8 29 20 20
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
	#@inline	35 scene_closest_with 8 40 86 34
	#@inline	36 bvh_closest_with 8 31 9 35
	#@inline	37 ray_frame_make 7 27 26 36
	#@inline	38 v3_get 6 98 16 37
	#@inline	39 v3_get 6 104 21 37
	#@inline	40 v3_get 6 105 21 37
	#@inline	41 v3_get 6 107 12 37
	#@inline	42 v3_get 6 108 12 37
	#@inline	43 v3_get 6 109 12 37
	#@inline	44 box_accepts_ray 7 32 10 36
	#@inline	45 ray_valid 10 44 12 44
	#@inline	46 box_entry 7 32 43 36
	#@inline	47 box_interval 10 86 25 46
	#@inline	48 trax_div 6 104 12 37
	#@inline	49 trax_div 6 105 12 37
	#@inline	50 box_entry 7 39 24 36
	#@inline	51 box_interval 10 86 25 50
	#@inline	52 box_entry 7 40 24 36
	#@inline	53 box_interval 10 86 25 52
	#@inline	54 tri_closest_with 7 59 13 36
	#@inline	55 tri_test 6 264 19 54
	#@inline	56 tri_watertight 6 243 12 55
	#@inline	57 tri_edge 6 201 15 56
	#@inline	58 tri_product_error 6 145 13 57
	#@inline	59 tri_product_error 6 145 39 57
	#@inline	60 tri_edge 6 202 15 56
	#@inline	61 tri_product_error 6 145 13 60
	#@inline	62 tri_product_error 6 145 39 60
	#@inline	63 tri_edge 6 203 15 56
	#@inline	64 tri_product_error 6 145 13 63
	#@inline	65 tri_product_error 6 145 39 63
	#@inline	66 bvh_closest_with 8 31 9 20
	#@inline	67 ray_frame_make 7 27 26 66
	#@inline	68 ray_frame_make 8 33 30 20
	#@inline	69 v3_get 6 98 16 67
	#@inline	70 v3_get 6 104 21 67
	#@inline	71 v3_get 6 105 21 67
	#@inline	72 v3_get 6 107 12 67
	#@inline	73 v3_get 6 108 12 67
	#@inline	74 v3_get 6 109 12 67
	#@inline	75 box_accepts_ray 7 32 10 66
	#@inline	76 ray_valid 10 44 12 75
	#@inline	77 box_entry 7 32 43 66
	#@inline	78 box_interval 10 86 25 77
	#@inline	79 trax_div 6 104 12 67
	#@inline	80 trax_div 6 105 12 67
	#@inline	81 box_entry 7 39 24 66
	#@inline	82 box_interval 10 86 25 81
	#@inline	83 box_entry 7 40 24 66
	#@inline	84 box_interval 10 86 25 83
	#@inline	85 tri_closest_with 7 59 13 66
	#@inline	86 tri_test 6 264 19 85
	#@inline	87 tri_watertight 6 243 12 86
	#@inline	88 v3_cross 6 191 25 87
	#@inline	89 v3_dot 6 192 13 87
	#@inline	90 tri_edge 6 201 15 87
	#@inline	91 tri_product_error 6 145 13 90
	#@inline	92 tri_product_error 6 145 39 90
	#@inline	93 tri_edge 6 202 15 87
	#@inline	94 tri_edge 6 203 15 87
	#@inline	95 tri_product_error 6 145 13 93
	#@inline	96 tri_product_error 6 145 39 93
	#@inline	97 tri_product_error 6 145 13 94
	#@inline	98 tri_product_error 6 145 39 94
	#@inline	99 v3_mul 2 68 49 0
	#@inline	100 v3_add 2 68 32 0
	#@inline	101 tri_normal 2 71 46 0
	#@inline	102 tri_load 6 75 25 101
	#@inline	103 v3_load 6 64 12 102
	#@inline	104 v3_load 6 65 12 102
	#@inline	105 v3_load 6 66 12 102
	#@inline	106 v3_sub 6 76 34 101
	#@inline	107 v3_sub 6 76 54 101
	#@inline	108 v3_cross 6 76 25 101
	#@inline	109 v3_normalize 6 76 12 101
	#@inline	110 v3_dot 3 42 87 109
	#@inline	111 v3_scale 3 42 64 109
	#@inline	112 face_forward 2 71 33 0
	#@inline	113 v3_dot 5 35 81 112
	#@inline	114 v3_neg 5 35 105 112
	#@inline	115 tri_material 2 72 46 0
	#@inline	116 material_kd 2 72 34 0
	#@inline	117 v3_load 5 28 60 116
	#@inline	118 spawn_origin 8 83 42 13
	#@inline	119 ray_frame_make 5 75 26 118
	#@inline	120 v3_get 6 98 16 119
	#@inline	121 v3_get 6 104 21 119
	#@inline	122 v3_get 6 105 21 119
	#@inline	123 v3_get 6 107 12 119
	#@inline	124 v3_get 6 108 12 119
	#@inline	125 v3_get 6 109 12 119
	#@inline	126 trax_div 6 104 12 119
	#@inline	127 trax_div 6 105 12 119
	#@inline	128 tri_hit_again 5 76 24 118
	#@inline	129 tri_test 6 282 12 128
	#@inline	130 tri_watertight 6 243 12 129
	#@inline	131 tri_edge 6 201 15 130
	#@inline	132 tri_product_error 6 145 13 131
	#@inline	133 tri_product_error 6 145 39 131
	#@inline	134 tri_edge 6 202 15 130
	#@inline	135 tri_product_error 6 145 13 134
	#@inline	136 tri_product_error 6 145 39 134
	#@inline	137 tri_edge 6 203 15 130
	#@inline	138 tri_product_error 6 145 13 137
	#@inline	139 tri_product_error 6 145 39 137
	#@inline	140 tri_load 5 77 25 118
	#@inline	141 v3_load 6 64 12 140
	#@inline	142 v3_load 6 65 12 140
	#@inline	143 v3_load 6 66 12 140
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
	#@inline	159 light_position 8 83 65 13
	#@inline	160 v3_load 5 30 57 159
	#@inline	161 shadow_ray_to 8 83 28 13
	#@inline	162 v3_sub 8 71 22 161
	#@inline	163 v3_length 8 72 14 161
	#@inline	164 v3_dot 3 44 65 163
	#@inline	165 v3_scale 8 74 15 161
	#@inline	166 v3_dot 8 84 17 13
	#@inline	167 trax_sqrt 3 44 55 163
	#@inline	168 ray_frame_make 8 54 26 14
	#@inline	169 ray_frame_make 7 80 26 15
	#@inline	170 v3_get 6 98 16 169
	#@inline	171 v3_get 6 104 21 169
	#@inline	172 v3_get 6 105 21 169
	#@inline	173 v3_get 6 107 12 169
	#@inline	174 v3_get 6 108 12 169
	#@inline	175 v3_get 6 109 12 169
	#@inline	176 box_accepts_ray 7 84 10 15
	#@inline	177 ray_valid 10 44 12 176
	#@inline	178 box_entry 7 84 44 15
	#@inline	179 box_interval 10 86 25 178
	#@inline	180 trax_div 6 104 12 169
	#@inline	181 trax_div 6 105 12 169
	#@inline	182 box_entry 7 91 23 15
	#@inline	183 box_interval 10 86 25 182
	#@inline	184 box_entry 7 92 23 15
	#@inline	185 box_interval 10 86 25 184
	#@inline	186 v3_cross 6 191 25 18
	#@inline	187 v3_dot 6 192 13 18
	#@inline	188 tri_edge 6 201 15 18
	#@inline	189 tri_product_error 6 145 13 188
	#@inline	190 tri_product_error 6 145 39 188
	#@inline	191 tri_edge 6 202 15 18
	#@inline	192 tri_edge 6 203 15 18
	#@inline	193 tri_product_error 6 145 13 191
	#@inline	194 tri_product_error 6 145 39 191
	#@inline	195 tri_product_error 6 145 13 192
	#@inline	196 tri_product_error 6 145 39 192
	#@inline	197 v3_get 6 98 16 12
	#@inline	198 v3_get 6 104 21 12
	#@inline	199 v3_get 6 105 21 12
	#@inline	200 v3_get 6 107 12 12
	#@inline	201 v3_get 6 108 12 12
	#@inline	202 v3_get 6 109 12 12
	#@inline	203 trax_div 6 104 12 12
	#@inline	204 trax_div 6 105 12 12
	#@inline	205 tri_hit_again 5 76 24 9
	#@inline	206 tri_test 6 282 12 205
	#@inline	207 tri_watertight 6 243 12 206
	#@inline	208 tri_edge 6 201 15 207
	#@inline	209 tri_product_error 6 145 13 208
	#@inline	210 tri_product_error 6 145 39 208
	#@inline	211 tri_edge 6 202 15 207
	#@inline	212 tri_product_error 6 145 13 211
	#@inline	213 tri_product_error 6 145 39 211
	#@inline	214 tri_edge 6 203 15 207
	#@inline	215 tri_product_error 6 145 13 214
	#@inline	216 tri_product_error 6 145 39 214
	#@inline	217 tri_load 5 77 25 9
	#@inline	218 v3_load 6 64 12 217
	#@inline	219 v3_load 6 65 12 217
	#@inline	220 v3_load 6 66 12 217
	#@inline	221 v3_scale 5 78 22 9
	#@inline	222 v3_scale 5 78 49 9
	#@inline	223 v3_scale 5 78 76 9
	#@inline	224 offset_coord 5 85 15 9
	#@inline	225 next_float_up 5 60 25 224
	#@inline	226 next_float_down 5 60 58 224
	#@inline	227 next_float_up 5 54 56 226
	#@inline	228 offset_coord 5 85 43 9
	#@inline	229 next_float_up 5 60 25 228
	#@inline	230 next_float_down 5 60 58 228
	#@inline	231 next_float_up 5 54 56 230
	#@inline	232 next_float_down 5 60 58 10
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
	LOAD	$f5, $zero, 10
	LOAD	$f4, $zero, 11
	LOADIMM	$f3, 1065353216
	sw	$f3, 80($sp)
	LOADIMM	$12, 3
	sw	$12, 88($sp)
	.loc	3 53 57	#@in 3
	LOAD	$13, $f5, 0
	sw	$13, 252($sp)
	.loc	3 53 73	#@in 3
	LOAD	$15, $f5, 1
	sw	$15, 256($sp)
	.loc	3 53 89	#@in 3
	LOAD	$f9, $f5, 2
	sw	$f9, 260($sp)
	.loc	3 53 57	#@in 4
	LOAD	$10, $f5, 12
	sw	$10, 300($sp)
	.loc	3 53 73	#@in 4
	LOAD	$9, $f5, 13
	sw	$9, 280($sp)
	.loc	3 53 89	#@in 4
	LOAD	$9, $f5, 14
	sw	$9, 268($sp)
	.loc	3 53 57	#@in 5
	LOAD	$14, $f5, 15
	sw	$14, 304($sp)
	.loc	3 53 73	#@in 5
	LOAD	$24, $f5, 16
	sw	$24, 284($sp)
	.loc	3 53 89	#@in 5
	LOAD	$f15, $f5, 17
	sw	$f15, 272($sp)
	.loc	3 53 57	#@in 6
	LOAD	$25, $f5, 18
	sw	$25, 288($sp)
	.loc	3 53 73	#@in 6
	LOAD	$1, $f5, 19
	sw	$1, 276($sp)
	.loc	3 53 89	#@in 6
	LOAD	$f15, $f5, 20
	sw	$f15, 264($sp)
	.loc	3 53 57	#@in 8
	LOAD	$f17, $f4, 0
	sw	$f17, 108($sp)
	.loc	3 53 73	#@in 8
	LOAD	$3, $f4, 1
	sw	$3, 104($sp)
	.loc	3 53 89	#@in 8
	LOAD	$f16, $f4, 2
	sw	$f16, 100($sp)
	.loc	2 51 20
	ATOMIC_INC	$f14, $zero
	sw	$f14, 60($sp)
	LOAD	$9, $zero, 1
	sw	$9, 332($sp)
	LOAD	$8, $zero, 4
	LOAD	$f1, $zero, 17
	sw	$f1, 96($sp)
	LOAD	$4, $zero, 16
	sw	$4, 112($sp)
	LOAD	$f25, $zero, 2
	sw	$f25, 308($sp)
	LOAD	$9, $zero, 5
	sw	$9, 292($sp)
	LOAD	$2, $zero, 8
	LOAD	$f0, $zero, 9
	sw	$f0, 236($sp)
	LOAD	$fp, $zero, 12
	sw	$fp, 232($sp)
	LOAD	$f23, $zero, 7
	lw	$9, 332($sp)
	sw	$f23, 84($sp)
	.loc	2 51 40
	mul	$f19, $9, $8
	sw	$f19, 76($sp)
	LOADIMM	$5, 2139095040
	LOADIMM	$f22, 0
	sw	$f22, 128($sp)
	LOADIMM	$f21, 1056964608
	sw	$f21, 136($sp)
	LOADIMM	$f2, 1073741824
	sw	$f2, 140($sp)
	LOADIMM	$23, 864026624
	sw	$23, 144($sp)
	LOADIMM	$f5, 1
	sw	$f5, 148($sp)
	LOADIMM	$f10, 528482304
	sw	$f10, 152($sp)
	LOADIMM	$20, 864026625
	sw	$20, 156($sp)
	.loc	5 49 21	#@in 11
	LOADIMM	$f8, 2147483647
	LOADIMM	$f18, 1602224128
	sw	$f18, 160($sp)
	.loc	5 47 13	#@in 11
	LOADIMM	$16, 226492416
	sw	$16, 164($sp)
	.loc	5 45 13	#@in 11
	LOADIMM	$6, 16777216
	sw	$6, 168($sp)
	LOADIMM	$f6, 887095302
	sw	$f6, 176($sp)
	LOADIMM	$18, 1166018560
	.loc	2 51 40
	slt	$10, $f14, $f19
	.loc	6 97 12	#@in 12
	LOADIMM	$8, 2
	sw	$8, 188($sp)
	.loc	2 50 34
	cvt_s_w	$7, $f1
	sw	$7, 92($sp)
	LOADIMM	$19, 1065353219
	.loc	6 227 25	#@in 18
	LOADIMM	$f24, 1077936128
	sw	$f24, 212($sp)
	.loc	6 53 21	#@in 18
	LOADIMM	$21, 876609538
	.loc	6 54 21	#@in 18
	LOADIMM	$22, 882900995
	.loc	6 52 21	#@in 18
	LOADIMM	$f2, 872415233
	sw	$f2, 216($sp)
	LOADIMM	$12, 11
	sw	$12, 220($sp)
	LOADIMM	$f20, 5
	sw	$f20, 224($sp)
	LOADIMM	$17, 4
	sw	$17, 228($sp)
	LOADIMM	$26, 25
	sw	$26, 240($sp)
	LOADIMM	$f26, -2073254261
	sw	$f26, 316($sp)
	LOADIMM	$f27, 2146121005
	sw	$f27, 320($sp)
	LOADIMM	$f28, 6271
	sw	$f28, 324($sp)
	LOADIMM	$f13, 9781
	.loc	2 51 40
	beqz	$10, .trax_main.551
	sw	$f13, 328($sp)
.trax_main.1:
	lw	$9, 332($sp)
	lw	$f14, 60($sp)
.trax_main.3:
	.loc	2 52 17
	div	$zero, $f14, $9
	lw	$f5, 148($sp)
	.loc	4 27 13	#@in 21
	negu	$f9, $f5
	sw	$f9, 244($sp)
	.loc	2 52 17
	mfhi	$f1
	.loc	2 52 33
	mflo	$f2
	.loc	4 70 17	#@in 22
	cvt_s_w	$15, $f1
	sw	$15, 312($sp)
	.loc	4 71 17	#@in 22
	cvt_s_w	$f13, $f2
	lw	$f1, 96($sp)
	.loc	2 58 29
	blez	$f1, .trax_main.5
	sw	$f13, 296($sp)
.trax_main.4:
	lw	$11, 328($sp)
	lw	$f14, 60($sp)
	lw	$at, 128($sp)
	sw	$at, 56($sp)
	sw	$at, 64($sp)
	sw	$at, 68($sp)
	j	.trax_main.6
	sw	$at, 72($sp)
.trax_main.5:
	lw	$27, 112($sp)
	lw	$7, 92($sp)
	lw	$f1, 128($sp)
	lw	$f2, 216($sp)
	lw	$f4, 156($sp)
	lw	$f21, 136($sp)
	lw	$f24, 212($sp)
	lw	$f30, 128($sp)
	j	.trax_main.548
	lw	$f31, 128($sp)
.trax_main.6:
	mul	$f3, $f14, $11
	lw	$26, 56($sp)
	lw	$f28, 324($sp)
	sw	$11, 328($sp)
	mul	$f5, $26, $f28
	.loc	9 28 20	#@in 23
	addu	$f4, $f3, $f5
	addiu	$f3, $f4, 1
	srl_m	$f5, $f3, 16
	.loc	9 17 5	#@in 24
	xor_m	$f3, $f3, $f5
	lw	$f27, 320($sp)
	mul	$f2, $f3, $f27
	srl_m	$f4, $f2, 15
	.loc	9 19 5	#@in 24
	xor_m	$f2, $f2, $f4
	lw	$f26, 316($sp)
	mul	$f1, $f2, $f26
	srl_m	$f3, $f1, 16
	.loc	9 21 5	#@in 24
	xor_m	$f2, $f1, $f3
	ori	$f1, $f2, 1
	sll	$f3, $f1, 13
	.loc	9 36 5	#@in 25
	xor_m	$f1, $f1, $f3
	srl_m	$f3, $f1, 17
	.loc	9 37 5	#@in 25
	xor_m	$f1, $f1, $f3
	sll	$f3, $f1, 5
	.loc	9 38 5	#@in 25
	xor_m	$25, $f1, $f3
	sll	$27, $25, 13
	.loc	9 36 5	#@in 26
	xor_m	$26, $25, $27
	srl_m	$27, $26, 17
	.loc	9 37 5	#@in 26
	xor_m	$26, $26, $27
	srl_m	$f7, $25, 8
	sll	$1, $26, 5
	.loc	9 40 12	#@in 25
	cvt_s_w	$f9, $f7
	.loc	9 38 5	#@in 26
	xor_m	$f3, $26, $1
	lw	$23, 144($sp)
	sw	$f3, 40($sp)
	mul_s	$f9, $f9, $23
	srl_m	$3, $f3, 8
	.loc	9 40 12	#@in 26
	cvt_s_w	$3, $3
	lw	$15, 312($sp)
	.loc	4 70 17	#@in 22
	add_s	$f10, $15, $f9
	mul_s	$4, $3, $23
	lw	$8, 140($sp)
	mul_s	$f10, $f10, $8
	lw	$f13, 296($sp)
	.loc	4 71 17	#@in 22
	add_s	$4, $f13, $4
	lw	$f25, 308($sp)
	mul_s	$f11, $f10, $f25
	mul_s	$4, $4, $8
	lw	$f9, 80($sp)
	sub_s	$11, $f11, $f9
	lw	$9, 292($sp)
	.loc	4 71 16	#@in 22
	mul_s	$6, $4, $9
	lw	$14, 304($sp)
	.loc	3 25 72	#@in 27
	mul_s	$f13, $14, $11
	sub_s	$12, $6, $f9
	lw	$24, 284($sp)
	.loc	3 25 81	#@in 27
	mul_s	$3, $24, $11
	lw	$10, 300($sp)
	.loc	3 22 76	#@in 28
	add_s	$6, $10, $f13
	lw	$25, 288($sp)
	.loc	3 25 72	#@in 29
	mul_s	$f0, $25, $12
	lw	$9, 280($sp)
	.loc	3 22 87	#@in 28
	add_s	$3, $9, $3
	lw	$1, 276($sp)
	.loc	3 25 81	#@in 29
	mul_s	$4, $1, $12
	lw	$f15, 272($sp)
	.loc	3 25 90	#@in 27
	mul_s	$26, $f15, $11
	.loc	3 22 76	#@in 30
	add_s	$10, $6, $f0
	.loc	3 22 87	#@in 30
	add_s	$11, $3, $4
	lw	$9, 268($sp)
	.loc	3 22 98	#@in 28
	add_s	$24, $9, $26
	lw	$f15, 264($sp)
	.loc	3 25 90	#@in 29
	mul_s	$26, $f15, $12
	.loc	3 27 67	#@in 32
	mul_s	$7, $10, $10
	.loc	3 27 79	#@in 32
	mul_s	$f1, $11, $11
	.loc	3 22 98	#@in 30
	add_s	$13, $24, $26
	.loc	3 27 67	#@in 32
	add_s	$27, $7, $f1
	.loc	3 27 91	#@in 32
	mul_s	$3, $13, $13
	c_ole_s	$zero, $5
	.loc	3 27 67	#@in 32
	add_s	$3, $27, $3
	lw	$f5, 148($sp)
	move	$4, $f5
	movf	$4, $zero, $fcc0
	sw	$4, 248($sp)
	FPINVSQRT	$1, $3
	.loc	3 25 72	#@in 33
	mul_s	$f22, $10, $1
	sw	$f22, 36($sp)
	.loc	3 25 81	#@in 33
	mul_s	$20, $11, $1
	sw	$20, 4($sp)
	.loc	3 25 90	#@in 33
	mul_s	$13, $13, $1
	lw	$27, 112($sp)
	.loc	2 64 43
	blez	$27, .trax_main.8
	sw	$13, 184($sp)
.trax_main.7:
	sw	$27, 112($sp)
	lw	$9, 252($sp)
	lw	$10, 256($sp)
	lw	$14, 260($sp)
	lw	$24, 36($sp)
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
	sw	$27, 112($sp)
	lw	$26, 56($sp)
	lw	$f2, 216($sp)
	lw	$f4, 156($sp)
	lw	$f14, 128($sp)
	lw	$17, 128($sp)
	lw	$f21, 136($sp)
	lw	$f23, 128($sp)
	j	.trax_main.545
	lw	$f24, 212($sp)
.trax_main.9:
	and_m	$f6, $24, $f8
	lw	$20, 4($sp)
	lw	$f11, 0($sp)
	.loc	2 66 32
	bnez	$f11, .trax_main.109
	and_m	$f10, $20, $f8
.trax_main.10:
	sw	$f11, 0($sp)
	.loc	6 95 12	#@in 37
	c_ole_s	$f10, $f6
	bc1f	.trax_main.15
	lw	$8, 184($sp)
.trax_main.12:
	lw	$f19, 184($sp)
	and_m	$8, $f19, $f8
	c_ole_s	$8, $f6
	bc1f	.trax_main.14
	lw	$8, 188($sp)
.trax_main.13:
	j	.trax_main.16
	lw	$13, 128($sp)
.trax_main.14:
	lw	$8, 184($sp)
.trax_main.15:
	and_m	$8, $8, $f8
	c_ole_s	$8, $f10
	lw	$8, 188($sp)
	lw	$f5, 148($sp)
	move	$13, $8
	movt	$13, $f5, $fcc0
.trax_main.16:
	.loc	6 96 12	#@in 37
	bne	$13, $8, .trax_main.18.d
	addiu	$8, $13, 1
.trax_main.17:
	lw	$8, 128($sp)
	j	.trax_main.19
	lw	$11, 188($sp)
.trax_main.18:
	addiu	$8, $13, 1
.trax_main.18.d:
	lw	$11, 188($sp)
.trax_main.19:
	lw	$11, 188($sp)
	.loc	6 97 12	#@in 37
	beq	$8, $11, .trax_main.22
	lw	$15, 128($sp)
.trax_main.21:
	addiu	$15, $8, 1
.trax_main.22:
	.loc	6 89 59	#@in 38
	beqz	$13, .trax_main.25
	move	$11, $24
.trax_main.24:
	xori	$25, $13, 1
	lw	$11, 184($sp)
	lw	$20, 4($sp)
	movz	$11, $20, $25
.trax_main.25:
	c_olt_s	$11, $zero
	move	$26, $8
	movt	$26, $15, $fcc0
	.loc	6 89 59	#@in 39
	beqz	$26, .trax_main.28
	move	$6, $24
.trax_main.27:
	xori	$3, $26, 1
	lw	$25, 184($sp)
	lw	$20, 4($sp)
	move	$6, $25
	movz	$6, $20, $3
.trax_main.28:
	c_olt_s	$11, $zero
	movt	$15, $8, $fcc0
	.loc	6 89 59	#@in 40
	beqz	$15, .trax_main.31
	move	$f3, $24
.trax_main.30:
	xori	$7, $15, 1
	lw	$3, 184($sp)
	lw	$20, 4($sp)
	move	$f3, $3
	movz	$f3, $20, $7
.trax_main.31:
	.loc	6 89 59	#@in 41
	beqz	$26, .trax_main.34
	move	$f7, $9
.trax_main.33:
	xori	$f2, $26, 1
	move	$f7, $14
	movz	$f7, $10, $f2
.trax_main.34:
	.loc	6 89 59	#@in 42
	beqz	$15, .trax_main.37
	move	$f11, $9
.trax_main.36:
	xori	$f5, $15, 1
	move	$f11, $14
	movz	$f11, $10, $f5
.trax_main.37:
	.loc	6 89 59	#@in 43
	beqz	$13, .trax_main.40
	move	$f17, $9
.trax_main.39:
	xori	$f9, $13, 1
	move	$f17, $14
	movz	$f17, $10, $f9
.trax_main.40:
	sub_s	$f9, $9, $9
	sub_s	$f13, $10, $10
	sub_s	$f12, $14, $14
	add_s	$f13, $f9, $f13
	sub_s	$f9, $24, $24
	add_s	$f13, $f13, $f12
	lw	$8, 4($sp)
	lw	$20, 4($sp)
	sub_s	$f12, $20, $8
	add_s	$f9, $f13, $f9
	lw	$8, 184($sp)
	lw	$12, 184($sp)
	sub_s	$f13, $8, $12
	add_s	$f9, $f9, $f12
	add_s	$f9, $f9, $f13
	.loc	10 32 12	#@in 45
	c_eq_s	$f9, $zero
	bc1t	.trax_main.42
	sw	$24, 36($sp)
.trax_main.41:
	lw	$8, 128($sp)
	lw	$4, 248($sp)
	j	.trax_main.43
	lw	$f22, 128($sp)
.trax_main.42:
	add_s	$f9, $f6, $f10
	lw	$8, 184($sp)
	and_m	$f10, $8, $f8
	add_s	$f9, $f9, $f10
	c_olt_s	$zero, $f9
	lw	$f5, 148($sp)
	move	$8, $f5
	movf	$8, $zero, $fcc0
	lw	$4, 248($sp)
	lw	$f22, 128($sp)
.trax_main.43:
	move	$f10, $4
	movz	$f10, $f22, $8
	sw	$f22, 128($sp)
	.loc	7 32 10	#@in 36
	bnez	$f10, .trax_main.45
	sw	$4, 248($sp)
.trax_main.44:
	move	$11, $5
	lw	$f2, 216($sp)
	lw	$f24, 212($sp)
	j	.trax_main.212
	lw	$f25, 244($sp)
.trax_main.45:
	lw	$24, 36($sp)
	FPINV	$27, $24
	lw	$20, 4($sp)
	FPINV	$3, $20
	lw	$8, 184($sp)
	FPINV	$7, $8
	c_olt_s	$27, $zero
	lw	$f22, 128($sp)
	lw	$f31, 88($sp)
	move	$4, $f22
	movt	$4, $f31, $fcc0
	c_olt_s	$3, $zero
	move	$f0, $f22
	movt	$f0, $f31, $fcc0
	subu	$f1, $f31, $4
	c_olt_s	$7, $zero
	addu	$8, $2, $f1
	lw	$f20, 228($sp)
	subu	$f6, $f20, $f0
	move	$f12, $f22
	movt	$f12, $f31, $fcc0
	.loc	10 71 59	#@in 47
	LOAD	$f5, $8, 0
	addu	$12, $2, $f6
	lw	$8, 224($sp)
	subu	$f4, $8, $f12
	addu	$8, $2, $4
	.loc	10 72 63	#@in 47
	LOAD	$f9, $12, 0
	addu	$12, $2, $f4
	.loc	10 71 17	#@in 47
	LOAD	$24, $8, 0
	addu	$8, $2, $f0
	.loc	10 73 63	#@in 47
	LOAD	$f15, $12, 0
	.loc	10 72 17	#@in 47
	LOAD	$12, $8, 1
	addu	$8, $2, $f12
	.loc	10 73 17	#@in 47
	LOAD	$8, $8, 2
	.loc	10 71 59	#@in 47
	sub_s	$f13, $f5, $9
	.loc	10 72 63	#@in 47
	sub_s	$f16, $f9, $10
	.loc	10 71 17	#@in 47
	sub_s	$24, $24, $9
	.loc	10 73 63	#@in 47
	sub_s	$25, $f15, $14
	.loc	10 71 58	#@in 47
	mul_s	$f15, $f13, $27
	.loc	10 72 17	#@in 47
	sub_s	$12, $12, $10
	.loc	10 72 62	#@in 47
	mul_s	$f2, $f16, $3
	.loc	10 73 17	#@in 47
	sub_s	$8, $8, $14
	.loc	10 71 16	#@in 47
	mul_s	$24, $24, $27
	.loc	10 73 62	#@in 47
	mul_s	$25, $25, $7
	mul_s	$f5, $f15, $19
	.loc	10 72 16	#@in 47
	mul_s	$12, $12, $3
	mul_s	$f2, $f2, $19
	.loc	10 73 16	#@in 47
	mul_s	$8, $8, $7
	FPMAX	$1, $24, $zero
	mul_s	$24, $25, $19
	FPMIN	$25, $f5, $5
	.loc	10 75 20	#@in 47
	FPMAX	$12, $12, $1
	.loc	10 76 20	#@in 47
	FPMIN	$25, $f2, $25
	.loc	10 75 12	#@in 47
	FPMAX	$8, $8, $12
	.loc	10 76 12	#@in 47
	FPMIN	$12, $24, $25
	.loc	10 87 12	#@in 46
	c_ole_s	$8, $12
	bc1t	.trax_main.47.d
	.loc	4 10 17	#@in 36
	c_ole_s	$5, $8
.trax_main.46:
	move	$11, $5
	lw	$f2, 216($sp)
	lw	$f24, 212($sp)
	lw	$f25, 244($sp)
	.loc	10 87 12	#@in 46
	j	.trax_main.212
	sw	$f31, 88($sp)
.trax_main.47:
	.loc	4 10 17	#@in 36
	c_ole_s	$5, $8
.trax_main.47.d:
	bc1f	.trax_main.49
	lw	$f2, 216($sp)
.trax_main.48:
	move	$11, $5
	lw	$f24, 212($sp)
	lw	$f25, 244($sp)
	j	.trax_main.212
	sw	$f31, 88($sp)
.trax_main.49:
	.loc	11 48 12	#@in 48
	div_s	$f10, $6, $11
	.loc	11 48 12	#@in 49
	div_s	$f13, $f3, $11
	FPINV	$f14, $11
	.loc	7 27 26	#@in 36
	addiu	$f15, $sp, 336
	addiu	$f16, $sp, 592
	move	$11, $5
	lw	$12, 128($sp)
	lw	$f18, 128($sp)
	lw	$f25, 244($sp)
.trax_main.50:
	sll	$8, $12, 3
.trax_main.50.d:
	.loc	7 35 20	#@in 36
	addu	$12, $2, $8
	.loc	7 36 21	#@in 36
	LOAD	$8, $12, 6
	.loc	7 38 21	#@in 36
	bgez	$8, .trax_main.58
	.loc	7 37 21	#@in 36
	LOAD	$f19, $12, 7
.trax_main.51:
	sll	$12, $f19, 3
	.loc	7 39 42	#@in 36
	addu	$12, $2, $12
	.loc	10 71 59	#@in 51
	addu	$25, $12, $f1
	LOAD	$8, $25, 0
	.loc	10 72 63	#@in 51
	addu	$6, $12, $f6
	.loc	10 71 17	#@in 51
	addu	$24, $12, $4
	.loc	10 72 63	#@in 51
	LOAD	$23, $6, 0
	.loc	10 73 63	#@in 51
	addu	$f20, $12, $f4
	.loc	10 71 17	#@in 51
	LOAD	$f9, $24, 0
	addu	$fp, $12, $f0
	.loc	10 73 63	#@in 51
	LOAD	$f22, $f20, 0
	.loc	10 71 59	#@in 53
	LOAD	$17, $25, 8
	.loc	10 72 17	#@in 51
	LOAD	$f5, $fp, 1
	addu	$25, $12, $f12
	.loc	10 72 63	#@in 53
	LOAD	$16, $6, 8
	.loc	10 73 17	#@in 51
	LOAD	$f3, $25, 2
	.loc	10 71 17	#@in 53
	LOAD	$24, $24, 8
	.loc	10 73 63	#@in 53
	LOAD	$6, $f20, 8
	.loc	10 71 59	#@in 51
	sub_s	$f23, $8, $9
	.loc	10 72 17	#@in 53
	LOAD	$12, $fp, 9
	.loc	10 72 63	#@in 51
	sub_s	$f28, $23, $10
	.loc	10 73 17	#@in 53
	LOAD	$8, $25, 10
	.loc	10 71 17	#@in 51
	sub_s	$25, $f9, $9
	.loc	10 73 63	#@in 51
	sub_s	$f2, $f22, $14
	.loc	10 71 58	#@in 51
	mul_s	$f9, $f23, $27
	sub_s	$f23, $17, $9
	.loc	10 72 17	#@in 51
	sub_s	$f21, $f5, $10
	.loc	10 72 62	#@in 51
	mul_s	$f22, $f28, $3
	sub_s	$23, $16, $10
	.loc	10 73 17	#@in 51
	sub_s	$f3, $f3, $14
	.loc	10 71 16	#@in 51
	mul_s	$17, $25, $27
	.loc	10 73 62	#@in 51
	mul_s	$fp, $f2, $7
	mul_s	$f20, $f9, $19
	sub_s	$f5, $24, $9
	sub_s	$f9, $6, $14
	mul_s	$16, $f23, $27
	.loc	10 72 16	#@in 51
	mul_s	$6, $f21, $3
	mul_s	$24, $f22, $19
	sub_s	$12, $12, $10
	mul_s	$23, $23, $3
	.loc	10 73 16	#@in 51
	mul_s	$f3, $f3, $7
	FPMAX	$25, $17, $zero
	mul_s	$17, $fp, $19
	.loc	10 76 28	#@in 51
	FPMIN	$f2, $f20, $11
	sub_s	$fp, $8, $14
	mul_s	$f5, $f5, $27
	mul_s	$f9, $f9, $7
	mul_s	$f20, $16, $19
	.loc	10 75 20	#@in 51
	FPMAX	$8, $6, $25
	.loc	10 76 20	#@in 51
	FPMIN	$6, $24, $f2
	mul_s	$12, $12, $3
	mul_s	$24, $23, $19
	.loc	10 75 12	#@in 51
	FPMAX	$8, $f3, $8
	.loc	10 76 12	#@in 51
	FPMIN	$f2, $17, $6
	mul_s	$25, $fp, $7
	FPMAX	$f3, $f5, $zero
	mul_s	$6, $f9, $19
	FPMIN	$f5, $f20, $11
	c_ole_s	$8, $f2
	FPMAX	$1, $12, $f3
	FPMIN	$12, $24, $f5
	movf	$8, $5, $fcc0
	FPMAX	$24, $25, $1
	FPMIN	$12, $6, $12
	c_ole_s	$24, $12
	movf	$24, $5, $fcc0
	.loc	4 10 17	#@in 36
	c_olt_s	$8, $5
	bc1f	.trax_main.55
	addiu	$12, $f19, 1
.trax_main.52:
	c_olt_s	$24, $5
	bc1t	.trax_main.54.d
	c_ole_s	$8, $24
.trax_main.53:
	j	.trax_main.50
	move	$12, $f19
.trax_main.54:
	c_ole_s	$8, $24
.trax_main.54.d:
	sll	$25, $f18, 2
	move	$1, $f19
	movt	$1, $12, $fcc0
	.loc	7 44 17	#@in 36
	addu	$6, $f15, $25
	sw	$1, 0($6)
	movt	$8, $24, $fcc0
	.loc	7 45 17	#@in 36
	addu	$24, $f16, $25
	sw	$8, 0($24)
	movt	$12, $f19, $fcc0
	.loc	7 47 17	#@in 36
	j	.trax_main.50
	addiu	$f18, $f18, 1
.trax_main.55:
	.loc	4 10 17	#@in 36
	c_olt_s	$24, $5
	bc1t	.trax_main.50.d
	sll	$8, $12, 3
.trax_main.57:
	j	.trax_main.104
	lw	$f30, 220($sp)
.trax_main.58:
	lw	$f30, 220($sp)
	mul	$6, $8, $f30
	addu	$6, $f19, $6
	.loc	6 262 25	#@in 54
	blez	$8, .trax_main.104
	addiu	$16, $6, -11
.trax_main.61:
	.loc	6 184 46	#@in 56
	addu	$f5, $f19, $13
	.loc	6 186 57	#@in 56
	LOAD	$25, $f5, 3
	.loc	6 187 57	#@in 56
	LOAD	$6, $f5, 6
	.loc	6 184 14	#@in 56
	addu	$f9, $f19, $26
	.loc	6 184 30	#@in 56
	addu	$8, $f19, $15
	.loc	6 186 17	#@in 56
	LOAD	$24, $f9, 3
	.loc	6 186 37	#@in 56
	LOAD	$17, $8, 3
	.loc	6 187 17	#@in 56
	LOAD	$f2, $f9, 6
	.loc	6 187 37	#@in 56
	LOAD	$20, $8, 6
	.loc	6 197 52	#@in 56
	sub_s	$f26, $6, $f17
	.loc	6 196 52	#@in 56
	sub_s	$12, $25, $f17
	.loc	6 197 16	#@in 56
	sub_s	$f2, $f2, $f7
	.loc	6 200 21	#@in 56
	mul_s	$f3, $f10, $f26
	.loc	6 196 34	#@in 56
	sub_s	$6, $17, $f11
	.loc	6 199 43	#@in 56
	mul_s	$25, $f13, $12
	.loc	6 197 34	#@in 56
	sub_s	$20, $20, $f11
	.loc	6 200 43	#@in 56
	mul_s	$23, $f13, $f26
	.loc	6 196 16	#@in 56
	sub_s	$24, $24, $f7
	.loc	6 199 21	#@in 56
	mul_s	$fp, $f10, $12
	.loc	6 200 16	#@in 56
	sub_s	$17, $f2, $f3
	.loc	6 199 38	#@in 56
	sub_s	$6, $6, $25
	.loc	6 200 38	#@in 56
	sub_s	$23, $20, $23
	.loc	6 199 16	#@in 56
	sub_s	$f3, $24, $fp
	.loc	6 185 17	#@in 56
	LOAD	$fp, $f9, 0
	.loc	6 185 37	#@in 56
	LOAD	$f9, $8, 0
	.loc	6 185 57	#@in 56
	LOAD	$24, $f5, 0
	.loc	6 143 15	#@in 57
	mul_s	$f20, $17, $6
	.loc	6 143 23	#@in 57
	mul_s	$f5, $23, $f3
	.loc	6 143 15	#@in 57
	sub_s	$8, $f20, $f5
	.loc	6 144 23	#@in 57
	c_eq_s	$8, $zero
	bc1f	.trax_main.64
	nop
.trax_main.63:
	.loc	6 133 16	#@in 58
	mul_s	$8, $18, $17
	.loc	6 133 34	#@in 58
	mul_s	$25, $18, $6
	.loc	6 133 16	#@in 59
	mul_s	$f2, $18, $23
	.loc	6 133 34	#@in 59
	mul_s	$20, $18, $f3
	.loc	6 134 22	#@in 58
	sub_s	$f21, $8, $17
	.loc	6 134 42	#@in 58
	sub_s	$f22, $25, $6
	.loc	6 134 22	#@in 59
	sub_s	$f23, $f2, $23
	.loc	6 134 42	#@in 59
	sub_s	$f24, $20, $f3
	.loc	6 134 16	#@in 58
	sub_s	$8, $8, $f21
	.loc	6 134 36	#@in 58
	sub_s	$25, $25, $f22
	.loc	6 134 16	#@in 59
	sub_s	$f21, $f2, $f23
	.loc	6 134 36	#@in 59
	sub_s	$f28, $20, $f24
	.loc	6 135 16	#@in 58
	sub_s	$f22, $17, $8
	.loc	6 136 29	#@in 58
	mul_s	$f2, $8, $25
	.loc	6 135 16	#@in 59
	sub_s	$f23, $23, $f21
	.loc	6 136 29	#@in 59
	mul_s	$f24, $f21, $f28
	.loc	6 135 29	#@in 58
	sub_s	$f27, $6, $25
	.loc	6 136 25	#@in 58
	sub_s	$20, $f20, $f2
	.loc	6 136 40	#@in 58
	mul_s	$25, $f22, $25
	.loc	6 135 29	#@in 59
	sub_s	$f2, $f3, $f28
	.loc	6 136 25	#@in 59
	sub_s	$f5, $f5, $f24
	.loc	6 136 40	#@in 59
	mul_s	$1, $f23, $f28
	.loc	6 136 24	#@in 58
	sub_s	$25, $20, $25
	.loc	6 136 51	#@in 58
	mul_s	$8, $8, $f27
	.loc	6 136 24	#@in 59
	sub_s	$f5, $f5, $1
	.loc	6 136 51	#@in 59
	mul_s	$f20, $f21, $f2
	.loc	6 136 12	#@in 58
	mul_s	$20, $f22, $f27
	.loc	6 136 23	#@in 58
	sub_s	$8, $25, $8
	.loc	6 136 12	#@in 59
	mul_s	$25, $f23, $f2
	.loc	6 136 23	#@in 59
	sub_s	$1, $f5, $f20
	.loc	6 136 12	#@in 58
	sub_s	$f5, $20, $8
	.loc	6 136 12	#@in 59
	sub_s	$8, $25, $1
	.loc	6 145 13	#@in 57
	sub_s	$8, $f5, $8
.trax_main.64:
	.loc	6 195 52	#@in 56
	sub_s	$24, $24, $f17
	.loc	6 195 16	#@in 56
	sub_s	$f5, $fp, $f7
	.loc	6 198 21	#@in 56
	mul_s	$25, $f10, $24
	.loc	6 195 34	#@in 56
	sub_s	$f2, $f9, $f11
	.loc	6 198 43	#@in 56
	mul_s	$f9, $f13, $24
	.loc	6 198 16	#@in 56
	sub_s	$fp, $f5, $25
	.loc	6 198 38	#@in 56
	sub_s	$f20, $f2, $f9
	.loc	6 143 15	#@in 60
	mul_s	$f21, $fp, $23
	.loc	6 143 23	#@in 60
	mul_s	$f5, $f20, $17
	.loc	6 143 15	#@in 60
	sub_s	$f9, $f21, $f5
	.loc	6 144 23	#@in 60
	c_eq_s	$f9, $zero
	bc1f	.trax_main.67
	nop
.trax_main.66:
	.loc	6 133 16	#@in 61
	mul_s	$f9, $18, $fp
	mul_s	$25, $18, $23
	.loc	6 133 16	#@in 62
	mul_s	$f2, $18, $f20
	mul_s	$20, $18, $17
	.loc	6 134 22	#@in 61
	sub_s	$f22, $f9, $fp
	sub_s	$f23, $25, $23
	.loc	6 134 22	#@in 62
	sub_s	$f24, $f2, $f20
	sub_s	$f27, $20, $17
	.loc	6 134 16	#@in 61
	sub_s	$f9, $f9, $f22
	sub_s	$25, $25, $f23
	.loc	6 134 16	#@in 62
	sub_s	$f22, $f2, $f24
	sub_s	$f28, $20, $f27
	.loc	6 135 16	#@in 61
	sub_s	$f23, $fp, $f9
	.loc	6 136 29	#@in 61
	mul_s	$f2, $f9, $25
	.loc	6 135 16	#@in 62
	sub_s	$f27, $f20, $f22
	.loc	6 136 29	#@in 62
	mul_s	$f24, $f22, $f28
	sub_s	$23, $23, $25
	.loc	6 136 25	#@in 61
	sub_s	$20, $f21, $f2
	.loc	6 136 40	#@in 61
	mul_s	$25, $f23, $25
	sub_s	$f2, $17, $f28
	.loc	6 136 25	#@in 62
	sub_s	$f5, $f5, $f24
	.loc	6 136 40	#@in 62
	mul_s	$1, $f27, $f28
	.loc	6 136 24	#@in 61
	sub_s	$25, $20, $25
	.loc	6 136 51	#@in 61
	mul_s	$f9, $f9, $23
	.loc	6 136 24	#@in 62
	sub_s	$f5, $f5, $1
	.loc	6 136 51	#@in 62
	mul_s	$20, $f22, $f2
	.loc	6 136 12	#@in 61
	mul_s	$17, $f23, $23
	.loc	6 136 23	#@in 61
	sub_s	$25, $25, $f9
	.loc	6 136 12	#@in 62
	mul_s	$f9, $f27, $f2
	.loc	6 136 23	#@in 62
	sub_s	$1, $f5, $20
	.loc	6 136 12	#@in 61
	sub_s	$f5, $17, $25
	.loc	6 136 12	#@in 62
	sub_s	$f9, $f9, $1
	.loc	6 145 13	#@in 60
	sub_s	$f9, $f5, $f9
.trax_main.67:
	.loc	6 143 15	#@in 63
	mul_s	$23, $f3, $f20
	.loc	6 143 23	#@in 63
	mul_s	$f5, $6, $fp
	.loc	6 143 15	#@in 63
	sub_s	$17, $23, $f5
	.loc	6 144 23	#@in 63
	c_eq_s	$17, $zero
	bc1f	.trax_main.70.d
	.loc	6 204 14	#@in 56
	c_olt_s	$8, $zero
.trax_main.69:
	mul_s	$25, $18, $f3
	mul_s	$f2, $18, $f20
	mul_s	$20, $18, $6
	mul_s	$f22, $18, $fp
	sub_s	$17, $25, $f3
	sub_s	$f21, $f2, $f20
	sub_s	$f23, $20, $6
	sub_s	$f24, $f22, $fp
	sub_s	$17, $25, $17
	sub_s	$25, $f2, $f21
	sub_s	$f21, $20, $f23
	sub_s	$f22, $f22, $f24
	sub_s	$f3, $f3, $17
	.loc	6 136 29	#@in 64
	mul_s	$f2, $17, $25
	sub_s	$6, $6, $f21
	.loc	6 136 29	#@in 65
	mul_s	$f23, $f21, $f22
	sub_s	$f20, $f20, $25
	.loc	6 136 25	#@in 64
	sub_s	$20, $23, $f2
	.loc	6 136 40	#@in 64
	mul_s	$25, $f3, $25
	sub_s	$f2, $fp, $f22
	.loc	6 136 25	#@in 65
	sub_s	$f5, $f5, $f23
	.loc	6 136 40	#@in 65
	mul_s	$1, $6, $f22
	.loc	6 136 24	#@in 64
	sub_s	$25, $20, $25
	.loc	6 136 51	#@in 64
	mul_s	$17, $17, $f20
	.loc	6 136 24	#@in 65
	sub_s	$f5, $f5, $1
	.loc	6 136 51	#@in 65
	mul_s	$20, $f21, $f2
	.loc	6 136 12	#@in 64
	mul_s	$f3, $f3, $f20
	.loc	6 136 23	#@in 64
	sub_s	$25, $25, $17
	.loc	6 136 12	#@in 65
	mul_s	$1, $6, $f2
	.loc	6 136 23	#@in 65
	sub_s	$f5, $f5, $20
	.loc	6 136 12	#@in 64
	sub_s	$f3, $f3, $25
	.loc	6 136 12	#@in 65
	sub_s	$f5, $1, $f5
	.loc	6 145 13	#@in 63
	sub_s	$17, $f3, $f5
.trax_main.70:
	.loc	6 204 14	#@in 56
	c_olt_s	$8, $zero
.trax_main.70.d:
	bc1t	.trax_main.77.d
	.loc	6 204 52	#@in 56
	c_olt_s	$zero, $8
.trax_main.72:
	.loc	6 204 26	#@in 56
	c_olt_s	$f9, $zero
	bc1t	.trax_main.77.d
	.loc	6 204 52	#@in 56
	c_olt_s	$zero, $8
.trax_main.74:
	.loc	6 204 38	#@in 56
	c_olt_s	$17, $zero
	bc1f	.trax_main.84.d
	.loc	6 206 17	#@in 56
	add_s	$25, $8, $f9
.trax_main.77:
	.loc	6 204 52	#@in 56
	c_olt_s	$zero, $8
.trax_main.77.d:
	bc1f	.trax_main.79
	lw	$25, 128($sp)
.trax_main.78:
	lw	$8, 128($sp)
	move	$12, $5
	j	.trax_main.97
	lw	$24, 128($sp)
.trax_main.79:
	.loc	6 204 64	#@in 56
	c_olt_s	$zero, $f9
	bc1f	.trax_main.81
	lw	$25, 128($sp)
.trax_main.80:
	lw	$8, 128($sp)
	move	$12, $5
	j	.trax_main.97
	lw	$24, 128($sp)
.trax_main.81:
	.loc	6 204 76	#@in 56
	c_olt_s	$zero, $17
	bc1f	.trax_main.84
	lw	$25, 128($sp)
.trax_main.82:
	lw	$8, 128($sp)
	move	$12, $5
	j	.trax_main.97
	lw	$24, 128($sp)
.trax_main.84:
	.loc	6 206 17	#@in 56
	add_s	$25, $8, $f9
.trax_main.84.d:
	add_s	$6, $25, $17
	.loc	6 207 11	#@in 56
	and_m	$25, $6, $f8
	.loc	6 207 24	#@in 56
	c_olt_s	$zero, $25
	bc1t	.trax_main.86.d
	mul_s	$25, $f14, $24
.trax_main.85:
	lw	$8, 128($sp)
	move	$12, $5
	lw	$24, 128($sp)
	j	.trax_main.97
	lw	$25, 128($sp)
.trax_main.86:
	mul_s	$25, $f14, $24
.trax_main.86.d:
	mul_s	$1, $f14, $12
	mul_s	$25, $8, $25
	mul_s	$1, $f9, $1
	mul_s	$f2, $f14, $f26
	add_s	$25, $25, $1
	mul_s	$1, $17, $f2
	.loc	6 211 16	#@in 56
	c_olt_s	$6, $zero
	bc1f	.trax_main.89
	add_s	$f3, $25, $1
.trax_main.87:
	.loc	6 211 29	#@in 56
	neg_s	$f3, $f3
.trax_main.89:
	.loc	6 212 16	#@in 56
	c_olt_s	$6, $zero
	bc1f	.trax_main.92
	move	$25, $6
.trax_main.91:
	.loc	6 212 29	#@in 56
	neg_s	$25, $6
.trax_main.92:
	mul_s	$1, $zero, $25
	.loc	6 213 16	#@in 56
	c_olt_s	$1, $f3
	bc1t	.trax_main.94.d
	.loc	6 213 35	#@in 56
	mul_s	$25, $11, $25
.trax_main.93:
	lw	$8, 128($sp)
	move	$12, $5
	lw	$24, 128($sp)
	.loc	6 213 16	#@in 56
	j	.trax_main.97
	lw	$25, 128($sp)
.trax_main.94:
	.loc	6 213 35	#@in 56
	mul_s	$25, $11, $25
.trax_main.94.d:
	c_ole_s	$f3, $25
	bc1t	.trax_main.96.d
	FPINV	$6, $6
.trax_main.95:
	lw	$8, 128($sp)
	move	$12, $5
	lw	$24, 128($sp)
	j	.trax_main.97
	lw	$25, 128($sp)
.trax_main.96:
	FPINV	$6, $6
.trax_main.96.d:
	mul_s	$24, $f14, $24
	mul_s	$25, $f14, $12
	mul_s	$12, $8, $24
	mul_s	$24, $f9, $25
	mul_s	$25, $f14, $f26
	add_s	$12, $12, $24
	mul_s	$24, $17, $25
	add_s	$12, $12, $24
	.loc	6 216 15	#@in 56
	mul_s	$12, $12, $6
	.loc	6 232 12	#@in 56
	mul_s	$8, $8, $6
	.loc	6 233 12	#@in 56
	mul_s	$24, $f9, $6
	.loc	6 234 12	#@in 56
	mul_s	$25, $17, $6
.trax_main.97:
	.loc	6 265 17	#@in 54
	c_olt_s	$12, $11
	bc1f	.trax_main.100
	nop
.trax_main.99:
	move	$11, $12
	move	$f25, $f19
.trax_main.100:
	.loc	6 262 25	#@in 54
	bne	$f19, $16, .trax_main.61
	addiu	$f19, $f19, 11
.trax_main.104:
	.loc	7 63 23	#@in 36
	bnez	$f18, .trax_main.106
	lw	$f2, 216($sp)
.trax_main.105:
	lw	$f24, 212($sp)
	sw	$f31, 88($sp)
	j	.trax_main.212
	sw	$f30, 220($sp)
.trax_main.106:
	sll	$8, $f18, 2
	addu	$12, $f16, $8
	.loc	7 66 17	#@in 36
	lw	$12, -4($12)
	.loc	7 66 31	#@in 36
	c_olt_s	$12, $11
	bc1f	.trax_main.104
	addiu	$f18, $f18, -1
.trax_main.107:
	addu	$8, $f15, $8
	.loc	7 69 16	#@in 36
	lw	$12, -4($8)
	.loc	7 69 9	#@in 36
	j	.trax_main.50
	sw	$f30, 220($sp)
.trax_main.109:
	lw	$f30, 220($sp)
	lw	$f31, 88($sp)
	sw	$f11, 0($sp)
	sw	$24, 36($sp)
	.loc	6 95 12	#@in 67
	c_ole_s	$f10, $f6
	bc1f	.trax_main.114
	lw	$8, 184($sp)
.trax_main.111:
	lw	$8, 184($sp)
	.loc	6 94 58	#@in 68
	and_m	$f3, $8, $f8
	.loc	6 95 12	#@in 67
	c_ole_s	$f3, $f6
	bc1f	.trax_main.113
	lw	$8, 188($sp)
.trax_main.112:
	j	.trax_main.115
	lw	$f13, 128($sp)
.trax_main.113:
	lw	$8, 184($sp)
.trax_main.114:
	lw	$8, 184($sp)
	and_m	$f7, $8, $f8
	c_ole_s	$f7, $f10
	lw	$8, 188($sp)
	lw	$f5, 148($sp)
	move	$f13, $8
	movt	$f13, $f5, $fcc0
.trax_main.115:
	lw	$8, 188($sp)
	.loc	6 96 12	#@in 67
	bne	$f13, $8, .trax_main.117.d
	addiu	$f11, $f13, 1
.trax_main.116:
	lw	$8, 188($sp)
	j	.trax_main.118
	lw	$f11, 128($sp)
.trax_main.117:
	addiu	$f11, $f13, 1
.trax_main.117.d:
	lw	$8, 188($sp)
.trax_main.118:
	lw	$8, 188($sp)
	.loc	6 97 12	#@in 67
	beq	$f11, $8, .trax_main.121
	lw	$f14, 128($sp)
.trax_main.120:
	addiu	$f14, $f11, 1
.trax_main.121:
	.loc	6 89 59	#@in 69
	beqz	$f13, .trax_main.124
	lw	$8, 36($sp)
.trax_main.123:
	xori	$f16, $f13, 1
	lw	$3, 184($sp)
	lw	$20, 4($sp)
	move	$8, $3
	movz	$8, $20, $f16
.trax_main.124:
	c_olt_s	$8, $zero
	move	$f17, $f11
	movt	$f17, $f14, $fcc0
	.loc	6 89 59	#@in 70
	beqz	$f17, .trax_main.127
	lw	$11, 36($sp)
.trax_main.126:
	xori	$12, $f17, 1
	lw	$f3, 184($sp)
	lw	$20, 4($sp)
	move	$11, $f3
	movz	$11, $20, $12
.trax_main.127:
	c_olt_s	$8, $zero
	movt	$f14, $f11, $fcc0
	.loc	6 89 59	#@in 71
	beqz	$f14, .trax_main.130
	lw	$12, 36($sp)
.trax_main.129:
	xori	$13, $f14, 1
	lw	$f11, 184($sp)
	lw	$20, 4($sp)
	move	$12, $f11
	movz	$12, $20, $13
.trax_main.130:
	.loc	6 89 59	#@in 72
	beqz	$f17, .trax_main.133
	move	$13, $9
.trax_main.132:
	xori	$15, $f17, 1
	move	$13, $14
	movz	$13, $10, $15
.trax_main.133:
	.loc	6 89 59	#@in 73
	beqz	$f14, .trax_main.136
	move	$15, $9
.trax_main.135:
	xori	$24, $f14, 1
	move	$15, $14
	movz	$15, $10, $24
.trax_main.136:
	.loc	6 89 59	#@in 74
	beqz	$f13, .trax_main.139
	move	$27, $9
.trax_main.138:
	xori	$24, $f13, 1
	move	$27, $14
	movz	$27, $10, $24
.trax_main.139:
	.loc	10 31 16	#@in 76
	sub_s	$24, $9, $9
	.loc	10 31 38	#@in 76
	sub_s	$26, $10, $10
	.loc	10 31 60	#@in 76
	sub_s	$25, $14, $14
	add_s	$26, $24, $26
	lw	$24, 36($sp)
	lw	$1, 36($sp)
	.loc	10 31 82	#@in 76
	sub_s	$24, $24, $1
	add_s	$26, $26, $25
	lw	$25, 4($sp)
	lw	$20, 4($sp)
	.loc	10 31 104	#@in 76
	sub_s	$25, $20, $25
	add_s	$24, $26, $24
	lw	$26, 184($sp)
	lw	$1, 184($sp)
	.loc	10 31 126	#@in 76
	sub_s	$26, $26, $1
	add_s	$24, $24, $25
	add_s	$24, $24, $26
	.loc	10 32 12	#@in 76
	c_eq_s	$24, $zero
	bc1t	.trax_main.141
	lw	$4, 248($sp)
.trax_main.140:
	lw	$f12, 128($sp)
	j	.trax_main.142
	lw	$f22, 128($sp)
.trax_main.141:
	.loc	10 32 25	#@in 76
	add_s	$24, $f6, $f10
	lw	$25, 184($sp)
	and_m	$25, $25, $f8
	add_s	$24, $24, $25
	c_olt_s	$zero, $24
	lw	$f5, 148($sp)
	move	$f12, $f5
	movf	$f12, $zero, $fcc0
	lw	$4, 248($sp)
	lw	$f22, 128($sp)
.trax_main.142:
	lw	$f22, 128($sp)
	move	$24, $f22
	movn	$24, $4, $f12
	.loc	7 32 10	#@in 66
	bnez	$24, .trax_main.144
	lw	$f2, 216($sp)
.trax_main.143:
	move	$11, $5
	lw	$f24, 212($sp)
	lw	$f25, 244($sp)
	sw	$f31, 88($sp)
	j	.trax_main.212
	sw	$f30, 220($sp)
.trax_main.144:
	lw	$24, 36($sp)
	FPINV	$26, $24
	lw	$20, 4($sp)
	FPINV	$3, $20
	lw	$1, 184($sp)
	FPINV	$4, $1
	c_olt_s	$26, $zero
	lw	$f22, 128($sp)
	move	$f0, $f22
	movt	$f0, $f31, $fcc0
	c_olt_s	$3, $zero
	move	$f1, $f22
	movt	$f1, $f31, $fcc0
	subu	$f16, $f31, $f0
	c_olt_s	$4, $zero
	.loc	10 71 59	#@in 78
	addu	$24, $2, $f16
	lw	$f20, 228($sp)
	subu	$fp, $f20, $f1
	move	$f20, $f22
	movt	$f20, $f31, $fcc0
	sw	$f31, 88($sp)
	LOAD	$24, $24, 0
	.loc	10 72 63	#@in 78
	addu	$25, $2, $fp
	lw	$f7, 224($sp)
	subu	$f21, $f7, $f20
	.loc	10 71 17	#@in 78
	addu	$6, $2, $f0
	.loc	10 72 63	#@in 78
	LOAD	$25, $25, 0
	.loc	10 73 63	#@in 78
	addu	$1, $2, $f21
	.loc	10 71 17	#@in 78
	LOAD	$f2, $6, 0
	addu	$6, $2, $f1
	.loc	10 73 63	#@in 78
	LOAD	$f3, $1, 0
	.loc	10 72 17	#@in 78
	LOAD	$7, $6, 1
	addu	$6, $2, $f20
	.loc	10 73 17	#@in 78
	LOAD	$6, $6, 2
	.loc	10 71 59	#@in 78
	sub_s	$f4, $24, $9
	.loc	10 72 63	#@in 78
	sub_s	$25, $25, $10
	.loc	10 71 17	#@in 78
	sub_s	$f2, $f2, $9
	.loc	10 73 63	#@in 78
	sub_s	$24, $f3, $14
	.loc	10 71 58	#@in 78
	mul_s	$f4, $f4, $26
	.loc	10 72 17	#@in 78
	sub_s	$7, $7, $10
	.loc	10 72 62	#@in 78
	mul_s	$25, $25, $3
	.loc	10 73 17	#@in 78
	sub_s	$f3, $6, $14
	.loc	10 71 16	#@in 78
	mul_s	$f2, $f2, $26
	.loc	10 73 62	#@in 78
	mul_s	$6, $24, $4
	mul_s	$24, $f4, $19
	.loc	10 72 16	#@in 78
	mul_s	$f4, $7, $3
	mul_s	$25, $25, $19
	.loc	10 73 16	#@in 78
	mul_s	$f3, $f3, $4
	FPMAX	$f5, $f2, $zero
	mul_s	$6, $6, $19
	FPMIN	$1, $24, $5
	.loc	10 75 20	#@in 78
	FPMAX	$f5, $f4, $f5
	.loc	10 76 20	#@in 78
	FPMIN	$1, $25, $1
	.loc	10 75 12	#@in 78
	FPMAX	$25, $f3, $f5
	.loc	10 76 12	#@in 78
	FPMIN	$1, $6, $1
	.loc	10 87 12	#@in 77
	c_ole_s	$25, $1
	bc1t	.trax_main.146.d
	.loc	4 10 17	#@in 66
	c_ole_s	$5, $25
.trax_main.145:
	move	$11, $5
	lw	$f2, 216($sp)
	lw	$f24, 212($sp)
	lw	$f25, 244($sp)
	.loc	10 87 12	#@in 77
	j	.trax_main.212
	sw	$f30, 220($sp)
.trax_main.146:
	.loc	4 10 17	#@in 66
	c_ole_s	$5, $25
.trax_main.146.d:
	bc1f	.trax_main.148
	lw	$f2, 216($sp)
.trax_main.147:
	move	$11, $5
	lw	$f24, 212($sp)
	lw	$f25, 244($sp)
	j	.trax_main.212
	sw	$f30, 220($sp)
.trax_main.148:
	.loc	11 48 12	#@in 79
	div_s	$7, $11, $8
	.loc	11 48 12	#@in 80
	div_s	$f7, $12, $8
	FPINV	$f11, $8
	.loc	7 27 26	#@in 66
	addiu	$f12, $sp, 848
	addiu	$f15, $sp, 1104
	move	$11, $5
	lw	$f10, 128($sp)
	lw	$f19, 128($sp)
	lw	$f25, 244($sp)
.trax_main.149:
	sll	$f2, $f10, 3
.trax_main.149.d:
	.loc	7 35 20	#@in 66
	addu	$f3, $2, $f2
	.loc	7 36 21	#@in 66
	LOAD	$f2, $f3, 6
	.loc	7 38 21	#@in 66
	bgez	$f2, .trax_main.157
	.loc	7 37 21	#@in 66
	LOAD	$f6, $f3, 7
.trax_main.150:
	sll	$f18, $f6, 3
	.loc	7 39 42	#@in 66
	addu	$f18, $2, $f18
	.loc	10 71 59	#@in 82
	addu	$f10, $f18, $f16
	LOAD	$6, $f10, 0
	.loc	10 72 63	#@in 82
	addu	$24, $f18, $fp
	.loc	10 71 17	#@in 82
	addu	$8, $f18, $f0
	.loc	10 72 63	#@in 82
	LOAD	$f4, $24, 0
	.loc	10 73 63	#@in 82
	addu	$17, $f18, $f21
	.loc	10 71 17	#@in 82
	LOAD	$f9, $8, 0
	addu	$f3, $f18, $f1
	.loc	10 73 63	#@in 82
	LOAD	$16, $17, 0
	.loc	10 71 59	#@in 84
	LOAD	$f10, $f10, 8
	.loc	10 72 17	#@in 82
	LOAD	$12, $f3, 1
	addu	$25, $f18, $f20
	.loc	10 72 63	#@in 84
	LOAD	$f5, $24, 8
	.loc	10 73 17	#@in 82
	LOAD	$f18, $25, 2
	.loc	10 71 17	#@in 84
	LOAD	$24, $8, 8
	.loc	10 73 63	#@in 84
	LOAD	$8, $17, 8
	.loc	10 71 59	#@in 82
	sub_s	$20, $6, $9
	.loc	10 72 17	#@in 84
	LOAD	$f3, $f3, 9
	.loc	10 72 63	#@in 82
	sub_s	$17, $f4, $10
	.loc	10 73 17	#@in 84
	LOAD	$6, $25, 10
	.loc	10 71 17	#@in 82
	sub_s	$25, $f9, $9
	.loc	10 73 63	#@in 82
	sub_s	$f2, $16, $14
	.loc	10 71 58	#@in 82
	mul_s	$f4, $20, $26
	sub_s	$f23, $f10, $9
	.loc	10 72 17	#@in 82
	sub_s	$f10, $12, $10
	.loc	10 72 62	#@in 82
	mul_s	$f22, $17, $3
	sub_s	$23, $f5, $10
	.loc	10 73 17	#@in 82
	sub_s	$12, $f18, $14
	.loc	10 71 16	#@in 82
	mul_s	$f9, $25, $26
	.loc	10 73 62	#@in 82
	mul_s	$16, $f2, $4
	mul_s	$17, $f4, $19
	sub_s	$f4, $24, $9
	sub_s	$f5, $8, $14
	mul_s	$24, $f23, $26
	.loc	10 72 16	#@in 82
	mul_s	$8, $f10, $3
	mul_s	$f18, $f22, $19
	sub_s	$f10, $f3, $10
	mul_s	$f3, $23, $3
	.loc	10 73 16	#@in 82
	mul_s	$12, $12, $4
	FPMAX	$25, $f9, $zero
	mul_s	$f9, $16, $19
	.loc	10 76 28	#@in 82
	FPMIN	$f2, $17, $11
	sub_s	$6, $6, $14
	mul_s	$f4, $f4, $26
	mul_s	$f5, $f5, $4
	mul_s	$24, $24, $19
	.loc	10 75 20	#@in 82
	FPMAX	$8, $8, $25
	.loc	10 76 20	#@in 82
	FPMIN	$25, $f18, $f2
	mul_s	$f18, $f10, $3
	mul_s	$f2, $f3, $19
	.loc	10 75 12	#@in 82
	FPMAX	$12, $12, $8
	.loc	10 76 12	#@in 82
	FPMIN	$25, $f9, $25
	mul_s	$8, $6, $4
	FPMAX	$6, $f4, $zero
	mul_s	$f4, $f5, $19
	FPMIN	$f9, $24, $11
	c_ole_s	$12, $25
	FPMAX	$24, $f18, $6
	FPMIN	$f9, $f2, $f9
	movf	$12, $5, $fcc0
	FPMAX	$6, $8, $24
	FPMIN	$f10, $f4, $f9
	c_ole_s	$6, $f10
	movf	$6, $5, $fcc0
	.loc	4 10 17	#@in 66
	c_olt_s	$12, $5
	bc1f	.trax_main.154
	addiu	$f10, $f6, 1
.trax_main.151:
	c_olt_s	$6, $5
	bc1t	.trax_main.153.d
	c_ole_s	$12, $6
.trax_main.152:
	j	.trax_main.149
	move	$f10, $f6
.trax_main.153:
	c_ole_s	$12, $6
.trax_main.153.d:
	sll	$f9, $f19, 2
	move	$f18, $f6
	movt	$f18, $f10, $fcc0
	.loc	7 44 17	#@in 66
	addu	$8, $f12, $f9
	sw	$f18, 0($8)
	movt	$12, $6, $fcc0
	.loc	7 45 17	#@in 66
	addu	$f18, $f15, $f9
	sw	$12, 0($f18)
	movt	$f10, $f6, $fcc0
	.loc	7 47 17	#@in 66
	j	.trax_main.149
	addiu	$f19, $f19, 1
.trax_main.154:
	.loc	4 10 17	#@in 66
	c_olt_s	$6, $5
	bc1t	.trax_main.149.d
	sll	$f2, $f10, 3
.trax_main.156:
	lw	$f2, 216($sp)
	lw	$f24, 212($sp)
	j	.trax_main.207
	sw	$f30, 220($sp)
.trax_main.157:
	mul	$8, $f2, $f30
	sw	$f30, 220($sp)
	addu	$8, $f6, $8
	.loc	6 262 25	#@in 85
	bgtz	$f2, .trax_main.160
	addiu	$f4, $8, -11
.trax_main.159:
	lw	$f2, 216($sp)
	j	.trax_main.207
	lw	$f24, 212($sp)
.trax_main.160:
	.loc	6 184 14	#@in 87
	addu	$12, $f6, $f17
	.loc	6 184 30	#@in 87
	addu	$25, $f6, $f14
	.loc	6 184 46	#@in 87
	addu	$f2, $f6, $f13
	.loc	6 185 17	#@in 87
	LOAD	$f3, $12, 0
	.loc	6 185 37	#@in 87
	LOAD	$8, $25, 0
	.loc	6 185 57	#@in 87
	LOAD	$f9, $f2, 0
	.loc	6 186 17	#@in 87
	LOAD	$6, $12, 3
	.loc	6 186 37	#@in 87
	LOAD	$f10, $25, 3
	.loc	6 186 57	#@in 87
	LOAD	$24, $f2, 3
	.loc	6 187 17	#@in 87
	LOAD	$12, $12, 6
	.loc	6 187 37	#@in 87
	LOAD	$f5, $25, 6
	.loc	6 187 57	#@in 87
	LOAD	$f18, $f2, 6
	.loc	6 191 96	#@in 87
	sub_s	$25, $24, $f9
	.loc	6 191 85	#@in 87
	sub_s	$23, $f10, $8
	.loc	6 191 48	#@in 87
	sub_s	$f22, $f5, $8
	.loc	6 191 59	#@in 87
	sub_s	$f26, $f18, $f9
	.loc	6 191 74	#@in 87
	sub_s	$f2, $6, $f3
	.loc	6 191 37	#@in 87
	sub_s	$f23, $12, $f3
	.loc	3 31 15	#@in 88
	mul_s	$f31, $f22, $25
	.loc	3 31 27	#@in 88
	mul_s	$1, $f26, $23
	.loc	3 31 38	#@in 88
	mul_s	$f28, $f26, $f2
	.loc	3 31 50	#@in 88
	mul_s	$f30, $f23, $25
	.loc	3 31 15	#@in 88
	sub_s	$25, $f31, $1
	.loc	3 31 38	#@in 88
	sub_s	$f30, $f28, $f30
	.loc	3 31 61	#@in 88
	mul_s	$f23, $f23, $23
	.loc	3 31 73	#@in 88
	mul_s	$1, $f22, $f2
	.loc	3 27 67	#@in 89
	mul_s	$25, $25, $25
	.loc	3 27 79	#@in 89
	mul_s	$f2, $f30, $f30
	.loc	3 31 61	#@in 88
	sub_s	$1, $f23, $1
	.loc	3 27 67	#@in 89
	add_s	$25, $25, $f2
	.loc	3 27 91	#@in 89
	mul_s	$1, $1, $1
	.loc	3 27 67	#@in 89
	add_s	$25, $25, $1
	.loc	6 192 29	#@in 87
	c_eq_s	$25, $zero
	bc1f	.trax_main.162.d
	.loc	6 197 52	#@in 87
	sub_s	$f18, $f18, $27
.trax_main.161:
	lw	$f2, 216($sp)
	move	$f5, $5
	lw	$f9, 128($sp)
	lw	$f10, 128($sp)
	lw	$f18, 128($sp)
	.loc	6 192 29	#@in 87
	j	.trax_main.200
	lw	$f24, 212($sp)
.trax_main.162:
	.loc	6 197 52	#@in 87
	sub_s	$f18, $f18, $27
.trax_main.162.d:
	.loc	6 196 52	#@in 87
	sub_s	$16, $24, $27
	.loc	6 197 16	#@in 87
	sub_s	$12, $12, $13
	.loc	6 200 21	#@in 87
	mul_s	$24, $7, $f18
	.loc	6 196 34	#@in 87
	sub_s	$25, $f10, $15
	.loc	6 199 43	#@in 87
	mul_s	$f2, $f7, $16
	.loc	6 197 34	#@in 87
	sub_s	$f5, $f5, $15
	.loc	6 200 43	#@in 87
	mul_s	$f26, $f7, $f18
	.loc	6 196 16	#@in 87
	sub_s	$f23, $6, $13
	.loc	6 199 21	#@in 87
	mul_s	$f27, $7, $16
	.loc	6 200 16	#@in 87
	sub_s	$f10, $12, $24
	.loc	6 199 38	#@in 87
	sub_s	$24, $25, $f2
	.loc	6 200 38	#@in 87
	sub_s	$6, $f5, $f26
	.loc	6 199 16	#@in 87
	sub_s	$17, $f23, $f27
	.loc	6 143 15	#@in 90
	mul_s	$f22, $f10, $24
	.loc	6 143 23	#@in 90
	mul_s	$f5, $6, $17
	.loc	6 143 15	#@in 90
	sub_s	$12, $f22, $f5
	.loc	6 144 23	#@in 90
	c_eq_s	$12, $zero
	bc1f	.trax_main.165
	nop
.trax_main.164:
	mul_s	$12, $18, $f10
	mul_s	$25, $18, $24
	mul_s	$f2, $18, $6
	mul_s	$f23, $18, $17
	.loc	6 134 22	#@in 91
	sub_s	$20, $12, $f10
	.loc	6 134 42	#@in 91
	sub_s	$23, $25, $24
	.loc	6 134 22	#@in 92
	sub_s	$f24, $f2, $6
	.loc	6 134 42	#@in 92
	sub_s	$f26, $f23, $17
	.loc	6 134 16	#@in 91
	sub_s	$12, $12, $20
	.loc	6 134 36	#@in 91
	sub_s	$25, $25, $23
	.loc	6 134 16	#@in 92
	sub_s	$23, $f2, $f24
	.loc	6 134 36	#@in 92
	sub_s	$f28, $f23, $f26
	.loc	6 135 16	#@in 91
	sub_s	$f23, $f10, $12
	.loc	6 136 29	#@in 91
	mul_s	$f2, $12, $25
	.loc	6 135 16	#@in 92
	sub_s	$f26, $6, $23
	.loc	6 136 29	#@in 92
	mul_s	$f29, $23, $f28
	.loc	6 135 29	#@in 91
	sub_s	$f27, $24, $25
	.loc	6 136 25	#@in 91
	sub_s	$f2, $f22, $f2
	.loc	6 136 40	#@in 91
	mul_s	$20, $f23, $25
	.loc	6 135 29	#@in 92
	sub_s	$25, $17, $f28
	.loc	6 136 25	#@in 92
	sub_s	$f29, $f5, $f29
	.loc	6 136 40	#@in 92
	mul_s	$1, $f26, $f28
	.loc	6 136 24	#@in 91
	sub_s	$f2, $f2, $20
	.loc	6 136 51	#@in 91
	mul_s	$f5, $12, $f27
	.loc	6 136 24	#@in 92
	sub_s	$12, $f29, $1
	.loc	6 136 51	#@in 92
	mul_s	$f29, $23, $25
	.loc	6 136 12	#@in 91
	mul_s	$20, $f23, $f27
	.loc	6 136 23	#@in 91
	sub_s	$1, $f2, $f5
	.loc	6 136 12	#@in 92
	mul_s	$25, $f26, $25
	.loc	6 136 23	#@in 92
	sub_s	$12, $12, $f29
	.loc	6 136 12	#@in 91
	sub_s	$1, $20, $1
	.loc	6 136 12	#@in 92
	sub_s	$12, $25, $12
	.loc	6 145 13	#@in 90
	sub_s	$12, $1, $12
.trax_main.165:
	.loc	6 195 52	#@in 87
	sub_s	$f9, $f9, $27
	.loc	6 195 16	#@in 87
	sub_s	$25, $f3, $13
	.loc	6 198 21	#@in 87
	mul_s	$1, $7, $f9
	.loc	6 195 34	#@in 87
	sub_s	$8, $8, $15
	.loc	6 198 43	#@in 87
	mul_s	$f2, $f7, $f9
	.loc	6 198 16	#@in 87
	sub_s	$23, $25, $1
	.loc	6 198 38	#@in 87
	sub_s	$f22, $8, $f2
	.loc	6 143 15	#@in 93
	mul_s	$f5, $23, $6
	.loc	6 143 23	#@in 93
	mul_s	$f3, $f22, $f10
	.loc	6 143 15	#@in 93
	sub_s	$8, $f5, $f3
	.loc	6 144 23	#@in 93
	c_eq_s	$8, $zero
	bc1f	.trax_main.168.d
	.loc	6 143 15	#@in 94
	mul_s	$f26, $17, $f22
.trax_main.167:
	mul_s	$8, $18, $23
	mul_s	$25, $18, $6
	mul_s	$f2, $18, $f22
	mul_s	$f24, $18, $f10
	.loc	6 134 22	#@in 95
	sub_s	$20, $8, $23
	sub_s	$f23, $25, $6
	.loc	6 134 22	#@in 96
	sub_s	$f26, $f2, $f22
	sub_s	$f27, $f24, $f10
	.loc	6 134 16	#@in 95
	sub_s	$8, $8, $20
	sub_s	$25, $25, $f23
	.loc	6 134 16	#@in 96
	sub_s	$f23, $f2, $f26
	sub_s	$f29, $f24, $f27
	.loc	6 135 16	#@in 95
	sub_s	$f26, $23, $8
	.loc	6 136 29	#@in 95
	mul_s	$f2, $8, $25
	.loc	6 135 16	#@in 96
	sub_s	$f27, $f22, $f23
	.loc	6 136 29	#@in 96
	mul_s	$f30, $f23, $f29
	sub_s	$f28, $6, $25
	.loc	6 136 25	#@in 95
	sub_s	$f2, $f5, $f2
	.loc	6 136 40	#@in 95
	mul_s	$f5, $f26, $25
	sub_s	$25, $f10, $f29
	.loc	6 136 25	#@in 96
	sub_s	$f30, $f3, $f30
	.loc	6 136 40	#@in 96
	mul_s	$1, $f27, $f29
	.loc	6 136 24	#@in 95
	sub_s	$f2, $f2, $f5
	.loc	6 136 51	#@in 95
	mul_s	$f3, $8, $f28
	.loc	6 136 24	#@in 96
	sub_s	$8, $f30, $1
	.loc	6 136 51	#@in 96
	mul_s	$f30, $f23, $25
	.loc	6 136 12	#@in 95
	mul_s	$f5, $f26, $f28
	.loc	6 136 23	#@in 95
	sub_s	$1, $f2, $f3
	.loc	6 136 12	#@in 96
	mul_s	$25, $f27, $25
	.loc	6 136 23	#@in 96
	sub_s	$8, $8, $f30
	.loc	6 136 12	#@in 95
	sub_s	$1, $f5, $1
	.loc	6 136 12	#@in 96
	sub_s	$8, $25, $8
	.loc	6 145 13	#@in 93
	sub_s	$8, $1, $8
.trax_main.168:
	.loc	6 143 15	#@in 94
	mul_s	$f26, $17, $f22
.trax_main.168.d:
	.loc	6 143 23	#@in 94
	mul_s	$f5, $24, $23
	.loc	6 143 15	#@in 94
	sub_s	$f3, $f26, $f5
	.loc	6 144 23	#@in 94
	c_eq_s	$f3, $zero
	bc1f	.trax_main.171.d
	.loc	6 204 14	#@in 87
	c_olt_s	$12, $zero
.trax_main.170:
	mul_s	$25, $18, $17
	mul_s	$f2, $18, $f22
	mul_s	$f23, $18, $24
	mul_s	$f24, $18, $23
	sub_s	$f3, $25, $17
	sub_s	$20, $f2, $f22
	sub_s	$f27, $f23, $24
	sub_s	$f28, $f24, $23
	sub_s	$f3, $25, $f3
	sub_s	$25, $f2, $20
	sub_s	$f23, $f23, $f27
	sub_s	$f30, $f24, $f28
	sub_s	$f27, $17, $f3
	.loc	6 136 29	#@in 97
	mul_s	$f2, $f3, $25
	sub_s	$f28, $24, $f23
	.loc	6 136 29	#@in 98
	mul_s	$f31, $f23, $f30
	sub_s	$f29, $f22, $25
	.loc	6 136 25	#@in 97
	sub_s	$f2, $f26, $f2
	.loc	6 136 40	#@in 97
	mul_s	$20, $f27, $25
	sub_s	$25, $23, $f30
	.loc	6 136 25	#@in 98
	sub_s	$f31, $f5, $f31
	.loc	6 136 40	#@in 98
	mul_s	$1, $f28, $f30
	.loc	6 136 24	#@in 97
	sub_s	$f2, $f2, $20
	.loc	6 136 51	#@in 97
	mul_s	$f5, $f3, $f29
	.loc	6 136 24	#@in 98
	sub_s	$f3, $f31, $1
	.loc	6 136 51	#@in 98
	mul_s	$f23, $f23, $25
	.loc	6 136 12	#@in 97
	mul_s	$20, $f27, $f29
	.loc	6 136 23	#@in 97
	sub_s	$f2, $f2, $f5
	.loc	6 136 12	#@in 98
	mul_s	$25, $f28, $25
	.loc	6 136 23	#@in 98
	sub_s	$1, $f3, $f23
	.loc	6 136 12	#@in 97
	sub_s	$f2, $20, $f2
	.loc	6 136 12	#@in 98
	sub_s	$25, $25, $1
	.loc	6 145 13	#@in 94
	sub_s	$f3, $f2, $25
.trax_main.171:
	.loc	6 204 14	#@in 87
	c_olt_s	$12, $zero
.trax_main.171.d:
	bc1t	.trax_main.178.d
	.loc	6 204 52	#@in 87
	c_olt_s	$zero, $12
.trax_main.173:
	.loc	6 204 26	#@in 87
	c_olt_s	$8, $zero
	bc1t	.trax_main.178.d
	.loc	6 204 52	#@in 87
	c_olt_s	$zero, $12
.trax_main.175:
	.loc	6 204 38	#@in 87
	c_olt_s	$f3, $zero
	bc1f	.trax_main.185.d
	.loc	6 206 17	#@in 87
	add_s	$f2, $12, $8
.trax_main.178:
	.loc	6 204 52	#@in 87
	c_olt_s	$zero, $12
.trax_main.178.d:
	bc1f	.trax_main.180
	lw	$f2, 216($sp)
.trax_main.179:
	move	$f5, $5
	lw	$f9, 128($sp)
	lw	$f10, 128($sp)
	lw	$f18, 128($sp)
	j	.trax_main.200
	lw	$f24, 212($sp)
.trax_main.180:
	.loc	6 204 64	#@in 87
	c_olt_s	$zero, $8
	bc1f	.trax_main.182
	lw	$f2, 216($sp)
.trax_main.181:
	move	$f5, $5
	lw	$f9, 128($sp)
	lw	$f10, 128($sp)
	lw	$f18, 128($sp)
	j	.trax_main.200
	lw	$f24, 212($sp)
.trax_main.182:
	.loc	6 204 76	#@in 87
	c_olt_s	$zero, $f3
	bc1f	.trax_main.185
	lw	$f2, 216($sp)
.trax_main.183:
	move	$f5, $5
	lw	$f9, 128($sp)
	lw	$f10, 128($sp)
	lw	$f18, 128($sp)
	j	.trax_main.200
	lw	$f24, 212($sp)
.trax_main.185:
	.loc	6 206 17	#@in 87
	add_s	$f2, $12, $8
.trax_main.185.d:
	add_s	$f28, $f2, $f3
	.loc	6 207 11	#@in 87
	and_m	$f2, $f28, $f8
	.loc	6 207 24	#@in 87
	c_olt_s	$zero, $f2
	bc1t	.trax_main.187.d
	mul_s	$f2, $f11, $f9
.trax_main.186:
	lw	$f2, 216($sp)
	move	$f5, $5
	lw	$f9, 128($sp)
	lw	$f10, 128($sp)
	lw	$f18, 128($sp)
	j	.trax_main.200
	lw	$f24, 212($sp)
.trax_main.187:
	mul_s	$f2, $f11, $f9
.trax_main.187.d:
	mul_s	$f5, $f11, $16
	mul_s	$f2, $12, $f2
	mul_s	$f5, $8, $f5
	mul_s	$25, $f11, $f18
	add_s	$f2, $f2, $f5
	mul_s	$f5, $f3, $25
	.loc	6 211 16	#@in 87
	c_olt_s	$f28, $zero
	bc1f	.trax_main.190
	add_s	$f5, $f2, $f5
.trax_main.188:
	.loc	6 211 29	#@in 87
	neg_s	$f5, $f5
.trax_main.190:
	.loc	6 212 16	#@in 87
	c_olt_s	$f28, $zero
	bc1f	.trax_main.193
	move	$25, $f28
.trax_main.192:
	.loc	6 212 29	#@in 87
	neg_s	$25, $f28
.trax_main.193:
	mul_s	$1, $zero, $25
	.loc	6 213 16	#@in 87
	c_olt_s	$1, $f5
	bc1t	.trax_main.195.d
	.loc	6 213 35	#@in 87
	mul_s	$25, $11, $25
.trax_main.194:
	lw	$f2, 216($sp)
	move	$f5, $5
	lw	$f9, 128($sp)
	lw	$f10, 128($sp)
	lw	$f18, 128($sp)
	.loc	6 213 16	#@in 87
	j	.trax_main.200
	lw	$f24, 212($sp)
.trax_main.195:
	.loc	6 213 35	#@in 87
	mul_s	$25, $11, $25
.trax_main.195.d:
	c_ole_s	$f5, $25
	bc1t	.trax_main.197.d
	mul_s	$f23, $f11, $f9
.trax_main.196:
	lw	$f2, 216($sp)
	move	$f5, $5
	lw	$f9, 128($sp)
	lw	$f10, 128($sp)
	lw	$f18, 128($sp)
	j	.trax_main.200
	lw	$f24, 212($sp)
.trax_main.197:
	mul_s	$f23, $f11, $f9
.trax_main.197.d:
	mul_s	$16, $f11, $16
	mul_s	$f9, $f11, $f18
	.loc	6 219 32	#@in 87
	and_m	$f2, $f23, $f8
	.loc	6 219 43	#@in 87
	and_m	$f5, $16, $f8
	.loc	6 221 32	#@in 87
	and_m	$25, $f22, $f8
	.loc	6 221 43	#@in 87
	and_m	$24, $24, $f8
	.loc	6 219 28	#@in 87
	FPMAX	$f2, $f2, $f5
	.loc	6 219 55	#@in 87
	and_m	$f5, $f9, $f8
	.loc	6 221 28	#@in 87
	FPMAX	$24, $25, $24
	.loc	6 221 55	#@in 87
	and_m	$25, $6, $f8
	.loc	6 219 24	#@in 87
	FPMAX	$6, $f2, $f5
	.loc	6 220 32	#@in 87
	and_m	$f2, $23, $f8
	.loc	6 220 43	#@in 87
	and_m	$f18, $17, $f8
	.loc	6 221 24	#@in 87
	FPMAX	$f5, $24, $25
	.loc	6 220 28	#@in 87
	FPMAX	$f2, $f2, $f18
	.loc	6 220 55	#@in 87
	and_m	$f10, $f10, $f8
	.loc	6 224 40	#@in 87
	add_s	$24, $f5, $6
	.loc	6 220 24	#@in 87
	FPMAX	$25, $f2, $f10
	lw	$f2, 216($sp)
	mul_s	$f10, $f2, $25
	mul_s	$f18, $22, $24
	.loc	6 223 40	#@in 87
	add_s	$17, $25, $6
	FPINV	$24, $f28
	.loc	6 52 21	#@in 87
	mul_s	$1, $f10, $f5
	.loc	6 225 65	#@in 87
	mul_s	$f10, $f18, $25
	mul_s	$f18, $22, $17
	.loc	6 52 21	#@in 87
	add_s	$25, $1, $f10
	.loc	6 225 84	#@in 87
	mul_s	$f5, $f18, $f5
	.loc	6 226 31	#@in 87
	and_m	$1, $12, $f8
	.loc	6 226 41	#@in 87
	and_m	$f10, $8, $f8
	.loc	6 226 27	#@in 87
	FPMAX	$1, $1, $f10
	.loc	6 226 52	#@in 87
	and_m	$f10, $f3, $f8
	.loc	6 52 21	#@in 87
	add_s	$f5, $25, $f5
	.loc	6 226 23	#@in 87
	FPMAX	$25, $1, $f10
	mul_s	$1, $21, $25
	lw	$f10, 140($sp)
	mul_s	$f10, $f10, $f5
	.loc	6 53 21	#@in 87
	mul_s	$f5, $1, $6
	.loc	6 227 64	#@in 87
	mul_s	$f10, $f10, $6
	mul_s	$f18, $21, $6
	mul_s	$6, $12, $f23
	mul_s	$1, $8, $16
	.loc	6 53 21	#@in 87
	add_s	$f5, $f5, $f10
	.loc	6 227 83	#@in 87
	mul_s	$f10, $f18, $25
	add_s	$25, $6, $1
	mul_s	$1, $f3, $f9
	.loc	6 53 21	#@in 87
	add_s	$6, $f5, $f10
	add_s	$25, $25, $1
	lw	$f24, 212($sp)
	mul_s	$6, $f24, $6
	.loc	6 227 102	#@in 87
	and_m	$f9, $24, $f8
	.loc	6 216 15	#@in 87
	mul_s	$f5, $25, $24
	.loc	6 227 25	#@in 87
	mul_s	$f9, $6, $f9
	.loc	6 228 19	#@in 87
	c_olt_s	$f9, $f5
	bc1t	.trax_main.199.d
	.loc	6 232 12	#@in 87
	mul_s	$f9, $12, $24
.trax_main.198:
	move	$f5, $5
	lw	$f9, 128($sp)
	lw	$f10, 128($sp)
	.loc	6 228 19	#@in 87
	j	.trax_main.200
	lw	$f18, 128($sp)
.trax_main.199:
	.loc	6 232 12	#@in 87
	mul_s	$f9, $12, $24
.trax_main.199.d:
	.loc	6 233 12	#@in 87
	mul_s	$f10, $8, $24
	.loc	6 234 12	#@in 87
	mul_s	$f18, $f3, $24
.trax_main.200:
	.loc	6 265 17	#@in 85
	c_olt_s	$f5, $11
	bc1f	.trax_main.203.d
	addiu	$f3, $f6, 11
.trax_main.202:
	move	$11, $f5
	move	$f25, $f6
.trax_main.203:
	addiu	$f3, $f6, 11
.trax_main.203.d:
	.loc	6 262 25	#@in 85
	beq	$f6, $f4, .trax_main.207
	move	$f6, $f3
.trax_main.204:
	sw	$f24, 212($sp)
	j	.trax_main.160
	sw	$f2, 216($sp)
.trax_main.207:
	.loc	7 63 23	#@in 66
	beqz	$f19, .trax_main.212
	sll	$6, $f19, 2
.trax_main.209:
	addu	$f3, $f15, $6
	.loc	7 66 17	#@in 66
	lw	$f3, -4($f3)
	.loc	7 66 31	#@in 66
	c_olt_s	$f3, $11
	bc1f	.trax_main.207
	addiu	$f19, $f19, -1
.trax_main.210:
	addu	$f3, $f12, $6
	.loc	7 69 16	#@in 66
	lw	$f10, -4($f3)
	lw	$f30, 220($sp)
	sw	$f24, 212($sp)
	.loc	7 69 9	#@in 66
	j	.trax_main.149
	sw	$f2, 216($sp)
.trax_main.212:
	.loc	2 67 29
	bgez	$f25, .trax_main.214
	lw	$f0, 108($sp)
.trax_main.213:
	lw	$fp, 8($sp)
	.loc	3 24 76	#@in 99
	mul_s	$8, $fp, $f0
	lw	$f15, 12($sp)
	lw	$f16, 104($sp)
	.loc	3 24 87	#@in 99
	mul_s	$9, $f15, $f16
	lw	$f17, 100($sp)
	lw	$f19, 16($sp)
	.loc	3 24 98	#@in 99
	mul_s	$10, $f19, $f17
	lw	$17, 44($sp)
	.loc	3 22 76	#@in 100
	add_s	$17, $17, $8
	lw	$f14, 48($sp)
	sw	$17, 44($sp)
	.loc	3 22 87	#@in 100
	add_s	$f14, $f14, $9
	lw	$f23, 52($sp)
	sw	$f14, 48($sp)
	.loc	3 22 98	#@in 100
	add_s	$f23, $f23, $10
	sw	$f23, 52($sp)
	lw	$26, 56($sp)
	lw	$27, 112($sp)
	lw	$f4, 156($sp)
	.loc	2 68 21
	j	.trax_main.545
	lw	$f21, 136($sp)
.trax_main.214:
	.loc	3 53 57	#@in 103
	LOAD	$8, $f25, 0
	.loc	3 53 73	#@in 103
	LOAD	$15, $f25, 1
	.loc	3 53 89	#@in 103
	LOAD	$13, $f25, 2
	.loc	3 53 57	#@in 104
	LOAD	$12, $f25, 3
	.loc	3 53 73	#@in 104
	LOAD	$11, $f25, 4
	.loc	3 53 89	#@in 104
	LOAD	$25, $f25, 5
	.loc	3 53 57	#@in 105
	LOAD	$24, $f25, 6
	.loc	3 53 73	#@in 105
	LOAD	$27, $f25, 7
	.loc	3 53 89	#@in 105
	LOAD	$26, $f25, 8
	.loc	3 23 87	#@in 106
	sub_s	$11, $11, $15
	.loc	3 23 98	#@in 106
	sub_s	$25, $25, $13
	.loc	3 23 87	#@in 107
	sub_s	$15, $27, $15
	.loc	3 23 98	#@in 107
	sub_s	$26, $26, $13
	.loc	3 23 76	#@in 107
	sub_s	$13, $24, $8
	.loc	3 23 76	#@in 106
	sub_s	$24, $12, $8
	.loc	3 31 15	#@in 108
	mul_s	$8, $11, $26
	.loc	3 31 27	#@in 108
	mul_s	$12, $25, $15
	.loc	3 31 38	#@in 108
	mul_s	$25, $25, $13
	.loc	3 31 50	#@in 108
	mul_s	$26, $24, $26
	.loc	3 31 15	#@in 108
	sub_s	$8, $8, $12
	.loc	3 31 38	#@in 108
	sub_s	$12, $25, $26
	.loc	3 31 61	#@in 108
	mul_s	$15, $24, $15
	.loc	3 31 73	#@in 108
	mul_s	$11, $11, $13
	.loc	3 27 67	#@in 110
	mul_s	$13, $8, $8
	.loc	3 27 79	#@in 110
	mul_s	$24, $12, $12
	.loc	3 31 61	#@in 108
	sub_s	$11, $15, $11
	.loc	3 27 67	#@in 110
	add_s	$13, $13, $24
	.loc	3 27 91	#@in 110
	mul_s	$15, $11, $11
	.loc	3 27 67	#@in 110
	add_s	$13, $13, $15
	FPINVSQRT	$13, $13
	.loc	3 25 72	#@in 111
	mul_s	$f5, $8, $13
	sw	$f5, 20($sp)
	.loc	3 25 81	#@in 111
	mul_s	$f28, $12, $13
	lw	$24, 36($sp)
	sw	$f28, 24($sp)
	.loc	3 27 67	#@in 113
	mul_s	$8, $f5, $24
	lw	$20, 4($sp)
	.loc	3 27 79	#@in 113
	mul_s	$12, $f28, $20
	.loc	3 25 90	#@in 111
	mul_s	$f27, $11, $13
	.loc	3 27 67	#@in 113
	add_s	$8, $8, $12
	lw	$11, 184($sp)
	.loc	3 27 91	#@in 113
	mul_s	$11, $f27, $11
	.loc	3 27 67	#@in 113
	add_s	$8, $8, $11
	.loc	5 35 81	#@in 112
	c_olt_s	$zero, $8
	bc1f	.trax_main.217
	sw	$f27, 28($sp)
.trax_main.216:
	lw	$f5, 20($sp)
	.loc	3 26 61	#@in 114
	neg_s	$f5, $f5
	lw	$f28, 24($sp)
	sw	$f5, 20($sp)
	.loc	3 26 67	#@in 114
	neg_s	$f28, $f28
	lw	$f27, 28($sp)
	sw	$f28, 24($sp)
	.loc	3 26 73	#@in 114
	neg_s	$f27, $f27
	sw	$f27, 28($sp)
.trax_main.217:
	.loc	6 70 48	#@in 115
	LOAD	$8, $f25, 10
	lw	$24, 36($sp)
	and_m	$6, $24, $f8
	lw	$20, 4($sp)
	sw	$6, 196($sp)
	and_m	$f1, $20, $f8
	lw	$27, 240($sp)
	sw	$f1, 192($sp)
	mul	$8, $8, $27
	lw	$f29, 236($sp)
	.loc	5 28 68	#@in 116
	addu	$8, $f29, $8
	.loc	3 53 57	#@in 117
	LOAD	$f7, $8, 4
	sw	$f7, 124($sp)
	.loc	3 53 73	#@in 117
	LOAD	$11, $8, 5
	sw	$11, 120($sp)
	.loc	3 53 89	#@in 117
	LOAD	$11, $8, 6
	.loc	6 95 12	#@in 119
	c_ole_s	$f1, $6
	bc1t	.trax_main.219
	sw	$11, 116($sp)
.trax_main.218:
	sw	$f1, 192($sp)
	sw	$6, 196($sp)
	j	.trax_main.222
	lw	$3, 184($sp)
.trax_main.219:
	lw	$25, 184($sp)
	sw	$f1, 192($sp)
	and_m	$8, $25, $f8
	c_ole_s	$8, $6
	bc1f	.trax_main.221
	sw	$6, 196($sp)
.trax_main.220:
	lw	$8, 188($sp)
	j	.trax_main.223
	lw	$15, 128($sp)
.trax_main.221:
	lw	$3, 184($sp)
.trax_main.222:
	lw	$3, 184($sp)
	and_m	$11, $3, $f8
	lw	$f1, 192($sp)
	c_ole_s	$11, $f1
	lw	$8, 188($sp)
	lw	$f5, 148($sp)
	move	$15, $8
	movt	$15, $f5, $fcc0
.trax_main.223:
	lw	$8, 188($sp)
	.loc	6 96 12	#@in 119
	bne	$15, $8, .trax_main.225.d
	addiu	$26, $15, 1
.trax_main.224:
	lw	$8, 188($sp)
	j	.trax_main.226
	lw	$26, 128($sp)
.trax_main.225:
	addiu	$26, $15, 1
.trax_main.225.d:
	lw	$8, 188($sp)
.trax_main.226:
	lw	$8, 188($sp)
	.loc	6 97 12	#@in 119
	beq	$26, $8, .trax_main.229
	lw	$8, 128($sp)
.trax_main.228:
	addiu	$8, $26, 1
.trax_main.229:
	.loc	6 89 59	#@in 120
	beqz	$15, .trax_main.232
	lw	$f0, 36($sp)
.trax_main.231:
	xori	$1, $15, 1
	lw	$f11, 184($sp)
	lw	$20, 4($sp)
	move	$f0, $f11
	movz	$f0, $20, $1
.trax_main.232:
	c_olt_s	$f0, $zero
	move	$24, $26
	movt	$24, $8, $fcc0
	.loc	6 89 59	#@in 121
	beqz	$24, .trax_main.235
	lw	$f9, 36($sp)
.trax_main.234:
	xori	$6, $24, 1
	lw	$f19, 184($sp)
	lw	$20, 4($sp)
	move	$f9, $f19
	movz	$f9, $20, $6
.trax_main.235:
	c_olt_s	$f0, $zero
	movt	$8, $26, $fcc0
	.loc	6 89 59	#@in 122
	beqz	$8, .trax_main.238
	lw	$f16, 36($sp)
.trax_main.237:
	xori	$f3, $8, 1
	lw	$11, 184($sp)
	lw	$20, 4($sp)
	move	$f16, $11
	movz	$f16, $20, $f3
.trax_main.238:
	.loc	6 89 59	#@in 123
	beqz	$24, .trax_main.241
	move	$11, $9
.trax_main.240:
	xori	$f6, $24, 1
	move	$11, $14
	movz	$11, $10, $f6
.trax_main.241:
	.loc	6 89 59	#@in 124
	beqz	$8, .trax_main.244
	move	$12, $9
.trax_main.243:
	xori	$f10, $8, 1
	move	$12, $14
	movz	$12, $10, $f10
.trax_main.244:
	.loc	6 89 59	#@in 125
	beqz	$15, .trax_main.247
	move	$13, $9
.trax_main.246:
	xori	$f12, $15, 1
	move	$13, $14
	movz	$13, $10, $f12
.trax_main.247:
	.loc	11 48 12	#@in 126
	div_s	$f19, $f9, $f0
	.loc	11 48 12	#@in 127
	div_s	$f16, $f16, $f0
	.loc	6 184 46	#@in 130
	addu	$f12, $f25, $15
	.loc	6 186 57	#@in 130
	LOAD	$f6, $f12, 3
	.loc	6 187 57	#@in 130
	LOAD	$f11, $f12, 6
	.loc	6 184 14	#@in 130
	addu	$f17, $f25, $24
	.loc	6 184 30	#@in 130
	addu	$f18, $f25, $8
	.loc	6 186 17	#@in 130
	LOAD	$f4, $f17, 3
	.loc	6 186 37	#@in 130
	LOAD	$f13, $f18, 3
	.loc	6 187 17	#@in 130
	LOAD	$8, $f17, 6
	.loc	6 187 37	#@in 130
	LOAD	$f10, $f18, 6
	.loc	6 197 52	#@in 130
	sub_s	$15, $f11, $13
	.loc	6 196 52	#@in 130
	sub_s	$27, $f6, $13
	.loc	6 197 16	#@in 130
	sub_s	$8, $8, $11
	.loc	6 196 34	#@in 130
	sub_s	$f15, $f13, $12
	.loc	6 197 34	#@in 130
	sub_s	$f13, $f10, $12
	.loc	6 200 21	#@in 130
	mul_s	$24, $f19, $15
	.loc	6 199 43	#@in 130
	mul_s	$25, $f16, $27
	.loc	6 200 43	#@in 130
	mul_s	$26, $f16, $15
	.loc	6 196 16	#@in 130
	sub_s	$f14, $f4, $11
	.loc	6 199 21	#@in 130
	mul_s	$3, $f19, $27
	.loc	6 200 16	#@in 130
	sub_s	$f11, $8, $24
	.loc	6 199 38	#@in 130
	sub_s	$8, $f15, $25
	.loc	6 200 38	#@in 130
	sub_s	$26, $f13, $26
	.loc	6 199 16	#@in 130
	sub_s	$3, $f14, $3
	.loc	6 185 17	#@in 130
	LOAD	$4, $f17, 0
	.loc	6 185 37	#@in 130
	LOAD	$24, $f18, 0
	.loc	6 143 15	#@in 131
	mul_s	$f17, $f11, $8
	.loc	6 143 23	#@in 131
	mul_s	$f1, $26, $3
	.loc	6 143 15	#@in 131
	sub_s	$f4, $f17, $f1
	.loc	6 144 23	#@in 131
	c_eq_s	$f4, $zero
	bc1f	.trax_main.250
	.loc	6 185 57	#@in 130
	LOAD	$6, $f12, 0
.trax_main.249:
	.loc	6 133 16	#@in 132
	mul_s	$25, $18, $f11
	.loc	6 133 34	#@in 132
	mul_s	$f3, $18, $8
	.loc	6 133 16	#@in 133
	mul_s	$f12, $18, $26
	.loc	6 133 34	#@in 133
	mul_s	$f10, $18, $3
	.loc	6 134 22	#@in 132
	sub_s	$7, $25, $f11
	.loc	6 134 42	#@in 132
	sub_s	$f4, $f3, $8
	.loc	6 134 22	#@in 133
	sub_s	$f18, $f12, $26
	.loc	6 134 42	#@in 133
	sub_s	$f15, $f10, $3
	.loc	6 134 16	#@in 132
	sub_s	$7, $25, $7
	.loc	6 134 36	#@in 132
	sub_s	$25, $f3, $f4
	.loc	6 134 16	#@in 133
	sub_s	$f9, $f12, $f18
	.loc	6 134 36	#@in 133
	sub_s	$f15, $f10, $f15
	.loc	6 135 16	#@in 132
	sub_s	$f3, $f11, $7
	.loc	6 136 29	#@in 132
	mul_s	$f5, $7, $25
	.loc	6 135 16	#@in 133
	sub_s	$f18, $26, $f9
	.loc	6 136 29	#@in 133
	mul_s	$f6, $f9, $f15
	.loc	6 135 29	#@in 132
	sub_s	$f4, $8, $25
	.loc	6 136 25	#@in 132
	sub_s	$f5, $f17, $f5
	.loc	6 136 40	#@in 132
	mul_s	$f7, $f3, $25
	.loc	6 135 29	#@in 133
	sub_s	$25, $3, $f15
	.loc	6 136 25	#@in 133
	sub_s	$f6, $f1, $f6
	.loc	6 136 40	#@in 133
	mul_s	$1, $f18, $f15
	.loc	6 136 24	#@in 132
	sub_s	$f1, $f5, $f7
	.loc	6 136 51	#@in 132
	mul_s	$f5, $7, $f4
	.loc	6 136 24	#@in 133
	sub_s	$7, $f6, $1
	.loc	6 136 51	#@in 133
	mul_s	$f6, $f9, $25
	.loc	6 136 12	#@in 132
	mul_s	$f3, $f3, $f4
	.loc	6 136 23	#@in 132
	sub_s	$1, $f1, $f5
	.loc	6 136 12	#@in 133
	mul_s	$25, $f18, $25
	.loc	6 136 23	#@in 133
	sub_s	$7, $7, $f6
	.loc	6 136 12	#@in 132
	sub_s	$1, $f3, $1
	.loc	6 136 12	#@in 133
	sub_s	$25, $25, $7
	.loc	6 145 13	#@in 131
	sub_s	$f4, $1, $25
.trax_main.250:
	.loc	6 195 52	#@in 130
	sub_s	$13, $6, $13
	.loc	6 195 16	#@in 130
	sub_s	$11, $4, $11
	.loc	6 198 21	#@in 130
	mul_s	$25, $f19, $13
	.loc	6 195 34	#@in 130
	sub_s	$12, $24, $12
	.loc	6 198 43	#@in 130
	mul_s	$24, $f16, $13
	.loc	6 198 16	#@in 130
	sub_s	$11, $11, $25
	.loc	6 198 38	#@in 130
	sub_s	$12, $12, $24
	.loc	6 143 15	#@in 134
	mul_s	$f16, $11, $26
	.loc	6 143 23	#@in 134
	mul_s	$f1, $12, $f11
	.loc	6 143 15	#@in 134
	sub_s	$24, $f16, $f1
	.loc	6 144 23	#@in 134
	c_eq_s	$24, $zero
	bc1f	.trax_main.253
	nop
.trax_main.252:
	.loc	6 133 16	#@in 135
	mul_s	$24, $18, $11
	mul_s	$25, $18, $26
	.loc	6 133 16	#@in 136
	mul_s	$f12, $18, $12
	mul_s	$f10, $18, $f11
	.loc	6 134 22	#@in 135
	sub_s	$4, $24, $11
	sub_s	$6, $25, $26
	.loc	6 134 22	#@in 136
	sub_s	$f17, $f12, $12
	sub_s	$f15, $f10, $f11
	.loc	6 134 16	#@in 135
	sub_s	$24, $24, $4
	sub_s	$25, $25, $6
	.loc	6 134 16	#@in 136
	sub_s	$f9, $f12, $f17
	sub_s	$f14, $f10, $f15
	.loc	6 135 16	#@in 135
	sub_s	$4, $11, $24
	.loc	6 136 29	#@in 135
	mul_s	$6, $24, $25
	.loc	6 135 16	#@in 136
	sub_s	$f17, $12, $f9
	.loc	6 136 29	#@in 136
	mul_s	$7, $f9, $f14
	sub_s	$26, $26, $25
	.loc	6 136 25	#@in 135
	sub_s	$6, $f16, $6
	.loc	6 136 40	#@in 135
	mul_s	$25, $4, $25
	sub_s	$f18, $f11, $f14
	.loc	6 136 25	#@in 136
	sub_s	$7, $f1, $7
	.loc	6 136 40	#@in 136
	mul_s	$1, $f17, $f14
	.loc	6 136 24	#@in 135
	sub_s	$25, $6, $25
	.loc	6 136 51	#@in 135
	mul_s	$6, $24, $26
	.loc	6 136 24	#@in 136
	sub_s	$24, $7, $1
	.loc	6 136 51	#@in 136
	mul_s	$7, $f9, $f18
	.loc	6 136 12	#@in 135
	mul_s	$26, $4, $26
	.loc	6 136 23	#@in 135
	sub_s	$25, $25, $6
	.loc	6 136 12	#@in 136
	mul_s	$1, $f17, $f18
	.loc	6 136 23	#@in 136
	sub_s	$24, $24, $7
	.loc	6 136 12	#@in 135
	sub_s	$25, $26, $25
	.loc	6 136 12	#@in 136
	sub_s	$24, $1, $24
	.loc	6 145 13	#@in 134
	sub_s	$24, $25, $24
.trax_main.253:
	.loc	6 143 15	#@in 137
	mul_s	$f16, $3, $12
	.loc	6 143 23	#@in 137
	mul_s	$7, $8, $11
	.loc	6 143 15	#@in 137
	sub_s	$26, $f16, $7
	.loc	6 144 23	#@in 137
	c_eq_s	$26, $zero
	bc1f	.trax_main.256.d
	.loc	6 204 14	#@in 130
	c_olt_s	$f4, $zero
.trax_main.255:
	mul_s	$25, $18, $3
	mul_s	$4, $18, $12
	mul_s	$f11, $18, $8
	mul_s	$f9, $18, $11
	sub_s	$26, $25, $3
	sub_s	$6, $4, $12
	sub_s	$f17, $f11, $8
	sub_s	$f14, $f9, $11
	sub_s	$26, $25, $26
	sub_s	$25, $4, $6
	sub_s	$f7, $f11, $f17
	sub_s	$f13, $f9, $f14
	sub_s	$3, $3, $26
	.loc	6 136 29	#@in 138
	mul_s	$4, $26, $25
	sub_s	$f15, $8, $f7
	.loc	6 136 29	#@in 139
	mul_s	$f19, $f7, $f13
	sub_s	$8, $12, $25
	.loc	6 136 25	#@in 138
	sub_s	$12, $f16, $4
	.loc	6 136 40	#@in 138
	mul_s	$25, $3, $25
	sub_s	$f17, $11, $f13
	.loc	6 136 25	#@in 139
	sub_s	$f19, $7, $f19
	.loc	6 136 40	#@in 139
	mul_s	$1, $f15, $f13
	.loc	6 136 24	#@in 138
	sub_s	$11, $12, $25
	.loc	6 136 51	#@in 138
	mul_s	$12, $26, $8
	.loc	6 136 24	#@in 139
	sub_s	$f19, $f19, $1
	.loc	6 136 51	#@in 139
	mul_s	$25, $f7, $f17
	.loc	6 136 12	#@in 138
	mul_s	$8, $3, $8
	.loc	6 136 23	#@in 138
	sub_s	$11, $11, $12
	.loc	6 136 12	#@in 139
	mul_s	$12, $f15, $f17
	.loc	6 136 23	#@in 139
	sub_s	$25, $f19, $25
	.loc	6 136 12	#@in 138
	sub_s	$8, $8, $11
	.loc	6 136 12	#@in 139
	sub_s	$11, $12, $25
	.loc	6 145 13	#@in 137
	sub_s	$26, $8, $11
.trax_main.256:
	.loc	6 204 14	#@in 130
	c_olt_s	$f4, $zero
.trax_main.256.d:
	bc1t	.trax_main.263.d
	.loc	6 204 52	#@in 130
	c_olt_s	$zero, $f4
.trax_main.258:
	.loc	6 204 26	#@in 130
	c_olt_s	$24, $zero
	bc1t	.trax_main.263.d
	.loc	6 204 52	#@in 130
	c_olt_s	$zero, $f4
.trax_main.260:
	.loc	6 204 38	#@in 130
	c_olt_s	$26, $zero
	bc1f	.trax_main.270.d
	.loc	6 206 17	#@in 130
	add_s	$8, $f4, $24
.trax_main.263:
	.loc	6 204 52	#@in 130
	c_olt_s	$zero, $f4
.trax_main.263.d:
	bc1f	.trax_main.265
	lw	$3, 128($sp)
.trax_main.264:
	move	$4, $5
	lw	$6, 128($sp)
	j	.trax_main.283
	lw	$f0, 128($sp)
.trax_main.265:
	.loc	6 204 64	#@in 130
	c_olt_s	$zero, $24
	bc1f	.trax_main.267
	lw	$3, 128($sp)
.trax_main.266:
	move	$4, $5
	lw	$6, 128($sp)
	j	.trax_main.283
	lw	$f0, 128($sp)
.trax_main.267:
	.loc	6 204 76	#@in 130
	c_olt_s	$zero, $26
	bc1f	.trax_main.270
	lw	$3, 128($sp)
.trax_main.268:
	move	$4, $5
	lw	$6, 128($sp)
	j	.trax_main.283
	lw	$f0, 128($sp)
.trax_main.270:
	.loc	6 206 17	#@in 130
	add_s	$8, $f4, $24
.trax_main.270.d:
	add_s	$f12, $8, $26
	.loc	6 207 11	#@in 130
	and_m	$8, $f12, $f8
	.loc	6 207 24	#@in 130
	c_olt_s	$zero, $8
	bc1t	.trax_main.272.d
	FPINV	$8, $f0
.trax_main.271:
	lw	$3, 128($sp)
	move	$4, $5
	lw	$6, 128($sp)
	j	.trax_main.283
	lw	$f0, 128($sp)
.trax_main.272:
	FPINV	$8, $f0
.trax_main.272.d:
	mul_s	$11, $8, $13
	mul_s	$12, $8, $27
	mul_s	$11, $f4, $11
	mul_s	$12, $24, $12
	mul_s	$8, $8, $15
	add_s	$11, $11, $12
	mul_s	$8, $26, $8
	.loc	6 211 16	#@in 130
	c_olt_s	$f12, $zero
	bc1f	.trax_main.275
	add_s	$8, $11, $8
.trax_main.273:
	.loc	6 211 29	#@in 130
	neg_s	$8, $8
.trax_main.275:
	.loc	6 212 16	#@in 130
	c_olt_s	$f12, $zero
	bc1f	.trax_main.278
	move	$11, $f12
.trax_main.277:
	.loc	6 212 29	#@in 130
	neg_s	$11, $f12
.trax_main.278:
	mul_s	$12, $zero, $11
	.loc	6 213 16	#@in 130
	c_olt_s	$12, $8
	bc1t	.trax_main.280.d
	mul_s	$12, $5, $11
.trax_main.279:
	lw	$3, 128($sp)
	move	$4, $5
	lw	$6, 128($sp)
	j	.trax_main.283
	lw	$f0, 128($sp)
.trax_main.280:
	mul_s	$12, $5, $11
.trax_main.280.d:
	.loc	6 213 35	#@in 130
	c_ole_s	$8, $12
	bc1t	.trax_main.282.d
	FPINV	$11, $f0
.trax_main.281:
	lw	$3, 128($sp)
	move	$4, $5
	lw	$6, 128($sp)
	j	.trax_main.283
	lw	$f0, 128($sp)
.trax_main.282:
	FPINV	$11, $f0
.trax_main.282.d:
	FPINV	$8, $f12
	mul_s	$25, $11, $13
	mul_s	$27, $11, $27
	mul_s	$13, $f4, $25
	mul_s	$25, $24, $27
	mul_s	$12, $11, $15
	add_s	$11, $13, $25
	mul_s	$13, $26, $12
	.loc	6 232 12	#@in 130
	mul_s	$3, $f4, $8
	add_s	$12, $11, $13
	.loc	6 233 12	#@in 130
	mul_s	$6, $24, $8
	.loc	6 216 15	#@in 130
	mul_s	$4, $12, $8
	.loc	6 234 12	#@in 130
	mul_s	$f0, $26, $8
.trax_main.283:
	.loc	3 53 57	#@in 141
	LOAD	$12, $f25, 0
	.loc	3 53 73	#@in 141
	LOAD	$24, $f25, 1
	.loc	3 53 57	#@in 142
	LOAD	$15, $f25, 3
	.loc	3 53 73	#@in 142
	LOAD	$27, $f25, 4
	.loc	3 53 89	#@in 141
	LOAD	$8, $f25, 2
	.loc	3 53 89	#@in 142
	LOAD	$11, $f25, 5
	.loc	3 53 57	#@in 143
	LOAD	$25, $f25, 6
	.loc	3 53 73	#@in 143
	LOAD	$26, $f25, 7
	.loc	3 53 89	#@in 143
	LOAD	$13, $f25, 8
	.loc	3 25 72	#@in 144
	mul_s	$12, $12, $3
	.loc	3 25 72	#@in 145
	mul_s	$15, $15, $6
	.loc	3 25 81	#@in 144
	mul_s	$7, $24, $3
	.loc	3 25 81	#@in 145
	mul_s	$f1, $27, $6
	.loc	5 81 31	#@in 118
	and_m	$4, $12, $f8
	.loc	5 81 45	#@in 118
	and_m	$f3, $15, $f8
	.loc	3 25 72	#@in 146
	mul_s	$24, $25, $f0
	.loc	5 82 31	#@in 118
	and_m	$25, $7, $f8
	.loc	5 82 45	#@in 118
	and_m	$27, $f1, $f8
	.loc	3 25 81	#@in 146
	mul_s	$f7, $26, $f0
	.loc	3 25 90	#@in 144
	mul_s	$8, $8, $3
	.loc	3 25 90	#@in 145
	mul_s	$11, $11, $6
	.loc	5 81 31	#@in 118
	add_s	$f3, $4, $f3
	.loc	5 82 31	#@in 118
	add_s	$26, $25, $27
	.loc	5 81 59	#@in 118
	and_m	$f4, $24, $f8
	.loc	5 82 59	#@in 118
	and_m	$3, $f7, $f8
	.loc	5 83 31	#@in 118
	and_m	$25, $8, $f8
	.loc	5 83 45	#@in 118
	and_m	$27, $11, $f8
	.loc	3 25 90	#@in 146
	mul_s	$13, $13, $f0
	.loc	5 81 31	#@in 118
	add_s	$f5, $f3, $f4
	.loc	5 82 31	#@in 118
	add_s	$6, $26, $3
	.loc	5 83 31	#@in 118
	add_s	$25, $25, $27
	.loc	5 83 59	#@in 118
	and_m	$26, $13, $f8
	lw	$27, 176($sp)
	mul_s	$f9, $27, $f5
	move	$f16, $27
	mul_s	$f0, $f16, $6
	.loc	5 83 31	#@in 118
	add_s	$26, $25, $26
	lw	$f5, 20($sp)
	.loc	5 84 15	#@in 118
	and_m	$23, $f5, $f8
	lw	$f28, 24($sp)
	sw	$23, 132($sp)
	.loc	5 84 33	#@in 118
	and_m	$f21, $f28, $f8
	.loc	5 84 15	#@in 118
	mul_s	$f3, $23, $f9
	.loc	5 84 33	#@in 118
	mul_s	$f4, $f21, $f0
	lw	$25, 176($sp)
	sw	$f21, 180($sp)
	mul_s	$3, $25, $26
	lw	$f27, 28($sp)
	.loc	5 84 51	#@in 118
	and_m	$f6, $f27, $f8
	sw	$f6, 172($sp)
	.loc	5 84 15	#@in 118
	add_s	$4, $f3, $f4
	.loc	5 84 51	#@in 118
	mul_s	$6, $f6, $3
	add_s	$1, $12, $15
	.loc	5 84 15	#@in 118
	add_s	$f6, $4, $6
	add_s	$4, $1, $24
	.loc	5 85 33	#@in 118
	mul_s	$3, $f6, $f5
	.loc	5 60 12	#@in 147
	c_olt_s	$zero, $3
	bc1f	.trax_main.289
	add_s	$26, $4, $3
.trax_main.284:
	.loc	5 44 15	#@in 148
	and_m	$12, $26, $f8
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 148
	c_olt_s	$12, $16
	bc1f	.trax_main.286
	lw	$f5, 148($sp)
.trax_main.285:
	sw	$16, 168($sp)
	add_s	$26, $26, $f5
	.loc	5 46 16	#@in 148
	j	.trax_main.297
	lw	$f4, 156($sp)
.trax_main.286:
	lw	$f18, 164($sp)
	.loc	5 47 13	#@in 148
	c_olt_s	$12, $f18
	bc1f	.trax_main.288
	sw	$16, 168($sp)
.trax_main.287:
	lw	$f10, 160($sp)
	sw	$f18, 164($sp)
	mul_s	$12, $26, $f10
	.loc	5 49 21	#@in 148
	and_m	$15, $12, $f8
	lw	$f4, 156($sp)
	mul_s	$15, $15, $f4
	.loc	5 49 17	#@in 148
	add_s	$15, $12, $15
	lw	$20, 152($sp)
	.loc	5 49 16	#@in 148
	j	.trax_main.297
	mul_s	$26, $15, $20
.trax_main.288:
	lw	$f4, 156($sp)
	sw	$f18, 164($sp)
	mul_s	$3, $12, $f4
	.loc	5 51 12	#@in 148
	j	.trax_main.297
	add_s	$26, $26, $3
.trax_main.289:
	.loc	5 60 45	#@in 147
	c_olt_s	$3, $zero
	bc1f	.trax_main.297
	lw	$f4, 156($sp)
.trax_main.290:
	.loc	5 54 70	#@in 149
	neg_s	$f3, $26
	.loc	5 44 15	#@in 150
	and_m	$f12, $f3, $f8
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 150
	c_olt_s	$f12, $16
	bc1f	.trax_main.292
	lw	$f5, 148($sp)
.trax_main.291:
	.loc	5 46 16	#@in 150
	j	.trax_main.295
	add_s	$f9, $f3, $f5
.trax_main.292:
	lw	$f18, 164($sp)
	.loc	5 47 13	#@in 150
	c_olt_s	$f12, $f18
	bc1f	.trax_main.294
	lw	$f10, 160($sp)
.trax_main.293:
	mul_s	$f12, $f3, $f10
	.loc	5 49 21	#@in 150
	and_m	$f15, $f12, $f8
	mul_s	$f15, $f15, $f4
	.loc	5 49 17	#@in 150
	add_s	$f14, $f12, $f15
	lw	$20, 152($sp)
	.loc	5 49 16	#@in 150
	j	.trax_main.295
	mul_s	$f9, $f14, $20
.trax_main.294:
	mul_s	$12, $f12, $f4
	.loc	5 51 12	#@in 150
	add_s	$f9, $f3, $12
.trax_main.295:
	.loc	5 54 55	#@in 149
	neg_s	$26, $f9
.trax_main.297:
	add_s	$f9, $7, $f1
	lw	$f28, 24($sp)
	.loc	5 85 61	#@in 118
	mul_s	$f5, $f6, $f28
	add_s	$f7, $f9, $f7
	.loc	5 60 12	#@in 151
	c_olt_s	$zero, $f5
	bc1f	.trax_main.303
	add_s	$3, $f7, $f5
.trax_main.298:
	.loc	5 44 15	#@in 152
	and_m	$4, $3, $f8
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 152
	c_olt_s	$4, $16
	bc1f	.trax_main.300
	lw	$f5, 148($sp)
.trax_main.299:
	.loc	5 46 16	#@in 152
	j	.trax_main.311
	add_s	$3, $3, $f5
.trax_main.300:
	lw	$f18, 164($sp)
	.loc	5 47 13	#@in 152
	c_olt_s	$4, $f18
	bc1f	.trax_main.302
	lw	$f10, 160($sp)
.trax_main.301:
	mul_s	$4, $3, $f10
	.loc	5 49 21	#@in 152
	and_m	$7, $4, $f8
	mul_s	$7, $7, $f4
	.loc	5 49 17	#@in 152
	add_s	$6, $4, $7
	lw	$20, 152($sp)
	.loc	5 49 16	#@in 152
	j	.trax_main.311
	mul_s	$3, $6, $20
.trax_main.302:
	mul_s	$f7, $4, $f4
	.loc	5 51 12	#@in 152
	j	.trax_main.311
	add_s	$3, $3, $f7
.trax_main.303:
	.loc	5 60 45	#@in 151
	c_olt_s	$f5, $zero
	bc1f	.trax_main.311
	.loc	5 54 70	#@in 153
	neg_s	$f14, $3
.trax_main.304:
	.loc	5 44 15	#@in 154
	and_m	$12, $f14, $f8
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 154
	c_olt_s	$12, $16
	bc1f	.trax_main.306
	lw	$f5, 148($sp)
.trax_main.305:
	.loc	5 46 16	#@in 154
	j	.trax_main.309
	add_s	$12, $f14, $f5
.trax_main.306:
	lw	$f18, 164($sp)
	.loc	5 47 13	#@in 154
	c_olt_s	$12, $f18
	bc1f	.trax_main.308
	lw	$f10, 160($sp)
.trax_main.307:
	mul_s	$12, $f14, $f10
	.loc	5 49 21	#@in 154
	and_m	$15, $12, $f8
	mul_s	$15, $15, $f4
	.loc	5 49 17	#@in 154
	add_s	$12, $12, $15
	lw	$20, 152($sp)
	.loc	5 49 16	#@in 154
	j	.trax_main.309
	mul_s	$12, $12, $20
.trax_main.308:
	mul_s	$12, $12, $f4
	.loc	5 51 12	#@in 154
	add_s	$12, $f14, $12
.trax_main.309:
	.loc	5 54 55	#@in 153
	neg_s	$3, $12
.trax_main.311:
	add_s	$f15, $8, $11
	lw	$f27, 28($sp)
	.loc	5 85 89	#@in 118
	mul_s	$f14, $f6, $f27
	add_s	$f16, $f15, $13
	.loc	5 60 12	#@in 155
	c_olt_s	$zero, $f14
	bc1f	.trax_main.317
	add_s	$f16, $f16, $f14
.trax_main.312:
	.loc	5 44 15	#@in 156
	and_m	$f6, $f16, $f8
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 156
	c_olt_s	$f6, $16
	bc1f	.trax_main.314
	lw	$f5, 148($sp)
.trax_main.313:
	add_s	$f16, $f16, $f5
	.loc	5 46 16	#@in 156
	j	.trax_main.325
	lw	$7, 232($sp)
.trax_main.314:
	lw	$f18, 164($sp)
	.loc	5 47 13	#@in 156
	c_olt_s	$f6, $f18
	bc1f	.trax_main.316
	lw	$f10, 160($sp)
.trax_main.315:
	mul_s	$f6, $f16, $f10
	.loc	5 49 21	#@in 156
	and_m	$f9, $f6, $f8
	mul_s	$f9, $f9, $f4
	.loc	5 49 17	#@in 156
	add_s	$f9, $f6, $f9
	lw	$20, 152($sp)
	mul_s	$f16, $f9, $20
	.loc	5 49 16	#@in 156
	j	.trax_main.325
	lw	$7, 232($sp)
.trax_main.316:
	mul_s	$f17, $f6, $f4
	.loc	5 51 12	#@in 156
	add_s	$f16, $f16, $f17
	j	.trax_main.325
	lw	$7, 232($sp)
.trax_main.317:
	.loc	5 60 45	#@in 155
	c_olt_s	$f14, $zero
	bc1f	.trax_main.324
	.loc	5 54 70	#@in 157
	neg_s	$8, $f16
.trax_main.318:
	.loc	5 44 15	#@in 158
	and_m	$11, $8, $f8
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 158
	c_olt_s	$11, $16
	bc1f	.trax_main.320
	lw	$f5, 148($sp)
.trax_main.319:
	.loc	5 46 16	#@in 158
	j	.trax_main.323
	add_s	$8, $8, $f5
.trax_main.320:
	lw	$f18, 164($sp)
	.loc	5 47 13	#@in 158
	c_olt_s	$11, $f18
	bc1f	.trax_main.322
	lw	$f10, 160($sp)
.trax_main.321:
	mul_s	$8, $8, $f10
	.loc	5 49 21	#@in 158
	and_m	$11, $8, $f8
	mul_s	$11, $11, $f4
	.loc	5 49 17	#@in 158
	add_s	$8, $8, $11
	lw	$20, 152($sp)
	.loc	5 49 16	#@in 158
	j	.trax_main.323
	mul_s	$8, $8, $20
.trax_main.322:
	mul_s	$11, $11, $f4
	.loc	5 51 12	#@in 158
	add_s	$8, $8, $11
.trax_main.323:
	.loc	5 54 55	#@in 157
	neg_s	$f16, $8
	.loc	5 60 45	#@in 155
	j	.trax_main.325
	lw	$7, 232($sp)
.trax_main.324:
	lw	$7, 232($sp)
.trax_main.325:
	.loc	3 53 57	#@in 160
	LOAD	$8, $7, 0
	sw	$7, 232($sp)
	.loc	3 53 73	#@in 160
	LOAD	$11, $7, 1
	.loc	3 53 89	#@in 160
	LOAD	$12, $7, 2
	.loc	3 23 76	#@in 162
	sub_s	$8, $8, $26
	.loc	3 23 87	#@in 162
	sub_s	$11, $11, $3
	.loc	3 27 67	#@in 164
	mul_s	$13, $8, $8
	.loc	3 27 79	#@in 164
	mul_s	$15, $11, $11
	.loc	3 23 98	#@in 162
	sub_s	$12, $12, $f16
	.loc	3 27 67	#@in 164
	add_s	$13, $13, $15
	.loc	3 27 91	#@in 164
	mul_s	$15, $12, $12
	.loc	3 27 67	#@in 164
	add_s	$15, $13, $15
	FPINVSQRT	$13, $15
	.loc	3 25 72	#@in 165
	mul_s	$6, $8, $13
	.loc	3 25 81	#@in 165
	mul_s	$24, $11, $13
	lw	$f5, 20($sp)
	.loc	3 27 67	#@in 166
	mul_s	$8, $f5, $6
	lw	$f28, 24($sp)
	.loc	3 27 79	#@in 166
	mul_s	$11, $f28, $24
	.loc	3 25 90	#@in 165
	mul_s	$7, $12, $13
	.loc	3 27 67	#@in 166
	add_s	$8, $8, $11
	lw	$f27, 28($sp)
	.loc	3 27 91	#@in 166
	mul_s	$11, $f27, $7
	.loc	3 27 67	#@in 166
	add_s	$f3, $8, $11
	.loc	8 85 16	#@in 13
	c_ole_s	$f3, $zero
	bc1f	.trax_main.327
	.loc	11 58 12	#@in 167
	FPSQRT	$f17, $15
.trax_main.326:
	lw	$3, 128($sp)
	lw	$6, 196($sp)
	.loc	8 85 16	#@in 13
	j	.trax_main.431
	lw	$f1, 192($sp)
.trax_main.327:
	.loc	6 94 16	#@in 168
	and_m	$f6, $6, $f8
	.loc	6 94 37	#@in 168
	and_m	$f9, $24, $f8
	.loc	6 95 12	#@in 169
	c_ole_s	$f9, $f6
	bc1f	.trax_main.332
	sw	$f3, 32($sp)
.trax_main.329:
	.loc	6 94 58	#@in 168
	and_m	$8, $7, $f8
	.loc	6 95 12	#@in 169
	c_ole_s	$8, $f6
	bc1f	.trax_main.332
	lw	$8, 188($sp)
.trax_main.330:
	j	.trax_main.333
	lw	$f0, 128($sp)
.trax_main.332:
	and_m	$8, $7, $f8
	c_ole_s	$8, $f9
	lw	$8, 188($sp)
	lw	$f5, 148($sp)
	move	$f0, $8
	movt	$f0, $f5, $fcc0
.trax_main.333:
	lw	$8, 188($sp)
	.loc	6 96 12	#@in 169
	bne	$f0, $8, .trax_main.335.d
	addiu	$f19, $f0, 1
.trax_main.334:
	lw	$8, 188($sp)
	j	.trax_main.336
	lw	$f19, 128($sp)
.trax_main.335:
	addiu	$f19, $f0, 1
.trax_main.335.d:
	lw	$8, 188($sp)
.trax_main.336:
	lw	$8, 188($sp)
	.loc	6 97 12	#@in 169
	beq	$f19, $8, .trax_main.339
	lw	$f29, 128($sp)
.trax_main.338:
	addiu	$f29, $f19, 1
.trax_main.339:
	.loc	6 89 59	#@in 170
	beqz	$f0, .trax_main.342
	move	$8, $6
.trax_main.341:
	xori	$25, $f0, 1
	move	$8, $7
	movz	$8, $24, $25
.trax_main.342:
	c_olt_s	$8, $zero
	move	$27, $f19
	movt	$27, $f29, $fcc0
	.loc	6 89 59	#@in 171
	beqz	$27, .trax_main.345
	move	$12, $6
.trax_main.344:
	xori	$4, $27, 1
	move	$12, $7
	movz	$12, $24, $4
.trax_main.345:
	c_olt_s	$8, $zero
	movt	$f29, $f19, $fcc0
	.loc	6 89 59	#@in 172
	beqz	$f29, .trax_main.348
	move	$13, $6
.trax_main.347:
	xori	$f1, $f29, 1
	move	$13, $7
	movz	$13, $24, $f1
.trax_main.348:
	.loc	6 89 59	#@in 173
	beqz	$27, .trax_main.351
	move	$4, $26
.trax_main.350:
	xori	$f3, $27, 1
	move	$4, $f16
	movz	$4, $3, $f3
.trax_main.351:
	.loc	6 89 59	#@in 174
	beqz	$f29, .trax_main.354
	move	$f20, $26
.trax_main.353:
	xori	$f5, $f29, 1
	move	$f20, $f16
	movz	$f20, $3, $f5
.trax_main.354:
	.loc	6 89 59	#@in 175
	beqz	$f0, .trax_main.357
	move	$f13, $26
.trax_main.356:
	xori	$f10, $f0, 1
	move	$f13, $f16
	movz	$f13, $3, $f10
.trax_main.357:
	.loc	10 31 16	#@in 177
	sub_s	$f10, $26, $26
	.loc	10 31 38	#@in 177
	sub_s	$f12, $3, $3
	.loc	10 31 60	#@in 177
	sub_s	$f11, $f16, $f16
	add_s	$f12, $f10, $f12
	.loc	10 31 82	#@in 177
	sub_s	$f10, $6, $6
	add_s	$f12, $f12, $f11
	.loc	10 31 104	#@in 177
	sub_s	$f11, $24, $24
	add_s	$f10, $f12, $f10
	.loc	10 31 126	#@in 177
	sub_s	$f12, $7, $7
	add_s	$f10, $f10, $f11
	add_s	$f10, $f10, $f12
	.loc	10 32 12	#@in 177
	c_eq_s	$f10, $zero
	bc1f	.trax_main.360
	lw	$f18, 128($sp)
.trax_main.359:
	.loc	10 32 25	#@in 177
	add_s	$f9, $f6, $f9
	and_m	$f10, $7, $f8
	add_s	$f9, $f9, $f10
	c_olt_s	$zero, $f9
	lw	$f5, 148($sp)
	move	$f18, $f5
	movf	$f18, $zero, $fcc0
.trax_main.360:
	.loc	10 44 12	#@in 176
	beqz	$f18, .trax_main.363
	lw	$11, 128($sp)
.trax_main.362:
	c_ole_s	$zero, $f17
	lw	$f5, 148($sp)
	move	$11, $f5
	movf	$11, $zero, $fcc0
.trax_main.363:
	.loc	7 84 10	#@in 15
	bnez	$11, .trax_main.365
	lw	$f22, 128($sp)
.trax_main.364:
	lw	$8, 128($sp)
	j	.trax_main.430
	lw	$3, 32($sp)
.trax_main.365:
	FPINV	$15, $6
	FPINV	$11, $24
	FPINV	$f7, $7
	c_olt_s	$15, $zero
	lw	$f12, 88($sp)
	lw	$f22, 128($sp)
	move	$f11, $f22
	movt	$f11, $f12, $fcc0
	c_olt_s	$11, $zero
	move	$f15, $f22
	movt	$f15, $f12, $fcc0
	subu	$fp, $f12, $f11
	c_olt_s	$f7, $zero
	.loc	10 71 59	#@in 179
	addu	$24, $2, $fp
	lw	$6, 228($sp)
	sw	$fp, 208($sp)
	subu	$17, $6, $f15
	move	$7, $f22
	movt	$7, $f12, $fcc0
	LOAD	$f1, $24, 0
	.loc	10 72 63	#@in 179
	addu	$25, $2, $17
	lw	$f3, 224($sp)
	sw	$17, 204($sp)
	subu	$1, $f3, $7
	sw	$1, 200($sp)
	.loc	10 71 17	#@in 179
	addu	$24, $2, $f11
	.loc	10 72 63	#@in 179
	LOAD	$f9, $25, 0
	.loc	10 73 63	#@in 179
	addu	$25, $2, $1
	.loc	10 71 17	#@in 179
	LOAD	$6, $24, 0
	addu	$24, $2, $f15
	.loc	10 73 63	#@in 179
	LOAD	$f18, $25, 0
	.loc	10 72 17	#@in 179
	LOAD	$25, $24, 1
	addu	$24, $2, $7
	.loc	10 73 17	#@in 179
	LOAD	$24, $24, 2
	.loc	10 71 59	#@in 179
	sub_s	$f12, $f1, $26
	.loc	10 72 63	#@in 179
	sub_s	$f19, $f9, $3
	.loc	10 71 17	#@in 179
	sub_s	$6, $6, $26
	.loc	10 73 63	#@in 179
	sub_s	$f1, $f18, $f16
	.loc	10 71 58	#@in 179
	mul_s	$f18, $f12, $15
	.loc	10 72 17	#@in 179
	sub_s	$25, $25, $3
	.loc	10 72 62	#@in 179
	mul_s	$f3, $f19, $11
	.loc	10 73 17	#@in 179
	sub_s	$24, $24, $f16
	.loc	10 71 16	#@in 179
	mul_s	$6, $6, $15
	.loc	10 73 62	#@in 179
	mul_s	$f1, $f1, $f7
	mul_s	$f5, $f18, $19
	.loc	10 72 16	#@in 179
	mul_s	$25, $25, $11
	mul_s	$f3, $f3, $19
	.loc	10 73 16	#@in 179
	mul_s	$24, $24, $f7
	FPMAX	$1, $6, $zero
	mul_s	$6, $f1, $19
	.loc	10 76 28	#@in 179
	FPMIN	$f1, $f5, $f17
	.loc	10 75 20	#@in 179
	FPMAX	$25, $25, $1
	.loc	10 76 20	#@in 179
	FPMIN	$1, $f3, $f1
	.loc	10 75 12	#@in 179
	FPMAX	$24, $24, $25
	.loc	10 76 12	#@in 179
	FPMIN	$25, $6, $1
	.loc	10 87 12	#@in 178
	c_ole_s	$24, $25
	bc1t	.trax_main.367.d
	.loc	4 10 17	#@in 15
	c_ole_s	$5, $24
.trax_main.366:
	lw	$8, 128($sp)
	lw	$3, 32($sp)
	.loc	10 87 12	#@in 178
	j	.trax_main.430
	lw	$f22, 128($sp)
.trax_main.367:
	.loc	4 10 17	#@in 15
	c_ole_s	$5, $24
.trax_main.367.d:
	bc1f	.trax_main.369
	lw	$f22, 128($sp)
.trax_main.368:
	lw	$8, 128($sp)
	j	.trax_main.430
	lw	$3, 32($sp)
.trax_main.369:
	.loc	11 48 12	#@in 180
	div_s	$f23, $12, $8
	.loc	11 48 12	#@in 181
	div_s	$f14, $13, $8
	FPINV	$f21, $8
	.loc	7 80 26	#@in 15
	addiu	$f6, $sp, 1360
	lw	$13, 128($sp)
	lw	$23, 128($sp)
.trax_main.370:
	sll	$8, $23, 3
	.loc	7 87 20	#@in 15
	addu	$12, $2, $8
	.loc	7 88 21	#@in 15
	LOAD	$8, $12, 6
	.loc	7 90 21	#@in 15
	bgez	$8, .trax_main.379
	.loc	7 89 21	#@in 15
	LOAD	$23, $12, 7
.trax_main.371:
	sll	$12, $23, 3
	.loc	7 91 41	#@in 15
	addu	$12, $2, $12
	lw	$fp, 208($sp)
	.loc	10 71 59	#@in 183
	addu	$f1, $12, $fp
	LOAD	$8, $f1, 0
	lw	$17, 204($sp)
	.loc	10 72 63	#@in 183
	addu	$6, $12, $17
	.loc	10 71 17	#@in 183
	addu	$24, $12, $f11
	.loc	10 72 63	#@in 183
	LOAD	$f5, $6, 0
	lw	$1, 200($sp)
	.loc	10 73 63	#@in 183
	addu	$f12, $12, $1
	.loc	10 71 17	#@in 183
	LOAD	$f3, $24, 0
	addu	$25, $12, $f15
	.loc	10 73 63	#@in 183
	LOAD	$f18, $f12, 0
	.loc	10 71 59	#@in 185
	LOAD	$f10, $f1, 8
	.loc	10 72 17	#@in 183
	LOAD	$f1, $25, 1
	addu	$f19, $12, $7
	.loc	10 72 63	#@in 185
	LOAD	$f9, $6, 8
	.loc	10 73 17	#@in 183
	LOAD	$6, $f19, 2
	.loc	10 71 17	#@in 185
	LOAD	$24, $24, 8
	.loc	10 73 63	#@in 185
	LOAD	$f12, $f12, 8
	.loc	10 71 59	#@in 183
	sub_s	$f22, $8, $26
	.loc	10 72 17	#@in 185
	LOAD	$12, $25, 9
	.loc	10 72 63	#@in 183
	sub_s	$f27, $f5, $3
	.loc	10 73 17	#@in 185
	LOAD	$8, $f19, 10
	.loc	10 71 17	#@in 183
	sub_s	$f3, $f3, $26
	.loc	10 73 63	#@in 183
	sub_s	$f5, $f18, $f16
	.loc	10 71 58	#@in 183
	mul_s	$f19, $f22, $15
	sub_s	$f18, $f10, $26
	.loc	10 72 17	#@in 183
	sub_s	$25, $f1, $3
	.loc	10 72 62	#@in 183
	mul_s	$20, $f27, $11
	sub_s	$f9, $f9, $3
	.loc	10 73 17	#@in 183
	sub_s	$f1, $6, $f16
	.loc	10 71 16	#@in 183
	mul_s	$f10, $f3, $15
	.loc	10 73 62	#@in 183
	mul_s	$16, $f5, $f7
	mul_s	$f22, $f19, $19
	sub_s	$f3, $24, $26
	sub_s	$f5, $f12, $f16
	mul_s	$f18, $f18, $15
	.loc	10 72 16	#@in 183
	mul_s	$6, $25, $11
	mul_s	$24, $20, $19
	sub_s	$12, $12, $3
	mul_s	$f9, $f9, $11
	.loc	10 73 16	#@in 183
	mul_s	$f1, $f1, $f7
	FPMAX	$f19, $f10, $zero
	mul_s	$f10, $16, $19
	.loc	10 76 28	#@in 183
	FPMIN	$16, $f22, $f17
	sub_s	$25, $8, $f16
	mul_s	$f3, $f3, $15
	mul_s	$f5, $f5, $f7
	mul_s	$f12, $f18, $19
	.loc	10 75 20	#@in 183
	FPMAX	$f18, $6, $f19
	.loc	10 76 20	#@in 183
	FPMIN	$6, $24, $16
	mul_s	$12, $12, $11
	mul_s	$24, $f9, $19
	.loc	10 75 12	#@in 183
	FPMAX	$8, $f1, $f18
	.loc	10 76 12	#@in 183
	FPMIN	$f1, $f10, $6
	mul_s	$25, $25, $f7
	FPMAX	$1, $f3, $zero
	mul_s	$6, $f5, $19
	FPMIN	$f3, $f12, $f17
	c_ole_s	$8, $f1
	FPMAX	$1, $12, $1
	FPMIN	$12, $24, $f3
	movf	$8, $5, $fcc0
	FPMAX	$25, $25, $1
	FPMIN	$12, $6, $12
	c_ole_s	$25, $12
	movf	$25, $5, $fcc0
	.loc	7 93 17	#@in 15
	c_olt_s	$8, $5
	bc1f	.trax_main.375
	addiu	$24, $23, 1
.trax_main.372:
	.loc	7 93 23	#@in 15
	c_olt_s	$25, $5
	bc1f	.trax_main.378
	sll	$1, $13, 2
.trax_main.374:
	.loc	7 94 17	#@in 15
	addu	$1, $f6, $1
	sw	$24, 0($1)
	.loc	7 95 17	#@in 15
	j	.trax_main.370
	addiu	$13, $13, 1
.trax_main.375:
	.loc	7 98 23	#@in 15
	c_olt_s	$25, $5
	bc1f	.trax_main.427
	nop
.trax_main.378:
	c_olt_s	$8, $5
	movt	$24, $23, $fcc0
	.loc	7 99 24	#@in 15
	j	.trax_main.370
	move	$23, $24
.trax_main.379:
	lw	$f31, 220($sp)
	mul	$25, $8, $f31
	addu	$25, $23, $25
	.loc	7 103 33	#@in 15
	blez	$8, .trax_main.427
	addiu	$f12, $25, -11
.trax_main.382:
	.loc	6 184 14	#@in 18
	addu	$6, $23, $27
	.loc	6 184 30	#@in 18
	addu	$f5, $23, $f29
	.loc	6 184 46	#@in 18
	addu	$f10, $23, $f0
	.loc	6 185 17	#@in 18
	LOAD	$f9, $6, 0
	.loc	6 185 37	#@in 18
	LOAD	$f3, $f5, 0
	.loc	6 185 57	#@in 18
	LOAD	$f26, $f10, 0
	.loc	6 186 17	#@in 18
	LOAD	$8, $6, 3
	.loc	6 186 37	#@in 18
	LOAD	$12, $f5, 3
	.loc	6 186 57	#@in 18
	LOAD	$f1, $f10, 3
	.loc	6 187 17	#@in 18
	LOAD	$6, $6, 6
	.loc	6 187 37	#@in 18
	LOAD	$24, $f5, 6
	.loc	6 187 57	#@in 18
	LOAD	$f5, $f10, 6
	.loc	6 191 96	#@in 18
	sub_s	$25, $f1, $f26
	.loc	6 191 85	#@in 18
	sub_s	$f10, $12, $f3
	.loc	6 191 48	#@in 18
	sub_s	$f18, $24, $f3
	.loc	6 191 59	#@in 18
	sub_s	$20, $f5, $f26
	.loc	6 191 74	#@in 18
	sub_s	$16, $8, $f9
	.loc	6 191 37	#@in 18
	sub_s	$f19, $6, $f9
	.loc	3 31 15	#@in 186
	mul_s	$17, $f18, $25
	.loc	3 31 27	#@in 186
	mul_s	$1, $20, $f10
	.loc	3 31 38	#@in 186
	mul_s	$20, $20, $16
	.loc	3 31 50	#@in 186
	mul_s	$fp, $f19, $25
	.loc	3 31 15	#@in 186
	sub_s	$25, $17, $1
	.loc	3 31 38	#@in 186
	sub_s	$17, $20, $fp
	.loc	3 31 61	#@in 186
	mul_s	$f10, $f19, $f10
	.loc	3 31 73	#@in 186
	mul_s	$f19, $f18, $16
	.loc	3 27 67	#@in 187
	mul_s	$f18, $25, $25
	.loc	3 27 79	#@in 187
	mul_s	$25, $17, $17
	.loc	3 31 61	#@in 186
	sub_s	$f10, $f10, $f19
	.loc	3 27 67	#@in 187
	add_s	$f18, $f18, $25
	.loc	3 27 91	#@in 187
	mul_s	$f10, $f10, $f10
	.loc	3 27 67	#@in 187
	add_s	$f10, $f18, $f10
	.loc	6 192 29	#@in 18
	c_eq_s	$f10, $zero
	bc1t	.trax_main.424
	.loc	6 197 52	#@in 18
	sub_s	$f31, $f5, $f13
.trax_main.384:
	.loc	6 196 52	#@in 18
	sub_s	$f1, $f1, $f13
	.loc	6 197 16	#@in 18
	sub_s	$f5, $6, $4
	.loc	6 200 21	#@in 18
	mul_s	$f10, $f23, $f31
	.loc	6 196 34	#@in 18
	sub_s	$f18, $12, $f20
	.loc	6 199 43	#@in 18
	mul_s	$f19, $f14, $f1
	.loc	6 197 34	#@in 18
	sub_s	$6, $24, $f20
	.loc	6 200 43	#@in 18
	mul_s	$24, $f14, $f31
	.loc	6 196 16	#@in 18
	sub_s	$8, $8, $4
	.loc	6 199 21	#@in 18
	mul_s	$25, $f23, $f1
	.loc	6 200 16	#@in 18
	sub_s	$12, $f5, $f10
	.loc	6 199 38	#@in 18
	sub_s	$f22, $f18, $f19
	.loc	6 200 38	#@in 18
	sub_s	$24, $6, $24
	.loc	6 199 16	#@in 18
	sub_s	$6, $8, $25
	.loc	6 143 15	#@in 188
	mul_s	$f27, $12, $f22
	.loc	6 143 23	#@in 188
	mul_s	$f5, $24, $6
	.loc	6 143 15	#@in 188
	sub_s	$8, $f27, $f5
	.loc	6 144 23	#@in 188
	c_eq_s	$8, $zero
	bc1f	.trax_main.387.d
	.loc	6 195 52	#@in 18
	sub_s	$f30, $f26, $f13
.trax_main.386:
	.loc	6 133 16	#@in 189
	mul_s	$f10, $18, $12
	.loc	6 133 34	#@in 189
	mul_s	$f18, $18, $f22
	.loc	6 133 16	#@in 190
	mul_s	$f19, $18, $24
	.loc	6 133 34	#@in 190
	mul_s	$16, $18, $6
	.loc	6 134 22	#@in 189
	sub_s	$8, $f10, $12
	.loc	6 134 42	#@in 189
	sub_s	$25, $f18, $f22
	.loc	6 134 22	#@in 190
	sub_s	$17, $f19, $24
	.loc	6 134 42	#@in 190
	sub_s	$20, $16, $6
	.loc	6 134 16	#@in 189
	sub_s	$8, $f10, $8
	.loc	6 134 36	#@in 189
	sub_s	$25, $f18, $25
	.loc	6 134 16	#@in 190
	sub_s	$f28, $f19, $17
	.loc	6 134 36	#@in 190
	sub_s	$f10, $16, $20
	.loc	6 135 16	#@in 189
	sub_s	$16, $12, $8
	.loc	6 136 29	#@in 189
	mul_s	$f19, $8, $25
	.loc	6 135 16	#@in 190
	sub_s	$f30, $24, $f28
	.loc	6 136 29	#@in 190
	mul_s	$20, $f28, $f10
	.loc	6 135 29	#@in 189
	sub_s	$f18, $f22, $25
	.loc	6 136 25	#@in 189
	sub_s	$f19, $f27, $f19
	.loc	6 136 40	#@in 189
	mul_s	$17, $16, $25
	.loc	6 135 29	#@in 190
	sub_s	$25, $6, $f10
	.loc	6 136 25	#@in 190
	sub_s	$f5, $f5, $20
	.loc	6 136 40	#@in 190
	mul_s	$f10, $f30, $f10
	.loc	6 136 24	#@in 189
	sub_s	$f19, $f19, $17
	.loc	6 136 51	#@in 189
	mul_s	$8, $8, $f18
	.loc	6 136 24	#@in 190
	sub_s	$f5, $f5, $f10
	.loc	6 136 51	#@in 190
	mul_s	$f10, $f28, $25
	.loc	6 136 12	#@in 189
	mul_s	$f18, $16, $f18
	.loc	6 136 23	#@in 189
	sub_s	$f19, $f19, $8
	.loc	6 136 12	#@in 190
	mul_s	$8, $f30, $25
	.loc	6 136 23	#@in 190
	sub_s	$f5, $f5, $f10
	.loc	6 136 12	#@in 189
	sub_s	$f10, $f18, $f19
	.loc	6 136 12	#@in 190
	sub_s	$f5, $8, $f5
	.loc	6 145 13	#@in 188
	sub_s	$8, $f10, $f5
.trax_main.387:
	.loc	6 195 52	#@in 18
	sub_s	$f30, $f26, $f13
.trax_main.387.d:
	.loc	6 195 16	#@in 18
	sub_s	$f5, $f9, $4
	.loc	6 198 21	#@in 18
	mul_s	$f9, $f23, $f30
	.loc	6 195 34	#@in 18
	sub_s	$f3, $f3, $f20
	.loc	6 198 43	#@in 18
	mul_s	$f10, $f14, $f30
	.loc	6 198 16	#@in 18
	sub_s	$f9, $f5, $f9
	.loc	6 198 38	#@in 18
	sub_s	$f3, $f3, $f10
	.loc	6 143 15	#@in 191
	mul_s	$f27, $f9, $24
	.loc	6 143 23	#@in 191
	mul_s	$f5, $f3, $12
	.loc	6 143 15	#@in 191
	sub_s	$f26, $f27, $f5
	.loc	6 144 23	#@in 191
	c_eq_s	$f26, $zero
	bc1f	.trax_main.390.d
	.loc	6 143 15	#@in 192
	mul_s	$f28, $6, $f3
.trax_main.389:
	.loc	6 133 16	#@in 193
	mul_s	$f10, $18, $f9
	mul_s	$f18, $18, $24
	.loc	6 133 16	#@in 194
	mul_s	$f19, $18, $f3
	mul_s	$25, $18, $12
	.loc	6 134 22	#@in 193
	sub_s	$16, $f10, $f9
	sub_s	$17, $f18, $24
	.loc	6 134 22	#@in 194
	sub_s	$fp, $f19, $f3
	sub_s	$1, $25, $12
	.loc	6 134 16	#@in 193
	sub_s	$f26, $f10, $16
	sub_s	$20, $f18, $17
	.loc	6 134 16	#@in 194
	sub_s	$f28, $f19, $fp
	sub_s	$25, $25, $1
	.loc	6 135 16	#@in 193
	sub_s	$16, $f9, $f26
	.loc	6 136 29	#@in 193
	mul_s	$f19, $f26, $20
	.loc	6 135 16	#@in 194
	sub_s	$f18, $f3, $f28
	.loc	6 136 29	#@in 194
	mul_s	$fp, $f28, $25
	sub_s	$f10, $24, $20
	.loc	6 136 25	#@in 193
	sub_s	$f19, $f27, $f19
	.loc	6 136 40	#@in 193
	mul_s	$17, $16, $20
	sub_s	$20, $12, $25
	.loc	6 136 25	#@in 194
	sub_s	$f5, $f5, $fp
	.loc	6 136 40	#@in 194
	mul_s	$1, $f18, $25
	.loc	6 136 24	#@in 193
	sub_s	$f19, $f19, $17
	.loc	6 136 51	#@in 193
	mul_s	$25, $f26, $f10
	.loc	6 136 24	#@in 194
	sub_s	$f5, $f5, $1
	.loc	6 136 51	#@in 194
	mul_s	$1, $f28, $20
	.loc	6 136 12	#@in 193
	mul_s	$f10, $16, $f10
	.loc	6 136 23	#@in 193
	sub_s	$25, $f19, $25
	.loc	6 136 12	#@in 194
	mul_s	$f18, $f18, $20
	.loc	6 136 23	#@in 194
	sub_s	$f19, $f5, $1
	.loc	6 136 12	#@in 193
	sub_s	$f5, $f10, $25
	.loc	6 136 12	#@in 194
	sub_s	$f10, $f18, $f19
	.loc	6 145 13	#@in 191
	sub_s	$f26, $f5, $f10
.trax_main.390:
	.loc	6 143 15	#@in 192
	mul_s	$f28, $6, $f3
.trax_main.390.d:
	.loc	6 143 23	#@in 192
	mul_s	$f5, $f22, $f9
	.loc	6 143 15	#@in 192
	sub_s	$f27, $f28, $f5
	.loc	6 144 23	#@in 192
	c_eq_s	$f27, $zero
	bc1f	.trax_main.393.d
	.loc	6 204 14	#@in 18
	c_olt_s	$8, $zero
.trax_main.392:
	mul_s	$f10, $18, $6
	mul_s	$f18, $18, $f3
	mul_s	$25, $18, $f22
	mul_s	$20, $18, $f9
	sub_s	$f19, $f10, $6
	sub_s	$1, $f18, $f3
	sub_s	$16, $25, $f22
	sub_s	$17, $20, $f9
	sub_s	$f27, $f10, $f19
	sub_s	$f19, $f18, $1
	sub_s	$16, $25, $16
	sub_s	$20, $20, $17
	sub_s	$f18, $6, $f27
	.loc	6 136 29	#@in 195
	mul_s	$1, $f27, $f19
	sub_s	$f10, $f22, $16
	.loc	6 136 29	#@in 196
	mul_s	$17, $16, $20
	sub_s	$25, $f3, $f19
	.loc	6 136 25	#@in 195
	sub_s	$fp, $f28, $1
	.loc	6 136 40	#@in 195
	mul_s	$1, $f18, $f19
	sub_s	$f19, $f9, $20
	.loc	6 136 25	#@in 196
	sub_s	$17, $f5, $17
	.loc	6 136 40	#@in 196
	mul_s	$20, $f10, $20
	.loc	6 136 24	#@in 195
	sub_s	$f5, $fp, $1
	.loc	6 136 51	#@in 195
	mul_s	$1, $f27, $25
	.loc	6 136 24	#@in 196
	sub_s	$17, $17, $20
	.loc	6 136 51	#@in 196
	mul_s	$16, $16, $f19
	.loc	6 136 12	#@in 195
	mul_s	$25, $f18, $25
	.loc	6 136 23	#@in 195
	sub_s	$1, $f5, $1
	.loc	6 136 12	#@in 196
	mul_s	$f10, $f10, $f19
	.loc	6 136 23	#@in 196
	sub_s	$f18, $17, $16
	.loc	6 136 12	#@in 195
	sub_s	$f19, $25, $1
	.loc	6 136 12	#@in 196
	sub_s	$f10, $f10, $f18
	.loc	6 145 13	#@in 192
	sub_s	$f27, $f19, $f10
.trax_main.393:
	.loc	6 204 14	#@in 18
	c_olt_s	$8, $zero
.trax_main.393.d:
	bc1t	.trax_main.400.d
	.loc	6 204 52	#@in 18
	c_olt_s	$zero, $8
.trax_main.395:
	.loc	6 204 26	#@in 18
	c_olt_s	$f26, $zero
	bc1t	.trax_main.400.d
	.loc	6 204 52	#@in 18
	c_olt_s	$zero, $8
.trax_main.397:
	.loc	6 204 38	#@in 18
	c_olt_s	$f27, $zero
	bc1f	.trax_main.407.d
	.loc	6 206 17	#@in 18
	add_s	$25, $8, $f26
.trax_main.400:
	.loc	6 204 52	#@in 18
	c_olt_s	$zero, $8
.trax_main.400.d:
	bc1t	.trax_main.424
	.loc	6 204 64	#@in 18
	c_olt_s	$zero, $f26
.trax_main.402:
	bc1t	.trax_main.424
	.loc	6 204 76	#@in 18
	c_olt_s	$zero, $f27
.trax_main.404:
	bc1t	.trax_main.424
	nop
.trax_main.407:
	.loc	6 206 17	#@in 18
	add_s	$25, $8, $f26
.trax_main.407.d:
	add_s	$f28, $25, $f27
	.loc	6 207 11	#@in 18
	and_m	$25, $f28, $f8
	.loc	6 207 24	#@in 18
	c_olt_s	$zero, $25
	bc1f	.trax_main.424
	mul_s	$25, $f21, $f30
.trax_main.409:
	mul_s	$1, $f21, $f1
	mul_s	$25, $8, $25
	mul_s	$1, $f26, $1
	mul_s	$f5, $f21, $f31
	add_s	$25, $25, $1
	mul_s	$1, $f27, $f5
	.loc	6 211 16	#@in 18
	c_olt_s	$f28, $zero
	bc1f	.trax_main.412
	add_s	$f5, $25, $1
.trax_main.410:
	.loc	6 211 29	#@in 18
	neg_s	$f5, $f5
.trax_main.412:
	.loc	6 212 16	#@in 18
	c_olt_s	$f28, $zero
	bc1f	.trax_main.415
	move	$f10, $f28
.trax_main.414:
	.loc	6 212 29	#@in 18
	neg_s	$f10, $f28
.trax_main.415:
	mul_s	$25, $zero, $f10
	.loc	6 213 16	#@in 18
	c_olt_s	$25, $f5
	bc1f	.trax_main.424
	.loc	6 213 35	#@in 18
	mul_s	$25, $f17, $f10
.trax_main.417:
	c_ole_s	$f5, $25
	bc1f	.trax_main.424
	mul_s	$f30, $f21, $f30
.trax_main.419:
	mul_s	$f5, $f21, $f1
	mul_s	$f1, $f21, $f31
	.loc	6 219 32	#@in 18
	and_m	$25, $f30, $f8
	.loc	6 219 43	#@in 18
	and_m	$1, $f5, $f8
	.loc	6 221 32	#@in 18
	and_m	$f10, $f3, $f8
	.loc	6 221 43	#@in 18
	and_m	$f18, $f22, $f8
	.loc	6 219 28	#@in 18
	FPMAX	$25, $25, $1
	.loc	6 219 55	#@in 18
	and_m	$1, $f1, $f8
	.loc	6 221 28	#@in 18
	FPMAX	$f10, $f10, $f18
	.loc	6 221 55	#@in 18
	and_m	$f18, $24, $f8
	.loc	6 219 24	#@in 18
	FPMAX	$f3, $25, $1
	.loc	6 220 32	#@in 18
	and_m	$24, $f9, $f8
	.loc	6 220 43	#@in 18
	and_m	$25, $6, $f8
	.loc	6 221 24	#@in 18
	FPMAX	$f9, $f10, $f18
	.loc	6 220 28	#@in 18
	FPMAX	$24, $24, $25
	.loc	6 220 55	#@in 18
	and_m	$25, $12, $f8
	.loc	6 224 40	#@in 18
	add_s	$12, $f9, $f3
	.loc	6 220 24	#@in 18
	FPMAX	$f18, $24, $25
	.loc	6 52 21	#@in 18
	mul_s	$f19, $f2, $f18
	.loc	6 54 21	#@in 18
	mul_s	$12, $22, $12
	.loc	6 223 40	#@in 18
	add_s	$24, $f18, $f3
	FPINV	$6, $f28
	.loc	6 52 21	#@in 18
	mul_s	$f19, $f19, $f9
	.loc	6 225 65	#@in 18
	mul_s	$12, $12, $f18
	.loc	6 54 21	#@in 18
	mul_s	$24, $22, $24
	.loc	6 52 21	#@in 18
	add_s	$f18, $f19, $12
	.loc	6 225 84	#@in 18
	mul_s	$f19, $24, $f9
	.loc	6 226 31	#@in 18
	and_m	$25, $8, $f8
	.loc	6 226 41	#@in 18
	and_m	$1, $f26, $f8
	.loc	6 226 27	#@in 18
	FPMAX	$25, $25, $1
	.loc	6 226 52	#@in 18
	and_m	$1, $f27, $f8
	.loc	6 52 21	#@in 18
	add_s	$f19, $f18, $f19
	.loc	6 226 23	#@in 18
	FPMAX	$f18, $25, $1
	.loc	6 53 21	#@in 18
	mul_s	$24, $21, $f18
	lw	$25, 140($sp)
	mul_s	$25, $25, $f19
	mul_s	$12, $24, $f3
	.loc	6 227 64	#@in 18
	mul_s	$24, $25, $f3
	.loc	6 53 21	#@in 18
	mul_s	$f19, $21, $f3
	mul_s	$f9, $8, $f30
	mul_s	$25, $f26, $f5
	add_s	$8, $12, $24
	.loc	6 227 83	#@in 18
	mul_s	$12, $f19, $f18
	add_s	$f9, $f9, $25
	mul_s	$f18, $f27, $f1
	.loc	6 53 21	#@in 18
	add_s	$8, $8, $12
	add_s	$f10, $f9, $f18
	.loc	6 227 25	#@in 18
	mul_s	$8, $f24, $8
	.loc	6 227 102	#@in 18
	and_m	$24, $6, $f8
	.loc	6 216 15	#@in 18
	mul_s	$12, $f10, $6
	.loc	6 227 25	#@in 18
	mul_s	$8, $8, $24
	.loc	6 228 19	#@in 18
	c_olt_s	$8, $12
	bc1f	.trax_main.424
	.loc	4 10 17	#@in 15
	c_olt_s	$12, $5
.trax_main.421:
	bc1f	.trax_main.424
	lw	$8, 148($sp)
.trax_main.422:
	lw	$3, 32($sp)
	j	.trax_main.430
	lw	$f22, 128($sp)
.trax_main.424:
	.loc	7 103 33	#@in 15
	bne	$23, $f12, .trax_main.382
	addiu	$23, $23, 11
.trax_main.427:
	.loc	7 108 19	#@in 15
	bnez	$13, .trax_main.429
	lw	$8, 128($sp)
.trax_main.428:
	lw	$3, 32($sp)
	j	.trax_main.430
	lw	$f22, 128($sp)
.trax_main.429:
	sll	$8, $13, 2
	addu	$8, $f6, $8
	.loc	7 110 16	#@in 15
	lw	$23, -4($8)
	.loc	7 110 9	#@in 15
	j	.trax_main.370
	.loc	7 110 22	#@in 15
	addiu	$13, $13, -1
.trax_main.430:
	lw	$f22, 128($sp)
	movn	$3, $f22, $8
	lw	$6, 196($sp)
	lw	$f1, 192($sp)
.trax_main.431:
	lw	$6, 196($sp)
	lw	$f1, 192($sp)
	.loc	6 95 12	#@in 12
	c_ole_s	$f1, $6
	bc1f	.trax_main.436
	lw	$f5, 184($sp)
.trax_main.433:
	lw	$f0, 184($sp)
	and_m	$8, $f0, $f8
	lw	$6, 196($sp)
	c_ole_s	$8, $6
	bc1f	.trax_main.435
	lw	$8, 128($sp)
.trax_main.434:
	j	.trax_main.437
	lw	$24, 188($sp)
.trax_main.435:
	lw	$f5, 184($sp)
.trax_main.436:
	lw	$f5, 184($sp)
	and_m	$8, $f5, $f8
	lw	$f1, 192($sp)
	c_ole_s	$8, $f1
	lw	$8, 188($sp)
	lw	$f5, 148($sp)
	movt	$8, $f5, $fcc0
	lw	$24, 188($sp)
.trax_main.437:
	lw	$24, 188($sp)
	.loc	6 96 12	#@in 12
	bne	$8, $24, .trax_main.439.d
	addiu	$12, $8, 1
.trax_main.438:
	lw	$12, 128($sp)
	j	.trax_main.440
	lw	$4, 188($sp)
.trax_main.439:
	addiu	$12, $8, 1
.trax_main.439.d:
	lw	$4, 188($sp)
.trax_main.440:
	lw	$4, 188($sp)
	.loc	6 97 12	#@in 12
	beq	$12, $4, .trax_main.443
	lw	$f19, 128($sp)
.trax_main.442:
	addiu	$f19, $12, 1
.trax_main.443:
	.loc	6 89 59	#@in 197
	beqz	$8, .trax_main.446
	lw	$15, 36($sp)
.trax_main.445:
	xori	$11, $8, 1
	lw	$13, 184($sp)
	lw	$20, 4($sp)
	move	$15, $13
	movz	$15, $20, $11
.trax_main.446:
	c_olt_s	$15, $zero
	move	$11, $12
	movt	$11, $f19, $fcc0
	.loc	6 89 59	#@in 198
	beqz	$11, .trax_main.449
	lw	$4, 36($sp)
.trax_main.448:
	xori	$13, $11, 1
	lw	$24, 184($sp)
	lw	$20, 4($sp)
	move	$4, $24
	movz	$4, $20, $13
.trax_main.449:
	c_olt_s	$15, $zero
	movt	$f19, $12, $fcc0
	.loc	6 89 59	#@in 199
	beqz	$f19, .trax_main.452
	xori	$12, $f19, 1
.trax_main.451:
	lw	$13, 184($sp)
	lw	$20, 4($sp)
	movz	$13, $20, $12
	sw	$13, 184($sp)
	lw	$at, 184($sp)
	sw	$at, 36($sp)
.trax_main.452:
	.loc	6 89 59	#@in 200
	beqz	$11, .trax_main.455
	move	$f9, $9
.trax_main.454:
	xori	$13, $11, 1
	move	$f9, $14
	movz	$f9, $10, $13
.trax_main.455:
	.loc	6 89 59	#@in 201
	beqz	$f19, .trax_main.458
	move	$f15, $9
.trax_main.457:
	xori	$24, $f19, 1
	move	$f15, $14
	movz	$f15, $10, $24
.trax_main.458:
	.loc	6 89 59	#@in 202
	beqz	$8, .trax_main.461
	xori	$27, $8, 1
.trax_main.460:
	movz	$14, $10, $27
	move	$9, $14
.trax_main.461:
	.loc	11 48 12	#@in 203
	div_s	$7, $4, $15
	lw	$24, 36($sp)
	.loc	11 48 12	#@in 204
	div_s	$4, $24, $15
	.loc	6 184 46	#@in 207
	addu	$26, $f25, $8
	.loc	6 186 57	#@in 207
	LOAD	$13, $26, 3
	.loc	6 187 57	#@in 207
	LOAD	$27, $26, 6
	.loc	6 184 14	#@in 207
	addu	$6, $f25, $11
	.loc	6 184 30	#@in 207
	addu	$f0, $f25, $f19
	.loc	6 186 17	#@in 207
	LOAD	$12, $6, 3
	.loc	6 186 37	#@in 207
	LOAD	$1, $f0, 3
	.loc	6 187 17	#@in 207
	LOAD	$f1, $6, 6
	.loc	6 187 37	#@in 207
	LOAD	$25, $f0, 6
	.loc	6 197 52	#@in 207
	sub_s	$10, $27, $9
	.loc	6 196 52	#@in 207
	sub_s	$11, $13, $9
	.loc	6 197 16	#@in 207
	sub_s	$f1, $f1, $f9
	.loc	6 196 34	#@in 207
	sub_s	$f3, $1, $f15
	.loc	6 197 34	#@in 207
	sub_s	$1, $25, $f15
	.loc	6 200 21	#@in 207
	mul_s	$f5, $7, $10
	.loc	6 199 43	#@in 207
	mul_s	$f6, $4, $11
	.loc	6 200 43	#@in 207
	mul_s	$f7, $4, $10
	.loc	6 196 16	#@in 207
	sub_s	$f10, $12, $f9
	.loc	6 199 21	#@in 207
	mul_s	$f12, $7, $11
	.loc	6 200 16	#@in 207
	sub_s	$27, $f1, $f5
	.loc	6 199 38	#@in 207
	sub_s	$f19, $f3, $f6
	.loc	6 200 38	#@in 207
	sub_s	$f11, $1, $f7
	.loc	6 199 16	#@in 207
	sub_s	$12, $f10, $f12
	.loc	6 185 17	#@in 207
	LOAD	$14, $6, 0
	.loc	6 185 57	#@in 207
	LOAD	$8, $26, 0
	.loc	6 143 15	#@in 208
	mul_s	$6, $27, $f19
	.loc	6 143 23	#@in 208
	mul_s	$24, $f11, $12
	.loc	6 143 15	#@in 208
	sub_s	$26, $6, $24
	.loc	6 144 23	#@in 208
	c_eq_s	$26, $zero
	bc1f	.trax_main.464
	.loc	6 185 37	#@in 207
	LOAD	$13, $f0, 0
.trax_main.463:
	.loc	6 133 16	#@in 209
	mul_s	$f5, $18, $27
	.loc	6 133 34	#@in 209
	mul_s	$f6, $18, $f19
	.loc	6 133 16	#@in 210
	mul_s	$26, $18, $f11
	.loc	6 133 34	#@in 210
	mul_s	$1, $18, $12
	.loc	6 134 22	#@in 209
	sub_s	$f10, $f5, $27
	.loc	6 134 42	#@in 209
	sub_s	$f12, $f6, $f19
	.loc	6 134 22	#@in 210
	sub_s	$f0, $26, $f11
	.loc	6 134 42	#@in 210
	sub_s	$f1, $1, $12
	.loc	6 134 16	#@in 209
	sub_s	$f3, $f5, $f10
	.loc	6 134 36	#@in 209
	sub_s	$f10, $f6, $f12
	.loc	6 134 16	#@in 210
	sub_s	$25, $26, $f0
	.loc	6 134 36	#@in 210
	sub_s	$f1, $1, $f1
	.loc	6 135 16	#@in 209
	sub_s	$f12, $27, $f3
	.loc	6 136 29	#@in 209
	mul_s	$f16, $f3, $f10
	.loc	6 135 16	#@in 210
	sub_s	$f0, $f11, $25
	.loc	6 136 29	#@in 210
	mul_s	$f6, $25, $f1
	.loc	6 135 29	#@in 209
	sub_s	$f13, $f19, $f10
	.loc	6 136 25	#@in 209
	sub_s	$f14, $6, $f16
	.loc	6 136 40	#@in 209
	mul_s	$f16, $f12, $f10
	.loc	6 135 29	#@in 210
	sub_s	$f5, $12, $f1
	.loc	6 136 25	#@in 210
	sub_s	$f6, $24, $f6
	.loc	6 136 40	#@in 210
	mul_s	$f7, $f0, $f1
	.loc	6 136 24	#@in 209
	sub_s	$f16, $f14, $f16
	.loc	6 136 51	#@in 209
	mul_s	$f17, $f3, $f13
	.loc	6 136 24	#@in 210
	sub_s	$f1, $f6, $f7
	.loc	6 136 51	#@in 210
	mul_s	$f3, $25, $f5
	.loc	6 136 12	#@in 209
	mul_s	$f18, $f12, $f13
	.loc	6 136 23	#@in 209
	sub_s	$24, $f16, $f17
	.loc	6 136 12	#@in 210
	mul_s	$f5, $f0, $f5
	.loc	6 136 23	#@in 210
	sub_s	$f6, $f1, $f3
	.loc	6 136 12	#@in 209
	sub_s	$f3, $f18, $24
	.loc	6 136 12	#@in 210
	sub_s	$f5, $f5, $f6
	.loc	6 145 13	#@in 208
	sub_s	$26, $f3, $f5
.trax_main.464:
	.loc	6 195 52	#@in 207
	sub_s	$8, $8, $9
	.loc	6 195 16	#@in 207
	sub_s	$f3, $14, $f9
	.loc	6 198 21	#@in 207
	mul_s	$f5, $7, $8
	.loc	6 195 34	#@in 207
	sub_s	$f0, $13, $f15
	.loc	6 198 43	#@in 207
	mul_s	$f6, $4, $8
	.loc	6 198 16	#@in 207
	sub_s	$f1, $f3, $f5
	.loc	6 198 38	#@in 207
	sub_s	$13, $f0, $f6
	.loc	6 143 15	#@in 211
	mul_s	$4, $f1, $f11
	.loc	6 143 23	#@in 211
	mul_s	$14, $13, $27
	.loc	6 143 15	#@in 211
	sub_s	$9, $4, $14
	.loc	6 144 23	#@in 211
	c_eq_s	$9, $zero
	bc1f	.trax_main.467
	nop
.trax_main.466:
	.loc	6 133 16	#@in 212
	mul_s	$f6, $18, $f1
	mul_s	$f5, $18, $f11
	.loc	6 133 16	#@in 213
	mul_s	$1, $18, $13
	mul_s	$25, $18, $27
	.loc	6 134 22	#@in 212
	sub_s	$f12, $f6, $f1
	sub_s	$f10, $f5, $f11
	.loc	6 134 22	#@in 213
	sub_s	$6, $1, $13
	sub_s	$7, $25, $27
	.loc	6 134 16	#@in 212
	sub_s	$f3, $f6, $f12
	sub_s	$f9, $f5, $f10
	.loc	6 134 16	#@in 213
	sub_s	$24, $1, $6
	sub_s	$7, $25, $7
	.loc	6 135 16	#@in 212
	sub_s	$f12, $f1, $f3
	.loc	6 136 29	#@in 212
	mul_s	$f15, $f3, $f9
	.loc	6 135 16	#@in 213
	sub_s	$6, $13, $24
	.loc	6 136 29	#@in 213
	mul_s	$f5, $24, $7
	sub_s	$f13, $f11, $f9
	.loc	6 136 25	#@in 212
	sub_s	$f14, $4, $f15
	.loc	6 136 40	#@in 212
	mul_s	$f16, $f12, $f9
	sub_s	$f0, $27, $7
	.loc	6 136 25	#@in 213
	sub_s	$f5, $14, $f5
	.loc	6 136 40	#@in 213
	mul_s	$f6, $6, $7
	.loc	6 136 24	#@in 212
	sub_s	$f15, $f14, $f16
	.loc	6 136 51	#@in 212
	mul_s	$f17, $f3, $f13
	.loc	6 136 24	#@in 213
	sub_s	$f3, $f5, $f6
	.loc	6 136 51	#@in 213
	mul_s	$f5, $24, $f0
	.loc	6 136 12	#@in 212
	mul_s	$f18, $f12, $f13
	.loc	6 136 23	#@in 212
	sub_s	$9, $f15, $f17
	.loc	6 136 12	#@in 213
	mul_s	$f6, $6, $f0
	.loc	6 136 23	#@in 213
	sub_s	$f5, $f3, $f5
	.loc	6 136 12	#@in 212
	sub_s	$f3, $f18, $9
	.loc	6 136 12	#@in 213
	sub_s	$f5, $f6, $f5
	.loc	6 145 13	#@in 211
	sub_s	$9, $f3, $f5
.trax_main.467:
	.loc	6 143 15	#@in 214
	mul_s	$4, $12, $13
	.loc	6 143 23	#@in 214
	mul_s	$14, $f19, $f1
	.loc	6 143 15	#@in 214
	sub_s	$f15, $4, $14
	.loc	6 144 23	#@in 214
	c_eq_s	$f15, $zero
	bc1f	.trax_main.470.d
	.loc	6 204 14	#@in 207
	c_olt_s	$26, $zero
.trax_main.469:
	mul_s	$f7, $18, $12
	mul_s	$f5, $18, $13
	mul_s	$27, $18, $f19
	mul_s	$25, $18, $f1
	sub_s	$f12, $f7, $12
	sub_s	$f10, $f5, $13
	sub_s	$6, $27, $f19
	sub_s	$1, $25, $f1
	sub_s	$f3, $f7, $f12
	sub_s	$f9, $f5, $f10
	sub_s	$24, $27, $6
	sub_s	$27, $25, $1
	sub_s	$f11, $12, $f3
	.loc	6 136 29	#@in 215
	mul_s	$f15, $f3, $f9
	sub_s	$6, $f19, $24
	.loc	6 136 29	#@in 216
	mul_s	$7, $24, $27
	sub_s	$f12, $13, $f9
	.loc	6 136 25	#@in 215
	sub_s	$f14, $4, $f15
	.loc	6 136 40	#@in 215
	mul_s	$f16, $f11, $f9
	sub_s	$4, $f1, $27
	.loc	6 136 25	#@in 216
	sub_s	$7, $14, $7
	.loc	6 136 40	#@in 216
	mul_s	$f0, $6, $27
	.loc	6 136 24	#@in 215
	sub_s	$f15, $f14, $f16
	.loc	6 136 51	#@in 215
	mul_s	$f17, $f3, $f12
	.loc	6 136 24	#@in 216
	sub_s	$7, $7, $f0
	.loc	6 136 51	#@in 216
	mul_s	$f0, $24, $4
	.loc	6 136 12	#@in 215
	mul_s	$f18, $f11, $f12
	.loc	6 136 23	#@in 215
	sub_s	$f19, $f15, $f17
	.loc	6 136 12	#@in 216
	mul_s	$f1, $6, $4
	.loc	6 136 23	#@in 216
	sub_s	$f3, $7, $f0
	.loc	6 136 12	#@in 215
	sub_s	$f0, $f18, $f19
	.loc	6 136 12	#@in 216
	sub_s	$f3, $f1, $f3
	.loc	6 145 13	#@in 214
	sub_s	$f15, $f0, $f3
.trax_main.470:
	.loc	6 204 14	#@in 207
	c_olt_s	$26, $zero
.trax_main.470.d:
	bc1t	.trax_main.477.d
	.loc	6 204 52	#@in 207
	c_olt_s	$zero, $26
.trax_main.472:
	.loc	6 204 26	#@in 207
	c_olt_s	$9, $zero
	bc1t	.trax_main.477.d
	.loc	6 204 52	#@in 207
	c_olt_s	$zero, $26
.trax_main.474:
	.loc	6 204 38	#@in 207
	c_olt_s	$f15, $zero
	bc1f	.trax_main.484.d
	.loc	6 206 17	#@in 207
	add_s	$f16, $26, $9
.trax_main.477:
	.loc	6 204 52	#@in 207
	c_olt_s	$zero, $26
.trax_main.477.d:
	bc1f	.trax_main.479.d
	.loc	6 204 64	#@in 207
	c_olt_s	$zero, $9
.trax_main.478:
	lw	$8, 128($sp)
	move	$10, $5
	lw	$11, 128($sp)
	.loc	6 204 52	#@in 207
	j	.trax_main.497
	lw	$15, 128($sp)
.trax_main.479:
	.loc	6 204 64	#@in 207
	c_olt_s	$zero, $9
.trax_main.479.d:
	bc1f	.trax_main.481.d
	.loc	6 204 76	#@in 207
	c_olt_s	$zero, $f15
.trax_main.480:
	lw	$8, 128($sp)
	move	$10, $5
	lw	$11, 128($sp)
	.loc	6 204 64	#@in 207
	j	.trax_main.497
	lw	$15, 128($sp)
.trax_main.481:
	.loc	6 204 76	#@in 207
	c_olt_s	$zero, $f15
.trax_main.481.d:
	bc1f	.trax_main.484.d
	.loc	6 206 17	#@in 207
	add_s	$f16, $26, $9
.trax_main.482:
	lw	$8, 128($sp)
	move	$10, $5
	lw	$11, 128($sp)
	.loc	6 204 76	#@in 207
	j	.trax_main.497
	lw	$15, 128($sp)
.trax_main.484:
	.loc	6 206 17	#@in 207
	add_s	$f16, $26, $9
.trax_main.484.d:
	add_s	$27, $f16, $f15
	.loc	6 207 11	#@in 207
	and_m	$f17, $27, $f8
	.loc	6 207 24	#@in 207
	c_olt_s	$zero, $f17
	bc1t	.trax_main.486.d
	FPINV	$f16, $15
.trax_main.485:
	lw	$8, 128($sp)
	move	$10, $5
	lw	$11, 128($sp)
	j	.trax_main.497
	lw	$15, 128($sp)
.trax_main.486:
	FPINV	$f16, $15
.trax_main.486.d:
	mul_s	$12, $f16, $8
	mul_s	$13, $f16, $11
	mul_s	$f19, $26, $12
	mul_s	$12, $9, $13
	mul_s	$13, $f16, $10
	add_s	$f18, $f19, $12
	mul_s	$12, $f15, $13
	.loc	6 211 16	#@in 207
	c_olt_s	$27, $zero
	bc1f	.trax_main.489
	add_s	$f17, $f18, $12
.trax_main.487:
	.loc	6 211 29	#@in 207
	neg_s	$f17, $f17
.trax_main.489:
	.loc	6 212 16	#@in 207
	c_olt_s	$27, $zero
	bc1f	.trax_main.492
	move	$12, $27
.trax_main.491:
	.loc	6 212 29	#@in 207
	neg_s	$12, $27
.trax_main.492:
	mul_s	$13, $zero, $12
	.loc	6 213 16	#@in 207
	c_olt_s	$13, $f17
	bc1t	.trax_main.494.d
	mul_s	$12, $5, $12
.trax_main.493:
	lw	$8, 128($sp)
	move	$10, $5
	lw	$11, 128($sp)
	j	.trax_main.497
	lw	$15, 128($sp)
.trax_main.494:
	mul_s	$12, $5, $12
.trax_main.494.d:
	.loc	6 213 35	#@in 207
	c_ole_s	$f17, $12
	bc1t	.trax_main.496.d
	FPINV	$12, $15
.trax_main.495:
	lw	$8, 128($sp)
	move	$10, $5
	lw	$11, 128($sp)
	j	.trax_main.497
	lw	$15, 128($sp)
.trax_main.496:
	FPINV	$12, $15
.trax_main.496.d:
	FPINV	$f17, $27
	mul_s	$8, $12, $8
	mul_s	$11, $12, $11
	mul_s	$8, $26, $8
	mul_s	$11, $9, $11
	mul_s	$12, $12, $10
	add_s	$10, $8, $11
	mul_s	$11, $f15, $12
	.loc	6 232 12	#@in 207
	mul_s	$8, $26, $f17
	add_s	$10, $10, $11
	.loc	6 233 12	#@in 207
	mul_s	$11, $9, $f17
	.loc	6 216 15	#@in 207
	mul_s	$10, $10, $f17
	.loc	6 234 12	#@in 207
	mul_s	$15, $f15, $f17
.trax_main.497:
	.loc	3 53 57	#@in 218
	LOAD	$10, $f25, 0
	.loc	3 53 73	#@in 218
	LOAD	$f18, $f25, 1
	.loc	3 53 57	#@in 219
	LOAD	$13, $f25, 3
	.loc	3 53 73	#@in 219
	LOAD	$f19, $f25, 4
	.loc	3 53 89	#@in 218
	LOAD	$f11, $f25, 2
	.loc	3 53 89	#@in 219
	LOAD	$f12, $f25, 5
	.loc	3 53 57	#@in 220
	LOAD	$12, $f25, 6
	.loc	3 53 73	#@in 220
	LOAD	$9, $f25, 7
	.loc	3 53 89	#@in 220
	LOAD	$f9, $f25, 8
	.loc	3 25 72	#@in 221
	mul_s	$f0, $10, $8
	.loc	3 25 72	#@in 222
	mul_s	$f3, $13, $11
	.loc	3 25 81	#@in 221
	mul_s	$10, $f18, $8
	.loc	3 25 81	#@in 222
	mul_s	$13, $f19, $11
	.loc	5 81 31	#@in 9
	and_m	$24, $f0, $f8
	.loc	5 81 45	#@in 9
	and_m	$25, $f3, $f8
	.loc	3 25 72	#@in 223
	mul_s	$f5, $12, $15
	.loc	5 82 31	#@in 9
	and_m	$12, $10, $f8
	.loc	5 82 45	#@in 9
	and_m	$26, $13, $f8
	.loc	3 25 81	#@in 223
	mul_s	$14, $9, $15
	.loc	3 25 90	#@in 221
	mul_s	$f19, $f11, $8
	.loc	3 25 90	#@in 222
	mul_s	$8, $f12, $11
	.loc	5 81 31	#@in 9
	add_s	$9, $24, $25
	.loc	5 82 31	#@in 9
	add_s	$12, $12, $26
	.loc	5 81 59	#@in 9
	and_m	$24, $f5, $f8
	.loc	5 82 59	#@in 9
	and_m	$25, $14, $f8
	.loc	5 83 31	#@in 9
	and_m	$26, $f19, $f8
	.loc	5 83 45	#@in 9
	and_m	$27, $8, $f8
	.loc	3 25 90	#@in 223
	mul_s	$11, $f9, $15
	.loc	5 81 31	#@in 9
	add_s	$15, $9, $24
	.loc	5 82 31	#@in 9
	add_s	$9, $12, $25
	.loc	5 83 31	#@in 9
	add_s	$12, $26, $27
	.loc	5 83 59	#@in 9
	and_m	$24, $11, $f8
	lw	$25, 176($sp)
	mul_s	$15, $25, $15
	mul_s	$9, $25, $9
	.loc	5 83 31	#@in 9
	add_s	$24, $12, $24
	lw	$23, 132($sp)
	.loc	5 84 15	#@in 9
	mul_s	$12, $23, $15
	lw	$f21, 180($sp)
	.loc	5 84 33	#@in 9
	mul_s	$9, $f21, $9
	lw	$15, 176($sp)
	mul_s	$15, $15, $24
	.loc	5 84 15	#@in 9
	add_s	$9, $12, $9
	lw	$f6, 172($sp)
	.loc	5 84 51	#@in 9
	mul_s	$12, $f6, $15
	add_s	$15, $f0, $f3
	.loc	5 84 15	#@in 9
	add_s	$12, $9, $12
	add_s	$9, $15, $f5
	lw	$f5, 20($sp)
	.loc	5 85 33	#@in 9
	mul_s	$15, $12, $f5
	.loc	5 60 12	#@in 224
	c_olt_s	$zero, $15
	bc1f	.trax_main.503
	add_s	$9, $9, $15
.trax_main.498:
	.loc	5 44 15	#@in 225
	and_m	$15, $9, $f8
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 225
	c_olt_s	$15, $16
	bc1f	.trax_main.500
	lw	$f5, 148($sp)
.trax_main.499:
	.loc	5 46 16	#@in 225
	j	.trax_main.511
	add_s	$9, $9, $f5
.trax_main.500:
	lw	$f18, 164($sp)
	.loc	5 47 13	#@in 225
	c_olt_s	$15, $f18
	bc1f	.trax_main.502
	lw	$f10, 160($sp)
.trax_main.501:
	mul_s	$9, $9, $f10
	.loc	5 49 21	#@in 225
	and_m	$15, $9, $f8
	mul_s	$15, $15, $f4
	.loc	5 49 17	#@in 225
	add_s	$9, $9, $15
	lw	$20, 152($sp)
	.loc	5 49 16	#@in 225
	j	.trax_main.511
	mul_s	$9, $9, $20
.trax_main.502:
	mul_s	$15, $15, $f4
	.loc	5 51 12	#@in 225
	j	.trax_main.511
	add_s	$9, $9, $15
.trax_main.503:
	.loc	5 60 45	#@in 224
	c_olt_s	$15, $zero
	bc1f	.trax_main.511
	lw	$16, 168($sp)
.trax_main.504:
	.loc	5 54 70	#@in 226
	neg_s	$9, $9
	.loc	5 44 15	#@in 227
	and_m	$15, $9, $f8
	.loc	5 45 13	#@in 227
	c_olt_s	$15, $16
	bc1f	.trax_main.506
	lw	$f5, 148($sp)
.trax_main.505:
	.loc	5 46 16	#@in 227
	j	.trax_main.509
	add_s	$26, $9, $f5
.trax_main.506:
	lw	$f18, 164($sp)
	.loc	5 47 13	#@in 227
	c_olt_s	$15, $f18
	bc1f	.trax_main.508
	lw	$f10, 160($sp)
.trax_main.507:
	mul_s	$15, $9, $f10
	.loc	5 49 21	#@in 227
	and_m	$24, $15, $f8
	mul_s	$24, $24, $f4
	.loc	5 49 17	#@in 227
	add_s	$15, $15, $24
	lw	$20, 152($sp)
	.loc	5 49 16	#@in 227
	j	.trax_main.509
	mul_s	$26, $15, $20
.trax_main.508:
	mul_s	$4, $15, $f4
	.loc	5 51 12	#@in 227
	add_s	$26, $9, $4
.trax_main.509:
	.loc	5 54 55	#@in 226
	neg_s	$9, $26
.trax_main.511:
	add_s	$10, $10, $13
	lw	$f28, 24($sp)
	.loc	5 85 61	#@in 9
	mul_s	$13, $12, $f28
	add_s	$10, $10, $14
	.loc	5 60 12	#@in 228
	c_olt_s	$zero, $13
	bc1f	.trax_main.517
	add_s	$10, $10, $13
.trax_main.512:
	.loc	5 44 15	#@in 229
	and_m	$13, $10, $f8
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 229
	c_olt_s	$13, $16
	bc1f	.trax_main.514
	lw	$f5, 148($sp)
.trax_main.513:
	.loc	5 46 16	#@in 229
	j	.trax_main.525
	add_s	$10, $10, $f5
.trax_main.514:
	lw	$f18, 164($sp)
	.loc	5 47 13	#@in 229
	c_olt_s	$13, $f18
	bc1f	.trax_main.516
	lw	$f10, 160($sp)
.trax_main.515:
	mul_s	$10, $10, $f10
	.loc	5 49 21	#@in 229
	and_m	$13, $10, $f8
	mul_s	$13, $13, $f4
	.loc	5 49 17	#@in 229
	add_s	$10, $10, $13
	lw	$20, 152($sp)
	.loc	5 49 16	#@in 229
	j	.trax_main.525
	mul_s	$10, $10, $20
.trax_main.516:
	mul_s	$13, $13, $f4
	.loc	5 51 12	#@in 229
	j	.trax_main.525
	add_s	$10, $10, $13
.trax_main.517:
	.loc	5 60 45	#@in 228
	c_olt_s	$13, $zero
	bc1f	.trax_main.525
	.loc	5 54 70	#@in 230
	neg_s	$14, $10
.trax_main.518:
	.loc	5 44 15	#@in 231
	and_m	$4, $14, $f8
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 231
	c_olt_s	$4, $16
	bc1f	.trax_main.520
	lw	$f5, 148($sp)
.trax_main.519:
	.loc	5 46 16	#@in 231
	j	.trax_main.523
	add_s	$10, $14, $f5
.trax_main.520:
	lw	$f18, 164($sp)
	.loc	5 47 13	#@in 231
	c_olt_s	$4, $f18
	bc1f	.trax_main.522
	lw	$f10, 160($sp)
.trax_main.521:
	mul_s	$4, $14, $f10
	.loc	5 49 21	#@in 231
	and_m	$7, $4, $f8
	mul_s	$7, $7, $f4
	.loc	5 49 17	#@in 231
	add_s	$6, $4, $7
	lw	$20, 152($sp)
	.loc	5 49 16	#@in 231
	j	.trax_main.523
	mul_s	$10, $6, $20
.trax_main.522:
	mul_s	$f6, $4, $f4
	.loc	5 51 12	#@in 231
	add_s	$10, $14, $f6
.trax_main.523:
	.loc	5 54 55	#@in 230
	neg_s	$10, $10
.trax_main.525:
	add_s	$24, $f19, $8
	lw	$f27, 28($sp)
	.loc	5 85 89	#@in 9
	mul_s	$15, $12, $f27
	add_s	$24, $24, $11
	.loc	5 60 12	#@in 10
	c_olt_s	$zero, $15
	bc1f	.trax_main.531
	add_s	$14, $24, $15
.trax_main.526:
	.loc	5 44 15	#@in 11
	and_m	$8, $14, $f8
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 11
	c_olt_s	$8, $16
	bc1f	.trax_main.528
	lw	$f5, 148($sp)
.trax_main.527:
	.loc	5 46 16	#@in 11
	j	.trax_main.539
	add_s	$14, $14, $f5
.trax_main.528:
	lw	$f18, 164($sp)
	.loc	5 47 13	#@in 11
	c_olt_s	$8, $f18
	bc1f	.trax_main.530
	lw	$f10, 160($sp)
.trax_main.529:
	mul_s	$8, $14, $f10
	.loc	5 49 21	#@in 11
	and_m	$11, $8, $f8
	mul_s	$11, $11, $f4
	.loc	5 49 17	#@in 11
	add_s	$8, $8, $11
	lw	$20, 152($sp)
	.loc	5 49 16	#@in 11
	j	.trax_main.539
	mul_s	$14, $8, $20
.trax_main.530:
	mul_s	$15, $8, $f4
	.loc	5 51 12	#@in 11
	j	.trax_main.539
	add_s	$14, $14, $15
.trax_main.531:
	.loc	5 60 45	#@in 10
	c_olt_s	$15, $zero
	bc1f	.trax_main.539
	.loc	5 54 70	#@in 232
	neg_s	$6, $14
.trax_main.532:
	.loc	5 44 15	#@in 233
	and_m	$f6, $6, $f8
	lw	$16, 168($sp)
	.loc	5 45 13	#@in 233
	c_olt_s	$f6, $16
	bc1f	.trax_main.534
	lw	$f5, 148($sp)
.trax_main.533:
	.loc	5 46 16	#@in 233
	j	.trax_main.537
	add_s	$f9, $6, $f5
.trax_main.534:
	lw	$f18, 164($sp)
	.loc	5 47 13	#@in 233
	c_olt_s	$f6, $f18
	bc1f	.trax_main.536
	lw	$f10, 160($sp)
.trax_main.535:
	mul_s	$f6, $6, $f10
	.loc	5 49 21	#@in 233
	and_m	$f9, $f6, $f8
	mul_s	$f9, $f9, $f4
	.loc	5 49 17	#@in 233
	add_s	$f9, $f6, $f9
	lw	$20, 152($sp)
	.loc	5 49 16	#@in 233
	j	.trax_main.537
	mul_s	$f9, $f9, $20
.trax_main.536:
	mul_s	$f16, $f6, $f4
	.loc	5 51 12	#@in 233
	add_s	$f9, $6, $f16
.trax_main.537:
	.loc	5 54 55	#@in 232
	neg_s	$14, $f9
.trax_main.539:
	lw	$f3, 40($sp)
.trax_main.540:
	sll	$4, $f3, 13
	.loc	9 36 5	#@in 235
	xor_m	$4, $f3, $4
	srl_m	$6, $4, 17
	.loc	9 37 5	#@in 235
	xor_m	$4, $4, $6
	sll	$6, $4, 5
	.loc	9 38 5	#@in 235
	xor_m	$26, $4, $6
	sll	$1, $26, 13
	.loc	9 36 5	#@in 236
	xor_m	$27, $26, $1
	srl_m	$1, $27, 17
	.loc	9 37 5	#@in 236
	xor_m	$27, $27, $1
	sll	$1, $27, 5
	.loc	9 38 5	#@in 236
	xor_m	$f3, $27, $1
	srl_m	$f5, $26, 8
	srl_m	$4, $f3, 8
	.loc	9 40 12	#@in 235
	cvt_s_w	$f5, $f5
	.loc	9 40 12	#@in 236
	cvt_s_w	$4, $4
	lw	$f10, 144($sp)
	mul_s	$f5, $f5, $f10
	lw	$f12, 144($sp)
	mul_s	$4, $4, $f12
	lw	$f17, 140($sp)
	mul_s	$f6, $f17, $f5
	lw	$f19, 140($sp)
	mul_s	$4, $f19, $4
	lw	$f9, 80($sp)
	sub_s	$f19, $f6, $f9
	sub_s	$f13, $4, $f9
	.loc	2 32 13	#@in 234
	mul_s	$4, $f19, $f19
	.loc	2 32 21	#@in 234
	mul_s	$6, $f13, $f13
	.loc	2 32 13	#@in 234
	add_s	$8, $4, $6
	.loc	2 33 19	#@in 234
	c_ole_s	$f9, $8
	bc1t	.trax_main.540
	lw	$f21, 136($sp)
.trax_main.542:
	c_olt_s	$f21, $23
	lw	$f9, 80($sp)
	lw	$f22, 128($sp)
	move	$27, $f22
	movt	$27, $f9, $fcc0
	move	$1, $f9
	movt	$1, $f22, $fcc0
	lw	$f27, 28($sp)
	.loc	3 31 15	#@in 237
	mul_s	$f5, $27, $f27
	lw	$f28, 24($sp)
	mul_s	$f6, $zero, $f28
	lw	$f7, 20($sp)
	mul_s	$7, $zero, $f7
	.loc	3 31 50	#@in 237
	mul_s	$f1, $1, $f27
	.loc	3 31 15	#@in 237
	sub_s	$26, $f5, $f6
	.loc	3 31 38	#@in 237
	sub_s	$24, $7, $f1
	.loc	3 31 61	#@in 237
	mul_s	$6, $1, $f28
	lw	$f5, 20($sp)
	.loc	3 31 73	#@in 237
	mul_s	$7, $27, $f5
	.loc	3 27 67	#@in 239
	mul_s	$f5, $26, $26
	.loc	3 27 79	#@in 239
	mul_s	$f6, $24, $24
	.loc	3 31 61	#@in 237
	sub_s	$4, $6, $7
	.loc	3 27 67	#@in 239
	add_s	$f0, $f5, $f6
	.loc	3 27 91	#@in 239
	mul_s	$f5, $4, $4
	sub_s	$25, $f9, $8
	.loc	3 27 67	#@in 239
	add_s	$f5, $f0, $f5
	.loc	11 58 12	#@in 240
	FPSQRT	$11, $25
	FPINVSQRT	$f1, $f5
	lw	$f7, 124($sp)
	lw	$fp, 8($sp)
	.loc	3 24 76	#@in 241
	mul_s	$fp, $fp, $f7
	lw	$f5, 120($sp)
	lw	$f15, 12($sp)
	.loc	3 24 87	#@in 241
	mul_s	$f15, $f15, $f5
	lw	$8, 16($sp)
	lw	$f5, 116($sp)
	.loc	3 24 98	#@in 241
	mul_s	$8, $8, $f5
	.loc	3 25 72	#@in 242
	mul_s	$12, $fp, $3
	.loc	3 25 81	#@in 242
	mul_s	$13, $f15, $3
	.loc	3 25 90	#@in 242
	mul_s	$15, $8, $3
	lw	$17, 44($sp)
	.loc	3 22 76	#@in 243
	add_s	$17, $17, $12
	lw	$f14, 48($sp)
	.loc	3 22 87	#@in 243
	add_s	$f14, $f14, $13
	lw	$f23, 52($sp)
	.loc	3 22 98	#@in 243
	add_s	$f23, $f23, $15
	lw	$f11, 0($sp)
	addiu	$f11, $f11, 1
	.loc	3 25 72	#@in 244
	mul_s	$25, $26, $f1
	.loc	3 25 90	#@in 244
	mul_s	$27, $4, $f1
	.loc	3 25 81	#@in 244
	mul_s	$1, $24, $f1
	.loc	3 31 15	#@in 245
	mul_s	$f12, $f28, $27
	.loc	3 31 27	#@in 245
	mul_s	$f16, $f27, $1
	.loc	3 31 38	#@in 245
	mul_s	$f5, $f27, $25
	lw	$12, 20($sp)
	.loc	3 31 50	#@in 245
	mul_s	$f7, $12, $27
	.loc	3 31 15	#@in 245
	sub_s	$f16, $f12, $f16
	.loc	3 31 38	#@in 245
	sub_s	$f7, $f5, $f7
	lw	$f5, 20($sp)
	.loc	3 31 61	#@in 245
	mul_s	$4, $f5, $1
	.loc	3 31 73	#@in 245
	mul_s	$6, $f28, $25
	.loc	3 25 72	#@in 246
	mul_s	$f17, $25, $f19
	.loc	3 25 72	#@in 247
	mul_s	$12, $f16, $f13
	.loc	3 25 81	#@in 246
	mul_s	$f10, $1, $f19
	.loc	3 25 81	#@in 247
	mul_s	$f12, $f7, $f13
	.loc	3 31 61	#@in 245
	sub_s	$f0, $4, $6
	.loc	3 22 76	#@in 248
	add_s	$f18, $f17, $12
	.loc	3 25 72	#@in 249
	mul_s	$12, $f5, $11
	.loc	3 22 87	#@in 248
	add_s	$f16, $f10, $f12
	.loc	3 25 81	#@in 249
	mul_s	$f17, $f28, $11
	.loc	3 25 90	#@in 246
	mul_s	$f5, $27, $f19
	.loc	3 25 90	#@in 247
	mul_s	$f6, $f0, $f13
	.loc	3 22 76	#@in 250
	add_s	$6, $f18, $12
	.loc	3 22 87	#@in 250
	add_s	$7, $f16, $f17
	.loc	3 22 98	#@in 248
	add_s	$f5, $f5, $f6
	.loc	3 25 90	#@in 249
	mul_s	$f6, $f27, $11
	.loc	3 27 67	#@in 252
	mul_s	$f19, $6, $6
	.loc	3 27 79	#@in 252
	mul_s	$11, $7, $7
	.loc	3 22 98	#@in 250
	add_s	$f1, $f5, $f6
	.loc	3 27 67	#@in 252
	add_s	$f7, $f19, $11
	.loc	3 27 91	#@in 252
	mul_s	$f9, $f1, $f1
	.loc	3 27 67	#@in 252
	add_s	$f9, $f7, $f9
	FPINVSQRT	$f6, $f9
	.loc	3 25 72	#@in 253
	mul_s	$24, $6, $f6
	sw	$24, 36($sp)
	.loc	3 25 81	#@in 253
	mul_s	$20, $7, $f6
	sw	$20, 4($sp)
	.loc	3 25 90	#@in 253
	mul_s	$f9, $f1, $f6
	lw	$27, 112($sp)
	.loc	2 64 43
	beq	$f11, $27, .trax_main.544
	sw	$f9, 184($sp)
.trax_main.543:
	lw	$24, 36($sp)
	sw	$f11, 0($sp)
	sw	$fp, 8($sp)
	sw	$f15, 12($sp)
	sw	$8, 16($sp)
	sw	$f3, 40($sp)
	sw	$17, 44($sp)
	sw	$f14, 48($sp)
	sw	$f23, 52($sp)
	sw	$27, 112($sp)
	sw	$f21, 136($sp)
	sw	$f4, 156($sp)
	sw	$f24, 212($sp)
	j	.trax_main.9
	sw	$f2, 216($sp)
.trax_main.544:
	lw	$26, 56($sp)
.trax_main.545:
	addiu	$26, $26, 1
	lw	$f30, 64($sp)
	.loc	3 22 76	#@in 254
	add_s	$f30, $f30, $17
	lw	$f1, 68($sp)
	.loc	3 22 87	#@in 254
	add_s	$f1, $f1, $f14
	lw	$f31, 72($sp)
	lw	$7, 96($sp)
	.loc	2 58 29
	slt	$8, $26, $7
	beqz	$8, .trax_main.547
	.loc	3 22 98	#@in 254
	add_s	$f31, $f31, $f23
.trax_main.546:
	lw	$11, 328($sp)
	lw	$f14, 60($sp)
	sw	$26, 56($sp)
	sw	$f30, 64($sp)
	sw	$f1, 68($sp)
	sw	$f31, 72($sp)
	sw	$27, 112($sp)
	sw	$f21, 136($sp)
	sw	$f4, 156($sp)
	sw	$f24, 212($sp)
	.loc	2 58 29
	j	.trax_main.6
	sw	$f2, 216($sp)
.trax_main.547:
	lw	$7, 92($sp)
.trax_main.548:
	FPINV	$9, $7
	lw	$f12, 88($sp)
	lw	$f14, 60($sp)
	mul	$8, $f14, $f12
	lw	$f23, 84($sp)
	.loc	3 58 13	#@in 255
	addu	$8, $f23, $8
	.loc	3 25 72	#@in 256
	mul_s	$11, $f30, $9
	.loc	3 25 81	#@in 256
	mul_s	$10, $f1, $9
	lw	$f9, 80($sp)
	FPMIN	$11, $11, $f9
	.loc	3 25 90	#@in 256
	mul_s	$9, $f31, $9
	FPMAX	$11, $11, $zero
	FPMIN	$10, $10, $f9
	.loc	3 59 5	#@in 255
	STORE	$8, $11, 0
	FPMAX	$10, $10, $zero
	FPMIN	$9, $9, $f9
	.loc	3 60 5	#@in 255
	STORE	$8, $10, 1
	FPMAX	$9, $9, $zero
	.loc	3 61 5	#@in 255
	STORE	$8, $9, 2
	.loc	2 51 59
	ATOMIC_INC	$f14, $zero
	lw	$f19, 76($sp)
	.loc	2 51 40
	slt	$8, $f14, $f19
	beqz	$8, .trax_main.551
	sw	$f14, 60($sp)
.trax_main.549:
	lw	$9, 332($sp)
	lw	$f14, 60($sp)
	sw	$f19, 76($sp)
	sw	$f23, 84($sp)
	sw	$7, 92($sp)
	sw	$27, 112($sp)
	sw	$f21, 136($sp)
	sw	$f4, 156($sp)
	sw	$f24, 212($sp)
	j	.trax_main.3
	sw	$f2, 216($sp)
.trax_main.551:
	jr	$ra
	addiu	$sp, $sp, 1616
.TRaX_INIT:
