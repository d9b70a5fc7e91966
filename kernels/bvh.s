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
	.file	2 "kernels/bvh.c"
	.file	3 "runtime/ray.h"
	.file	4 "runtime/scene.h"
	.file	5 "runtime/box.h"
	.file	6 "runtime/bvh.h"
	.file	7 "runtime/vec3.h"
	.file	8 "runtime/triangle.h"
	.file	9 "runtime/shade.h"
	.file	10 "runtime/fmath.h"
	#@inline	1 GetCamera 2 13 37 0
	#@inline	2 scene_closest 2 18 24 0
	#@inline	3 scene_closest_with 4 40 86 2
	#@inline	4 bvh_closest_with 4 31 9 3
	#@inline	5 lambert 2 22 41 0
	#@inline	6 scene_occluded 4 87 12 5
	#@inline	7 bvh_any 4 53 16 6
	#@inline	8 box_accepts_ray 6 32 10 4
	#@inline	9 camera_load 2 13 25 0
	#@inline	10 v3_load 3 42 13 9
	#@inline	11 v3_load 3 43 14 9
	#@inline	12 v3_load 3 44 11 9
	#@inline	13 v3_load 3 45 11 9
	#@inline	14 ray_valid 5 44 12 8
	#@inline	15 tri_intersect_shadow 6 104 21 7
	#@inline	16 tri_test 8 255 12 15
	#@inline	17 tri_watertight 8 243 12 16
	#@inline	18 ray_frame_make 6 80 26 7
	#@inline	19 spawn_origin 4 83 42 5
	#@inline	20 offset_coord 9 85 71 19
	#@inline	21 next_float_up 9 60 25 20
	#@inline	22 no_hit 4 29 20 3
	#@inline	23 camera_ray 2 17 24 0
	#@inline	24 camera_dir 3 63 26 23
	#@inline	25 v3_scale 3 55 34 24
	#@inline	26 v3_add 3 55 19 24
	#@inline	27 v3_scale 3 55 54 24
	#@inline	28 v3_add 3 55 12 24
	#@inline	29 v3_normalize 3 63 13 23
	#@inline	30 v3_dot 7 42 87 29
	#@inline	31 v3_scale 7 42 64 29
	#@inline	32 ray_frame_make 4 33 30 3
	#@inline	33 ray_frame_make 6 27 26 4
	#@inline	34 v3_get 8 98 16 33
	#@inline	35 v3_get 8 104 21 33
	#@inline	36 v3_get 8 105 21 33
	#@inline	37 v3_get 8 107 12 33
	#@inline	38 v3_get 8 108 12 33
	#@inline	39 v3_get 8 109 12 33
	#@inline	40 box_entry 6 32 43 4
	#@inline	41 box_interval 5 86 25 40
	#@inline	42 trax_div 8 104 12 33
	#@inline	43 trax_div 8 105 12 33
	#@inline	44 box_entry 6 39 24 4
	#@inline	45 box_interval 5 86 25 44
	#@inline	46 box_entry 6 40 24 4
	#@inline	47 box_interval 5 86 25 46
	#@inline	48 tri_closest_with 6 59 13 4
	#@inline	49 tri_test 8 264 19 48
	#@inline	50 tri_watertight 8 243 12 49
	#@inline	51 tri_edge 8 201 15 50
	#@inline	52 tri_product_error 8 145 13 51
	#@inline	53 tri_product_error 8 145 39 51
	#@inline	54 tri_edge 8 202 15 50
	#@inline	55 tri_product_error 8 145 13 54
	#@inline	56 tri_product_error 8 145 39 54
	#@inline	57 tri_edge 8 203 15 50
	#@inline	58 tri_product_error 8 145 13 57
	#@inline	59 tri_product_error 8 145 39 57
	#@inline	60 background 2 19 25 0
	#@inline	61 v3_load 9 32 53 60
	#@inline	62 tri_normal 2 21 42 0
	#@inline	63 tri_load 8 75 25 62
	#@inline	64 v3_load 8 64 12 63
	#@inline	65 v3_load 8 65 12 63
	#@inline	66 v3_load 8 66 12 63
	#@inline	67 v3_sub 8 76 34 62
	#@inline	68 v3_sub 8 76 54 62
	#@inline	69 v3_cross 8 76 25 62
	#@inline	70 v3_normalize 8 76 12 62
	#@inline	71 v3_dot 7 42 87 70
	#@inline	72 v3_scale 7 42 64 70
	#@inline	73 face_forward 2 21 29 0
	#@inline	74 v3_dot 9 35 81 73
	#@inline	75 ray_frame_make 9 75 26 19
	#@inline	76 v3_neg 9 35 105 73
	#@inline	77 v3_get 8 98 16 75
	#@inline	78 v3_get 8 104 21 75
	#@inline	79 v3_get 8 105 21 75
	#@inline	80 v3_get 8 107 12 75
	#@inline	81 v3_get 8 108 12 75
	#@inline	82 v3_get 8 109 12 75
	#@inline	83 trax_div 8 104 12 75
	#@inline	84 trax_div 8 105 12 75
	#@inline	85 tri_hit_again 9 76 24 19
	#@inline	86 tri_test 8 282 12 85
	#@inline	87 tri_watertight 8 243 12 86
	#@inline	88 tri_edge 8 201 15 87
	#@inline	89 tri_product_error 8 145 13 88
	#@inline	90 tri_product_error 8 145 39 88
	#@inline	91 tri_edge 8 202 15 87
	#@inline	92 tri_product_error 8 145 13 91
	#@inline	93 tri_product_error 8 145 39 91
	#@inline	94 tri_edge 8 203 15 87
	#@inline	95 tri_product_error 8 145 13 94
	#@inline	96 tri_product_error 8 145 39 94
	#@inline	97 v3_scale 9 78 22 19
	#@inline	98 v3_scale 9 78 49 19
	#@inline	99 v3_scale 9 78 76 19
	#@inline	100 offset_coord 9 85 15 19
	#@inline	101 next_float_up 9 60 25 100
	#@inline	102 next_float_down 9 60 58 100
	#@inline	103 next_float_up 9 54 56 102
	#@inline	104 offset_coord 9 85 43 19
	#@inline	105 next_float_up 9 60 25 104
	#@inline	106 next_float_down 9 60 58 104
	#@inline	107 next_float_up 9 54 56 106
	#@inline	108 next_float_down 9 60 58 20
	#@inline	109 next_float_up 9 54 56 108
	#@inline	110 light_position 4 83 65 5
	#@inline	111 v3_load 9 30 57 110
	#@inline	112 shadow_ray_to 4 83 28 5
	#@inline	113 v3_sub 4 71 22 112
	#@inline	114 v3_length 4 72 14 112
	#@inline	115 v3_dot 7 44 65 114
	#@inline	116 trax_sqrt 7 44 55 114
	#@inline	117 v3_scale 4 74 15 112
	#@inline	118 v3_dot 4 84 17 5
	#@inline	119 ray_frame_make 4 54 26 6
	#@inline	120 v3_get 8 98 16 18
	#@inline	121 v3_get 8 104 21 18
	#@inline	122 v3_get 8 105 21 18
	#@inline	123 v3_get 8 107 12 18
	#@inline	124 v3_get 8 108 12 18
	#@inline	125 v3_get 8 109 12 18
	#@inline	126 box_accepts_ray 6 84 10 7
	#@inline	127 ray_valid 5 44 12 126
	#@inline	128 box_entry 6 84 44 7
	#@inline	129 box_interval 5 86 25 128
	#@inline	130 trax_div 8 104 12 18
	#@inline	131 trax_div 8 105 12 18
	#@inline	132 box_entry 6 91 23 7
	#@inline	133 box_interval 5 86 25 132
	#@inline	134 box_entry 6 92 23 7
	#@inline	135 box_interval 5 86 25 134
	#@inline	136 v3_cross 8 191 25 17
	#@inline	137 v3_dot 8 192 13 17
	#@inline	138 tri_edge 8 201 15 17
	#@inline	139 tri_product_error 8 145 13 138
	#@inline	140 tri_product_error 8 145 39 138
	#@inline	141 tri_edge 8 202 15 17
	#@inline	142 tri_product_error 8 145 13 141
	#@inline	143 tri_product_error 8 145 39 141
	#@inline	144 tri_edge 8 203 15 17
	#@inline	145 tri_product_error 8 145 13 144
	#@inline	146 tri_product_error 8 145 39 144
	#@inline	147 tri_material 2 23 38 0
	#@inline	148 material_kd 2 23 26 0
	#@inline	149 v3_load 9 28 60 148
	#@inline	150 v3_scale 2 23 17 0
	#@inline	151 write_pixel 2 25 9 0
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -944
	.loc	1 91 44	#@in 1
	LOAD	$f8, $zero, 10
	.loc	3 10 17	#@in 4
	LOADIMM	$f18, 2139095040
	.loc	3 10 17	#@in 7
	LOADIMM	$10, 1
	sw	$10, 40($sp)
	.loc	5 44 12	#@in 8
	c_ole_s	$zero, $f18
	.loc	7 53 57	#@in 10
	LOAD	$8, $f8, 0
	sw	$8, 100($sp)
	.loc	7 53 73	#@in 10
	LOAD	$10, $f8, 1
	.loc	7 53 89	#@in 10
	LOAD	$11, $f8, 2
	.loc	7 53 57	#@in 11
	LOAD	$f0, $f8, 12
	sw	$f0, 156($sp)
	.loc	7 53 73	#@in 11
	LOAD	$14, $f8, 13
	sw	$14, 136($sp)
	.loc	7 53 89	#@in 11
	LOAD	$13, $f8, 14
	sw	$13, 124($sp)
	.loc	7 53 57	#@in 12
	LOAD	$f3, $f8, 15
	sw	$f3, 160($sp)
	.loc	7 53 73	#@in 12
	LOAD	$f6, $f8, 16
	sw	$f6, 140($sp)
	.loc	7 53 89	#@in 12
	LOAD	$15, $f8, 17
	sw	$15, 128($sp)
	.loc	7 53 57	#@in 13
	LOAD	$f0, $f8, 18
	sw	$f0, 144($sp)
	.loc	7 53 73	#@in 13
	LOAD	$26, $f8, 19
	sw	$26, 132($sp)
	.loc	7 53 89	#@in 13
	LOAD	$26, $f8, 20
	sw	$26, 120($sp)
	.loc	2 15 20
	ATOMIC_INC	$f12, $zero
	sw	$f12, 0($sp)
	LOAD	$21, $zero, 1
	LOAD	$12, $zero, 4
	lw	$f10, 100($sp)
	.loc	5 31 16	#@in 14
	sub_s	$8, $f10, $f10
	.loc	5 31 38	#@in 14
	sub_s	$9, $10, $10
	LOAD	$f17, $zero, 2
	sw	$f17, 164($sp)
	LOAD	$f13, $zero, 5
	sw	$f13, 148($sp)
	add_s	$13, $8, $9
	.loc	5 31 60	#@in 14
	sub_s	$14, $11, $11
	LOAD	$24, $zero, 8
	LOAD	$f4, $zero, 11
	sw	$f4, 104($sp)
	LOAD	$20, $zero, 12
	sw	$20, 72($sp)
	LOAD	$8, $zero, 9
	sw	$8, 28($sp)
	LOAD	$f19, $zero, 7
	sw	$f19, 12($sp)
	.loc	2 15 40
	mul	$f17, $21, $12
	sw	$f17, 4($sp)
	sw	$21, 168($sp)
	add_s	$12, $13, $14
	sw	$12, 116($sp)
	LOADIMM	$16, 1065353216
	sw	$16, 8($sp)
	LOADIMM	$17, 3
	sw	$17, 16($sp)
	LOADIMM	$12, 1045220557
	sw	$12, 20($sp)
	LOADIMM	$12, 1061997773
	sw	$12, 24($sp)
	LOADIMM	$12, 25
	sw	$12, 32($sp)
	LOADIMM	$3, 0
	sw	$3, 36($sp)
	LOADIMM	$f5, 1065353219
	.loc	8 227 102	#@in 17
	LOADIMM	$f7, 2147483647
	LOADIMM	$f14, 1077936128
	sw	$f14, 44($sp)
	LOADIMM	$f10, 876609538
	LOADIMM	$9, 1073741824
	sw	$9, 48($sp)
	LOADIMM	$f11, 882900995
	LOADIMM	$f28, 872415233
	sw	$f28, 52($sp)
	LOADIMM	$f15, 1166018560
	LOADIMM	$18, 11
	sw	$18, 56($sp)
	LOADIMM	$22, 5
	sw	$22, 60($sp)
	LOADIMM	$25, 4
	sw	$25, 64($sp)
	.loc	8 97 12	#@in 18
	LOADIMM	$f9, 2
	sw	$f9, 68($sp)
	LOADIMM	$f30, 528482304
	sw	$f30, 76($sp)
	LOADIMM	$f16, 864026625
	sw	$f16, 80($sp)
	LOADIMM	$f2, 1602224128
	sw	$f2, 84($sp)
	.loc	2 15 40
	slt	$27, $f12, $f17
	.loc	9 47 13	#@in 21
	LOADIMM	$19, 226492416
	sw	$19, 88($sp)
	.loc	9 45 13	#@in 21
	LOADIMM	$f23, 16777216
	sw	$f23, 92($sp)
	LOADIMM	$7, 887095302
	sw	$7, 96($sp)
	LOADIMM	$f21, 1056964608
	lw	$3, 40($sp)
	sw	$f21, 152($sp)
	move	$15, $3
	.loc	5 44 12	#@in 8
	movf	$15, $zero, $fcc0
	move	$7, $3
	sw	$15, 112($sp)
	.loc	3 27 13	#@in 22
	negu	$23, $7
	.loc	2 15 40
	beqz	$27, .trax_main.331
	sw	$23, 108($sp)
.trax_main.1:
	lw	$f12, 0($sp)
	lw	$21, 168($sp)
.trax_main.3:
	.loc	2 16 17
	div	$zero, $f12, $21
	sw	$21, 168($sp)
	mfhi	$f0
	.loc	3 53 17	#@in 24
	cvt_s_w	$f0, $f0
	.loc	2 16 33
	mflo	$1
	lw	$f21, 152($sp)
	add_s	$f1, $f0, $f21
	.loc	3 54 17	#@in 24
	cvt_s_w	$1, $1
	lw	$18, 48($sp)
	mul_s	$f1, $f1, $18
	add_s	$2, $1, $f21
	lw	$12, 164($sp)
	mul_s	$f2, $f1, $12
	mul_s	$2, $2, $18
	lw	$f4, 8($sp)
	sub_s	$13, $f2, $f4
	lw	$f13, 148($sp)
	.loc	3 54 16	#@in 24
	mul_s	$3, $2, $f13
	lw	$f8, 160($sp)
	.loc	7 25 72	#@in 25
	mul_s	$f6, $f8, $13
	sub_s	$12, $3, $f4
	lw	$f8, 140($sp)
	.loc	7 25 81	#@in 25
	mul_s	$1, $f8, $13
	lw	$f0, 156($sp)
	.loc	7 22 76	#@in 26
	add_s	$4, $f0, $f6
	lw	$f0, 144($sp)
	.loc	7 25 72	#@in 27
	mul_s	$6, $f0, $12
	lw	$14, 136($sp)
	.loc	7 22 87	#@in 26
	add_s	$27, $14, $1
	lw	$26, 132($sp)
	.loc	7 25 81	#@in 27
	mul_s	$2, $26, $12
	lw	$15, 128($sp)
	.loc	7 25 90	#@in 25
	mul_s	$25, $15, $13
	.loc	7 22 76	#@in 28
	add_s	$14, $4, $6
	.loc	7 22 87	#@in 28
	add_s	$15, $27, $2
	lw	$13, 124($sp)
	.loc	7 22 98	#@in 26
	add_s	$25, $13, $25
	lw	$f14, 120($sp)
	.loc	7 25 90	#@in 27
	mul_s	$26, $f14, $12
	.loc	7 27 67	#@in 30
	mul_s	$5, $14, $14
	.loc	7 27 79	#@in 30
	mul_s	$7, $15, $15
	.loc	7 22 98	#@in 28
	add_s	$12, $25, $26
	.loc	7 27 67	#@in 30
	add_s	$25, $5, $7
	.loc	7 27 91	#@in 30
	mul_s	$27, $12, $12
	.loc	7 27 67	#@in 30
	add_s	$26, $25, $27
	FPINVSQRT	$13, $26
	.loc	7 25 72	#@in 31
	mul_s	$f22, $14, $13
	.loc	7 25 81	#@in 31
	mul_s	$f24, $15, $13
	.loc	8 94 16	#@in 32
	and_m	$f26, $f22, $f7
	.loc	8 94 37	#@in 32
	and_m	$f25, $f24, $f7
	.loc	8 95 12	#@in 33
	c_ole_s	$f25, $f26
	bc1f	.trax_main.8
	.loc	7 25 90	#@in 31
	mul_s	$4, $12, $13
.trax_main.5:
	.loc	8 94 58	#@in 32
	and_m	$4, $4, $f7
	.loc	8 95 12	#@in 33
	c_ole_s	$4, $f26
	bc1f	.trax_main.8
	lw	$27, 36($sp)
.trax_main.6:
	j	.trax_main.9
	lw	$f9, 68($sp)
.trax_main.8:
	mul_s	$7, $12, $13
	and_m	$7, $7, $f7
	c_ole_s	$7, $f25
	lw	$14, 40($sp)
	lw	$f9, 68($sp)
	move	$27, $f9
	movt	$27, $14, $fcc0
.trax_main.9:
	.loc	8 96 12	#@in 33
	bne	$27, $f9, .trax_main.11.d
	addiu	$14, $27, 1
.trax_main.10:
	lw	$14, 36($sp)
	j	.trax_main.12
	lw	$f9, 68($sp)
.trax_main.11:
	addiu	$14, $27, 1
.trax_main.11.d:
	lw	$f9, 68($sp)
.trax_main.12:
	lw	$f9, 68($sp)
	.loc	8 97 12	#@in 33
	beq	$14, $f9, .trax_main.15
	lw	$6, 36($sp)
.trax_main.14:
	addiu	$6, $14, 1
.trax_main.15:
	.loc	8 89 59	#@in 34
	beqz	$27, .trax_main.20
	move	$25, $f22
.trax_main.17:
	lw	$7, 40($sp)
	.loc	8 89 75	#@in 34
	beq	$27, $7, .trax_main.20
	move	$25, $f24
.trax_main.19:
	mul_s	$25, $12, $13
.trax_main.20:
	c_olt_s	$25, $zero
	move	$1, $14
	movt	$1, $6, $fcc0
	.loc	8 89 59	#@in 35
	beqz	$1, .trax_main.25
	move	$3, $f22
.trax_main.22:
	lw	$f8, 40($sp)
	.loc	8 89 75	#@in 35
	beq	$1, $f8, .trax_main.25
	move	$3, $f24
.trax_main.24:
	mul_s	$3, $12, $13
.trax_main.25:
	c_olt_s	$25, $zero
	movt	$6, $14, $fcc0
	.loc	8 89 59	#@in 36
	beqz	$6, .trax_main.30
	move	$f2, $f22
.trax_main.27:
	lw	$f17, 40($sp)
	.loc	8 89 75	#@in 36
	beq	$6, $f17, .trax_main.30
	move	$f2, $f24
.trax_main.29:
	mul_s	$f2, $12, $13
.trax_main.30:
	.loc	8 89 59	#@in 37
	beqz	$1, .trax_main.33
	lw	$f8, 100($sp)
.trax_main.32:
	xori	$8, $1, 1
	move	$f8, $11
	movz	$f8, $10, $8
.trax_main.33:
	.loc	8 89 59	#@in 38
	beqz	$6, .trax_main.36
	lw	$f13, 100($sp)
.trax_main.35:
	xori	$8, $6, 1
	move	$f13, $11
	movz	$f13, $10, $8
.trax_main.36:
	.loc	8 89 59	#@in 39
	beqz	$27, .trax_main.39
	lw	$2, 100($sp)
.trax_main.38:
	xori	$8, $27, 1
	move	$2, $11
	movz	$2, $10, $8
.trax_main.39:
	.loc	5 31 82	#@in 14
	sub_s	$9, $f22, $f22
	.loc	5 31 104	#@in 14
	sub_s	$8, $f24, $f24
	lw	$4, 116($sp)
	add_s	$9, $4, $9
	mul_s	$f27, $12, $13
	add_s	$8, $9, $8
	.loc	5 31 126	#@in 14
	sub_s	$9, $f27, $f27
	add_s	$8, $8, $9
	.loc	5 32 12	#@in 14
	c_eq_s	$8, $zero
	bc1t	.trax_main.41
	lw	$8, 36($sp)
.trax_main.40:
	lw	$9, 36($sp)
	j	.trax_main.42
	lw	$15, 112($sp)
.trax_main.41:
	.loc	5 32 25	#@in 14
	add_s	$8, $f26, $f25
	and_m	$9, $f27, $f7
	add_s	$8, $8, $9
	c_olt_s	$zero, $8
	lw	$14, 40($sp)
	move	$8, $14
	movf	$8, $zero, $fcc0
	lw	$9, 36($sp)
	lw	$15, 112($sp)
.trax_main.42:
	move	$12, $15
	movz	$12, $9, $8
	sw	$9, 36($sp)
	.loc	6 32 10	#@in 4
	bnez	$12, .trax_main.44
	sw	$15, 112($sp)
.trax_main.43:
	lw	$7, 104($sp)
	lw	$f20, 108($sp)
	j	.trax_main.108
	move	$f31, $f18
.trax_main.44:
	FPINV	$f19, $f22
	FPINV	$12, $f24
	FPINV	$13, $f27
	c_olt_s	$f19, $zero
	lw	$8, 36($sp)
	lw	$17, 16($sp)
	move	$14, $8
	movt	$14, $17, $fcc0
	c_olt_s	$12, $zero
	lw	$9, 36($sp)
	move	$15, $9
	movt	$15, $17, $fcc0
	subu	$4, $17, $14
	c_olt_s	$13, $zero
	.loc	5 71 59	#@in 41
	addu	$26, $24, $4
	lw	$f4, 64($sp)
	subu	$5, $f4, $15
	lw	$7, 36($sp)
	move	$f0, $7
	movt	$f0, $17, $fcc0
	LOAD	$7, $26, 0
	.loc	5 72 63	#@in 41
	addu	$f1, $24, $5
	lw	$22, 60($sp)
	subu	$26, $22, $f0
	.loc	5 71 17	#@in 41
	addu	$f3, $24, $14
	.loc	5 72 63	#@in 41
	LOAD	$f1, $f1, 0
	.loc	5 73 63	#@in 41
	addu	$f4, $24, $26
	.loc	5 71 17	#@in 41
	LOAD	$f6, $f3, 0
	addu	$f3, $24, $15
	.loc	5 73 63	#@in 41
	LOAD	$f9, $f4, 0
	.loc	5 72 17	#@in 41
	LOAD	$f4, $f3, 1
	addu	$f3, $24, $f0
	.loc	5 73 17	#@in 41
	LOAD	$f3, $f3, 2
	lw	$8, 100($sp)
	.loc	5 71 59	#@in 41
	sub_s	$8, $7, $8
	.loc	5 72 63	#@in 41
	sub_s	$7, $f1, $10
	lw	$f12, 100($sp)
	.loc	5 71 17	#@in 41
	sub_s	$f6, $f6, $f12
	.loc	5 73 63	#@in 41
	sub_s	$f9, $f9, $11
	.loc	5 71 58	#@in 41
	mul_s	$f14, $8, $f19
	.loc	5 72 17	#@in 41
	sub_s	$f1, $f4, $10
	.loc	5 72 62	#@in 41
	mul_s	$f12, $7, $12
	.loc	5 73 17	#@in 41
	sub_s	$7, $f3, $11
	.loc	5 71 16	#@in 41
	mul_s	$f3, $f6, $f19
	.loc	5 73 62	#@in 41
	mul_s	$f4, $f9, $13
	mul_s	$f6, $f14, $f5
	.loc	5 72 16	#@in 41
	mul_s	$f1, $f1, $12
	mul_s	$f9, $f12, $f5
	.loc	5 73 16	#@in 41
	mul_s	$7, $7, $13
	FPMAX	$f12, $f3, $zero
	mul_s	$f3, $f4, $f5
	FPMIN	$f4, $f6, $f18
	.loc	5 75 20	#@in 41
	FPMAX	$f1, $f1, $f12
	.loc	5 76 20	#@in 41
	FPMIN	$f4, $f9, $f4
	.loc	5 75 12	#@in 41
	FPMAX	$7, $7, $f1
	.loc	5 76 12	#@in 41
	FPMIN	$f1, $f3, $f4
	.loc	5 87 12	#@in 40
	c_ole_s	$7, $f1
	bc1t	.trax_main.46.d
	.loc	3 10 17	#@in 4
	c_ole_s	$f18, $7
.trax_main.45:
	lw	$7, 104($sp)
	lw	$f20, 108($sp)
	.loc	5 87 12	#@in 40
	j	.trax_main.108
	move	$f31, $f18
.trax_main.46:
	.loc	3 10 17	#@in 4
	c_ole_s	$f18, $7
.trax_main.46.d:
	bc1f	.trax_main.48
	lw	$7, 104($sp)
.trax_main.47:
	lw	$f20, 108($sp)
	j	.trax_main.108
	move	$f31, $f18
.trax_main.48:
	.loc	10 48 12	#@in 42
	div_s	$f1, $3, $25
	.loc	10 48 12	#@in 43
	div_s	$f3, $f2, $25
	FPINV	$23, $25
	.loc	6 27 26	#@in 4
	addiu	$fp, $sp, 172
	addiu	$f29, $sp, 428
	lw	$3, 36($sp)
	lw	$f6, 36($sp)
	lw	$f20, 108($sp)
	move	$f31, $f18
.trax_main.49:
	sll	$7, $3, 3
	.loc	6 35 20	#@in 4
	addu	$7, $24, $7
	.loc	6 36 21	#@in 4
	LOAD	$3, $7, 6
	.loc	6 38 21	#@in 4
	bgez	$3, .trax_main.57
	.loc	6 37 21	#@in 4
	LOAD	$f17, $7, 7
.trax_main.50:
	sll	$f9, $f17, 3
	.loc	6 39 42	#@in 4
	addu	$f12, $24, $f9
	.loc	5 71 59	#@in 45
	addu	$f9, $f12, $4
	LOAD	$25, $f9, 0
	.loc	5 72 63	#@in 45
	addu	$f2, $f12, $5
	.loc	5 71 17	#@in 45
	addu	$3, $f12, $14
	.loc	5 72 63	#@in 45
	LOAD	$f14, $f2, 0
	.loc	5 73 63	#@in 45
	addu	$18, $f12, $26
	.loc	5 71 17	#@in 45
	LOAD	$f4, $3, 0
	addu	$17, $f12, $15
	.loc	5 73 63	#@in 45
	LOAD	$16, $18, 0
	.loc	5 71 59	#@in 47
	LOAD	$19, $f9, 8
	.loc	5 72 17	#@in 45
	LOAD	$f9, $17, 1
	addu	$20, $f12, $f0
	.loc	5 72 63	#@in 47
	LOAD	$f16, $f2, 8
	.loc	5 73 17	#@in 45
	LOAD	$f12, $20, 2
	.loc	5 71 17	#@in 47
	LOAD	$7, $3, 8
	.loc	5 73 63	#@in 47
	LOAD	$f2, $18, 8
	lw	$8, 100($sp)
	.loc	5 71 59	#@in 45
	sub_s	$21, $25, $8
	.loc	5 72 17	#@in 47
	LOAD	$3, $17, 9
	.loc	5 72 63	#@in 45
	sub_s	$f14, $f14, $10
	.loc	5 73 17	#@in 47
	LOAD	$25, $20, 10
	.loc	5 71 17	#@in 45
	sub_s	$17, $f4, $8
	.loc	5 73 63	#@in 45
	sub_s	$18, $16, $11
	.loc	5 71 58	#@in 45
	mul_s	$21, $21, $f19
	sub_s	$f28, $19, $8
	.loc	5 72 17	#@in 45
	sub_s	$f4, $f9, $10
	.loc	5 72 62	#@in 45
	mul_s	$20, $f14, $12
	sub_s	$f14, $f16, $10
	.loc	5 73 17	#@in 45
	sub_s	$19, $f12, $11
	.loc	5 71 16	#@in 45
	mul_s	$16, $17, $f19
	.loc	5 73 62	#@in 45
	mul_s	$17, $18, $13
	mul_s	$18, $21, $f5
	sub_s	$f9, $7, $8
	sub_s	$f2, $f2, $11
	mul_s	$f16, $f28, $f19
	.loc	5 72 16	#@in 45
	mul_s	$7, $f4, $12
	mul_s	$f12, $20, $f5
	sub_s	$f4, $3, $10
	mul_s	$f14, $f14, $12
	.loc	5 73 16	#@in 45
	mul_s	$3, $19, $13
	FPMAX	$f21, $16, $zero
	mul_s	$16, $17, $f5
	.loc	5 76 28	#@in 45
	FPMIN	$18, $18, $f31
	sub_s	$17, $25, $11
	mul_s	$f9, $f9, $f19
	mul_s	$f2, $f2, $13
	mul_s	$f16, $f16, $f5
	.loc	5 75 20	#@in 45
	FPMAX	$8, $7, $f21
	.loc	5 76 20	#@in 45
	FPMIN	$9, $f12, $18
	mul_s	$f12, $f4, $12
	mul_s	$7, $f14, $f5
	.loc	5 75 12	#@in 45
	FPMAX	$25, $3, $8
	.loc	5 76 12	#@in 45
	FPMIN	$8, $16, $9
	mul_s	$f14, $17, $13
	FPMAX	$9, $f9, $zero
	mul_s	$f2, $f2, $f5
	FPMIN	$f4, $f16, $f31
	c_ole_s	$25, $8
	FPMAX	$8, $f12, $9
	FPMIN	$f4, $7, $f4
	movf	$25, $f18, $fcc0
	FPMAX	$7, $f14, $8
	FPMIN	$f4, $f2, $f4
	c_ole_s	$7, $f4
	movf	$7, $f18, $fcc0
	.loc	3 10 17	#@in 4
	c_olt_s	$25, $f18
	bc1f	.trax_main.54
	addiu	$3, $f17, 1
.trax_main.51:
	c_olt_s	$7, $f18
	bc1t	.trax_main.53.d
	c_ole_s	$25, $7
.trax_main.52:
	j	.trax_main.49
	move	$3, $f17
.trax_main.53:
	c_ole_s	$25, $7
.trax_main.53.d:
	sll	$f2, $f6, 2
	move	$f4, $f17
	movt	$f4, $3, $fcc0
	.loc	6 44 17	#@in 4
	addu	$f9, $fp, $f2
	sw	$f4, 0($f9)
	movt	$25, $7, $fcc0
	.loc	6 45 17	#@in 4
	addu	$f9, $f29, $f2
	sw	$25, 0($f9)
	movt	$3, $f17, $fcc0
	.loc	6 47 17	#@in 4
	j	.trax_main.49
	addiu	$f6, $f6, 1
.trax_main.54:
	.loc	3 10 17	#@in 4
	c_olt_s	$7, $f18
	bc1t	.trax_main.49
	nop
	j	.trax_main.103
	nop
.trax_main.57:
	lw	$20, 56($sp)
	mul	$8, $3, $20
	addu	$8, $f17, $8
	.loc	8 262 25	#@in 48
	blez	$3, .trax_main.103
	addiu	$21, $8, -11
.trax_main.60:
	.loc	8 184 46	#@in 50
	addu	$25, $f17, $27
	.loc	8 186 57	#@in 50
	LOAD	$f14, $25, 3
	.loc	8 187 57	#@in 50
	LOAD	$3, $25, 6
	.loc	8 184 14	#@in 50
	addu	$7, $f17, $1
	.loc	8 184 30	#@in 50
	addu	$f2, $f17, $6
	.loc	8 186 17	#@in 50
	LOAD	$f12, $7, 3
	.loc	8 186 37	#@in 50
	LOAD	$f9, $f2, 3
	.loc	8 187 17	#@in 50
	LOAD	$8, $7, 6
	.loc	8 187 37	#@in 50
	LOAD	$f16, $f2, 6
	.loc	8 197 52	#@in 50
	sub_s	$22, $3, $2
	.loc	8 196 52	#@in 50
	sub_s	$f21, $f14, $2
	.loc	8 197 16	#@in 50
	sub_s	$3, $8, $f8
	.loc	8 200 21	#@in 50
	mul_s	$f4, $f1, $22
	.loc	8 196 34	#@in 50
	sub_s	$f9, $f9, $f13
	.loc	8 199 43	#@in 50
	mul_s	$f14, $f3, $f21
	.loc	8 197 34	#@in 50
	sub_s	$f16, $f16, $f13
	.loc	8 200 43	#@in 50
	mul_s	$f23, $f3, $22
	.loc	8 196 16	#@in 50
	sub_s	$18, $f12, $f8
	.loc	8 199 21	#@in 50
	mul_s	$8, $f1, $f21
	.loc	8 200 16	#@in 50
	sub_s	$f12, $3, $f4
	.loc	8 199 38	#@in 50
	sub_s	$3, $f9, $f14
	.loc	8 200 38	#@in 50
	sub_s	$f30, $f16, $f23
	.loc	8 199 16	#@in 50
	sub_s	$f4, $18, $8
	.loc	8 185 17	#@in 50
	LOAD	$f9, $7, 0
	.loc	8 185 57	#@in 50
	LOAD	$7, $25, 0
	.loc	8 143 15	#@in 51
	mul_s	$20, $f12, $3
	.loc	8 143 23	#@in 51
	mul_s	$f14, $f30, $f4
	.loc	8 143 15	#@in 51
	sub_s	$25, $20, $f14
	.loc	8 144 23	#@in 51
	c_eq_s	$25, $zero
	bc1f	.trax_main.63
	.loc	8 185 37	#@in 50
	LOAD	$f2, $f2, 0
.trax_main.62:
	mul_s	$25, $f15, $f12
	mul_s	$f16, $f15, $3
	mul_s	$16, $f15, $f30
	mul_s	$17, $f15, $f4
	.loc	8 134 22	#@in 52
	sub_s	$8, $25, $f12
	.loc	8 134 42	#@in 52
	sub_s	$9, $f16, $3
	.loc	8 134 22	#@in 53
	sub_s	$f23, $16, $f30
	.loc	8 134 42	#@in 53
	sub_s	$19, $17, $f4
	.loc	8 134 16	#@in 52
	sub_s	$25, $25, $8
	.loc	8 134 36	#@in 52
	sub_s	$f28, $f16, $9
	.loc	8 134 16	#@in 53
	sub_s	$16, $16, $f23
	.loc	8 134 36	#@in 53
	sub_s	$19, $17, $19
	.loc	8 135 16	#@in 52
	sub_s	$f16, $f12, $25
	.loc	8 136 29	#@in 52
	mul_s	$8, $25, $f28
	.loc	8 135 16	#@in 53
	sub_s	$f23, $f30, $16
	.loc	8 136 29	#@in 53
	mul_s	$9, $16, $19
	.loc	8 135 29	#@in 52
	sub_s	$17, $3, $f28
	.loc	8 136 25	#@in 52
	sub_s	$18, $20, $8
	.loc	8 136 40	#@in 52
	mul_s	$8, $f16, $f28
	.loc	8 135 29	#@in 53
	sub_s	$f28, $f4, $19
	.loc	8 136 25	#@in 53
	sub_s	$9, $f14, $9
	.loc	8 136 40	#@in 53
	mul_s	$19, $f23, $19
	.loc	8 136 24	#@in 52
	sub_s	$f14, $18, $8
	.loc	8 136 51	#@in 52
	mul_s	$25, $25, $17
	.loc	8 136 24	#@in 53
	sub_s	$9, $9, $19
	.loc	8 136 51	#@in 53
	mul_s	$8, $16, $f28
	.loc	8 136 12	#@in 52
	mul_s	$f16, $f16, $17
	.loc	8 136 23	#@in 52
	sub_s	$25, $f14, $25
	.loc	8 136 12	#@in 53
	mul_s	$f14, $f23, $f28
	.loc	8 136 23	#@in 53
	sub_s	$8, $9, $8
	.loc	8 136 12	#@in 52
	sub_s	$9, $f16, $25
	.loc	8 136 12	#@in 53
	sub_s	$8, $f14, $8
	.loc	8 145 13	#@in 51
	sub_s	$25, $9, $8
.trax_main.63:
	.loc	8 195 52	#@in 50
	sub_s	$7, $7, $2
	.loc	8 195 16	#@in 50
	sub_s	$8, $f9, $f8
	.loc	8 198 21	#@in 50
	mul_s	$9, $f1, $7
	.loc	8 195 34	#@in 50
	sub_s	$f2, $f2, $f13
	.loc	8 198 43	#@in 50
	mul_s	$f9, $f3, $7
	.loc	8 198 16	#@in 50
	sub_s	$f23, $8, $9
	.loc	8 198 38	#@in 50
	sub_s	$16, $f2, $f9
	.loc	8 143 15	#@in 54
	mul_s	$f14, $f23, $f30
	.loc	8 143 23	#@in 54
	mul_s	$f9, $16, $f12
	.loc	8 143 15	#@in 54
	sub_s	$f2, $f14, $f9
	.loc	8 144 23	#@in 54
	c_eq_s	$f2, $zero
	bc1f	.trax_main.66
	nop
.trax_main.65:
	mul_s	$f2, $f15, $f23
	mul_s	$f16, $f15, $f30
	mul_s	$17, $f15, $16
	mul_s	$18, $f15, $f12
	.loc	8 134 22	#@in 55
	sub_s	$8, $f2, $f23
	sub_s	$9, $f16, $f30
	.loc	8 134 22	#@in 56
	sub_s	$20, $17, $16
	sub_s	$19, $18, $f12
	.loc	8 134 16	#@in 55
	sub_s	$f2, $f2, $8
	sub_s	$f28, $f16, $9
	.loc	8 134 16	#@in 56
	sub_s	$17, $17, $20
	sub_s	$19, $18, $19
	.loc	8 135 16	#@in 55
	sub_s	$f16, $f23, $f2
	.loc	8 136 29	#@in 55
	mul_s	$9, $f2, $f28
	.loc	8 135 16	#@in 56
	sub_s	$20, $16, $17
	.loc	8 136 29	#@in 56
	mul_s	$8, $17, $19
	sub_s	$18, $f30, $f28
	.loc	8 136 25	#@in 55
	sub_s	$9, $f14, $9
	.loc	8 136 40	#@in 55
	mul_s	$f14, $f16, $f28
	sub_s	$f12, $f12, $19
	.loc	8 136 25	#@in 56
	sub_s	$8, $f9, $8
	.loc	8 136 40	#@in 56
	mul_s	$f9, $20, $19
	.loc	8 136 24	#@in 55
	sub_s	$9, $9, $f14
	.loc	8 136 51	#@in 55
	mul_s	$f2, $f2, $18
	.loc	8 136 24	#@in 56
	sub_s	$8, $8, $f9
	.loc	8 136 51	#@in 56
	mul_s	$f14, $17, $f12
	.loc	8 136 12	#@in 55
	mul_s	$f9, $f16, $18
	.loc	8 136 23	#@in 55
	sub_s	$f2, $9, $f2
	.loc	8 136 12	#@in 56
	mul_s	$9, $20, $f12
	.loc	8 136 23	#@in 56
	sub_s	$8, $8, $f14
	.loc	8 136 12	#@in 55
	sub_s	$f2, $f9, $f2
	.loc	8 136 12	#@in 56
	sub_s	$8, $9, $8
	.loc	8 145 13	#@in 54
	sub_s	$f2, $f2, $8
.trax_main.66:
	.loc	8 143 15	#@in 57
	mul_s	$f14, $f4, $16
	.loc	8 143 23	#@in 57
	mul_s	$f9, $3, $f23
	.loc	8 143 15	#@in 57
	sub_s	$f12, $f14, $f9
	.loc	8 144 23	#@in 57
	c_eq_s	$f12, $zero
	bc1f	.trax_main.69.d
	.loc	8 204 14	#@in 50
	c_olt_s	$25, $zero
.trax_main.68:
	mul_s	$f12, $f15, $f4
	mul_s	$f16, $f15, $16
	mul_s	$17, $f15, $3
	mul_s	$18, $f15, $f23
	sub_s	$8, $f12, $f4
	sub_s	$9, $f16, $16
	sub_s	$20, $17, $3
	sub_s	$19, $18, $f23
	sub_s	$f12, $f12, $8
	sub_s	$f28, $f16, $9
	sub_s	$17, $17, $20
	sub_s	$18, $18, $19
	sub_s	$f4, $f4, $f12
	.loc	8 136 29	#@in 58
	mul_s	$8, $f12, $f28
	sub_s	$3, $3, $17
	.loc	8 136 29	#@in 59
	mul_s	$9, $17, $18
	sub_s	$f16, $16, $f28
	.loc	8 136 25	#@in 58
	sub_s	$8, $f14, $8
	.loc	8 136 40	#@in 58
	mul_s	$16, $f4, $f28
	sub_s	$f14, $f23, $18
	.loc	8 136 25	#@in 59
	sub_s	$9, $f9, $9
	.loc	8 136 40	#@in 59
	mul_s	$f23, $3, $18
	.loc	8 136 24	#@in 58
	sub_s	$8, $8, $16
	.loc	8 136 51	#@in 58
	mul_s	$f9, $f12, $f16
	.loc	8 136 24	#@in 59
	sub_s	$9, $9, $f23
	.loc	8 136 51	#@in 59
	mul_s	$f12, $17, $f14
	.loc	8 136 12	#@in 58
	mul_s	$f4, $f4, $f16
	.loc	8 136 23	#@in 58
	sub_s	$f9, $8, $f9
	.loc	8 136 12	#@in 59
	mul_s	$8, $3, $f14
	.loc	8 136 23	#@in 59
	sub_s	$9, $9, $f12
	.loc	8 136 12	#@in 58
	sub_s	$3, $f4, $f9
	.loc	8 136 12	#@in 59
	sub_s	$8, $8, $9
	.loc	8 145 13	#@in 57
	sub_s	$f12, $3, $8
.trax_main.69:
	.loc	8 204 14	#@in 50
	c_olt_s	$25, $zero
.trax_main.69.d:
	bc1t	.trax_main.76.d
	.loc	8 204 52	#@in 50
	c_olt_s	$zero, $25
.trax_main.71:
	.loc	8 204 26	#@in 50
	c_olt_s	$f2, $zero
	bc1t	.trax_main.76.d
	.loc	8 204 52	#@in 50
	c_olt_s	$zero, $25
.trax_main.73:
	.loc	8 204 38	#@in 50
	c_olt_s	$f12, $zero
	bc1f	.trax_main.83.d
	.loc	8 206 17	#@in 50
	add_s	$9, $25, $f2
.trax_main.76:
	.loc	8 204 52	#@in 50
	c_olt_s	$zero, $25
.trax_main.76.d:
	bc1f	.trax_main.78
	lw	$8, 36($sp)
.trax_main.77:
	lw	$9, 36($sp)
	lw	$25, 36($sp)
	j	.trax_main.96
	move	$7, $f18
.trax_main.78:
	.loc	8 204 64	#@in 50
	c_olt_s	$zero, $f2
	bc1f	.trax_main.80
	lw	$8, 36($sp)
.trax_main.79:
	lw	$9, 36($sp)
	lw	$25, 36($sp)
	j	.trax_main.96
	move	$7, $f18
.trax_main.80:
	.loc	8 204 76	#@in 50
	c_olt_s	$zero, $f12
	bc1f	.trax_main.83
	lw	$8, 36($sp)
.trax_main.81:
	lw	$9, 36($sp)
	lw	$25, 36($sp)
	j	.trax_main.96
	move	$7, $f18
.trax_main.83:
	.loc	8 206 17	#@in 50
	add_s	$9, $25, $f2
.trax_main.83.d:
	add_s	$3, $9, $f12
	.loc	8 207 11	#@in 50
	and_m	$f4, $3, $f7
	.loc	8 207 24	#@in 50
	c_olt_s	$zero, $f4
	bc1t	.trax_main.85.d
	mul_s	$f4, $23, $7
.trax_main.84:
	lw	$8, 36($sp)
	lw	$9, 36($sp)
	lw	$25, 36($sp)
	j	.trax_main.96
	move	$7, $f18
.trax_main.85:
	mul_s	$f4, $23, $7
.trax_main.85.d:
	mul_s	$f9, $23, $f21
	mul_s	$f4, $25, $f4
	mul_s	$f9, $f2, $f9
	mul_s	$f14, $23, $22
	add_s	$f4, $f4, $f9
	mul_s	$f9, $f12, $f14
	.loc	8 211 16	#@in 50
	c_olt_s	$3, $zero
	bc1f	.trax_main.88
	add_s	$f4, $f4, $f9
.trax_main.86:
	.loc	8 211 29	#@in 50
	neg_s	$f4, $f4
.trax_main.88:
	.loc	8 212 16	#@in 50
	c_olt_s	$3, $zero
	bc1f	.trax_main.91
	move	$f9, $3
.trax_main.90:
	.loc	8 212 29	#@in 50
	neg_s	$f9, $3
.trax_main.91:
	mul_s	$f14, $zero, $f9
	.loc	8 213 16	#@in 50
	c_olt_s	$f14, $f4
	bc1t	.trax_main.93.d
	.loc	8 213 35	#@in 50
	mul_s	$f9, $f31, $f9
.trax_main.92:
	lw	$8, 36($sp)
	lw	$9, 36($sp)
	lw	$25, 36($sp)
	.loc	8 213 16	#@in 50
	j	.trax_main.96
	move	$7, $f18
.trax_main.93:
	.loc	8 213 35	#@in 50
	mul_s	$f9, $f31, $f9
.trax_main.93.d:
	c_ole_s	$f4, $f9
	bc1t	.trax_main.95.d
	FPINV	$3, $3
.trax_main.94:
	lw	$8, 36($sp)
	lw	$9, 36($sp)
	lw	$25, 36($sp)
	j	.trax_main.96
	move	$7, $f18
.trax_main.95:
	FPINV	$3, $3
.trax_main.95.d:
	mul_s	$7, $23, $7
	mul_s	$f4, $23, $f21
	mul_s	$7, $25, $7
	mul_s	$f4, $f2, $f4
	mul_s	$f9, $23, $22
	add_s	$7, $7, $f4
	mul_s	$f4, $f12, $f9
	add_s	$7, $7, $f4
	.loc	8 216 15	#@in 50
	mul_s	$7, $7, $3
	.loc	8 232 12	#@in 50
	mul_s	$8, $25, $3
	.loc	8 233 12	#@in 50
	mul_s	$9, $f2, $3
	.loc	8 234 12	#@in 50
	mul_s	$25, $f12, $3
.trax_main.96:
	.loc	8 265 17	#@in 48
	c_olt_s	$7, $f31
	bc1f	.trax_main.99
	nop
.trax_main.98:
	move	$f20, $f17
	move	$f31, $7
.trax_main.99:
	.loc	8 262 25	#@in 48
	bne	$f17, $21, .trax_main.60
	addiu	$f17, $f17, 11
.trax_main.103:
	.loc	6 63 23	#@in 4
	beqz	$f6, .trax_main.108
	lw	$7, 104($sp)
.trax_main.105:
	sll	$3, $f6, 2
	addu	$7, $f29, $3
	.loc	6 66 17	#@in 4
	lw	$7, -4($7)
	.loc	6 66 31	#@in 4
	c_olt_s	$7, $f31
	bc1f	.trax_main.103
	addiu	$f6, $f6, -1
.trax_main.106:
	addu	$7, $fp, $3
	.loc	6 69 9	#@in 4
	j	.trax_main.49
	.loc	6 69 16	#@in 4
	lw	$3, -4($7)
.trax_main.108:
	.loc	7 53 57	#@in 61
	LOAD	$27, $7, 0
	sw	$7, 104($sp)
	.loc	7 53 73	#@in 61
	LOAD	$15, $7, 1
	.loc	2 20 22
	bgez	$f20, .trax_main.110
	.loc	7 53 89	#@in 61
	LOAD	$14, $7, 2
.trax_main.109:
	lw	$12, 24($sp)
	lw	$13, 28($sp)
	lw	$25, 44($sp)
	lw	$26, 20($sp)
	lw	$7, 52($sp)
	lw	$f0, 32($sp)
	lw	$f4, 8($sp)
	lw	$f9, 48($sp)
	.loc	2 20 22
	j	.trax_main.328
	lw	$f16, 80($sp)
.trax_main.110:
	.loc	7 53 57	#@in 64
	LOAD	$12, $f20, 0
	.loc	7 53 73	#@in 64
	LOAD	$f13, $f20, 1
	.loc	7 53 89	#@in 64
	LOAD	$f1, $f20, 2
	.loc	7 53 57	#@in 65
	LOAD	$15, $f20, 3
	.loc	7 53 73	#@in 65
	LOAD	$14, $f20, 4
	.loc	7 53 89	#@in 65
	LOAD	$f6, $f20, 5
	.loc	7 53 57	#@in 66
	LOAD	$13, $f20, 6
	.loc	7 53 73	#@in 66
	LOAD	$f19, $f20, 7
	.loc	7 53 89	#@in 66
	LOAD	$f3, $f20, 8
	.loc	7 23 87	#@in 67
	sub_s	$7, $14, $f13
	.loc	7 23 98	#@in 67
	sub_s	$f14, $f6, $f1
	.loc	7 23 87	#@in 68
	sub_s	$f9, $f19, $f13
	.loc	7 23 98	#@in 68
	sub_s	$f17, $f3, $f1
	.loc	7 23 76	#@in 68
	sub_s	$f12, $13, $12
	.loc	7 23 76	#@in 67
	sub_s	$f16, $15, $12
	.loc	7 31 15	#@in 69
	mul_s	$8, $7, $f17
	.loc	7 31 27	#@in 69
	mul_s	$9, $f14, $f9
	.loc	7 31 38	#@in 69
	mul_s	$f14, $f14, $f12
	.loc	7 31 50	#@in 69
	mul_s	$f17, $f16, $f17
	.loc	7 31 15	#@in 69
	sub_s	$f4, $8, $9
	.loc	7 31 38	#@in 69
	sub_s	$f8, $f14, $f17
	.loc	7 31 61	#@in 69
	mul_s	$f9, $f16, $f9
	.loc	7 31 73	#@in 69
	mul_s	$f12, $7, $f12
	.loc	7 27 67	#@in 71
	mul_s	$f17, $f4, $f4
	.loc	7 27 79	#@in 71
	mul_s	$8, $f8, $f8
	.loc	7 31 61	#@in 69
	sub_s	$f9, $f9, $f12
	.loc	7 27 67	#@in 71
	add_s	$f12, $f17, $8
	.loc	7 27 91	#@in 71
	mul_s	$f14, $f9, $f9
	.loc	7 27 67	#@in 71
	add_s	$f14, $f12, $f14
	FPINVSQRT	$f12, $f14
	.loc	7 25 72	#@in 72
	mul_s	$f29, $f4, $f12
	.loc	7 25 81	#@in 72
	mul_s	$6, $f8, $f12
	.loc	7 27 67	#@in 74
	mul_s	$f14, $f29, $f22
	.loc	7 27 79	#@in 74
	mul_s	$f16, $6, $f24
	.loc	7 25 90	#@in 72
	mul_s	$27, $f9, $f12
	.loc	7 27 67	#@in 74
	add_s	$f12, $f14, $f16
	.loc	7 27 91	#@in 74
	mul_s	$f14, $27, $f27
	.loc	7 27 67	#@in 74
	add_s	$f14, $f12, $f14
	.loc	9 35 81	#@in 73
	c_olt_s	$zero, $f14
	bc1f	.trax_main.113.d
	.loc	8 95 12	#@in 75
	c_ole_s	$f25, $f26
.trax_main.112:
	.loc	7 26 61	#@in 76
	neg_s	$f29, $f29
	.loc	7 26 67	#@in 76
	neg_s	$6, $6
	.loc	7 26 73	#@in 76
	neg_s	$27, $27
.trax_main.113:
	.loc	8 95 12	#@in 75
	c_ole_s	$f25, $f26
.trax_main.113.d:
	bc1f	.trax_main.118
	and_m	$f16, $f27, $f7
.trax_main.115:
	c_ole_s	$f16, $f26
	bc1f	.trax_main.118
	lw	$1, 36($sp)
.trax_main.116:
	j	.trax_main.119
	lw	$f9, 68($sp)
.trax_main.118:
	and_m	$f17, $f27, $f7
	c_ole_s	$f17, $f25
	lw	$25, 40($sp)
	lw	$f9, 68($sp)
	move	$1, $f9
	movt	$1, $25, $fcc0
.trax_main.119:
	lw	$f9, 68($sp)
	.loc	8 96 12	#@in 75
	bne	$1, $f9, .trax_main.121.d
	addiu	$7, $1, 1
.trax_main.120:
	lw	$7, 36($sp)
	j	.trax_main.122
	lw	$f9, 68($sp)
.trax_main.121:
	addiu	$7, $1, 1
.trax_main.121.d:
	lw	$f9, 68($sp)
.trax_main.122:
	lw	$f9, 68($sp)
	.loc	8 97 12	#@in 75
	beq	$7, $f9, .trax_main.125
	lw	$f9, 36($sp)
.trax_main.124:
	addiu	$f9, $7, 1
.trax_main.125:
	.loc	8 89 59	#@in 77
	beqz	$1, .trax_main.128
	move	$f17, $f22
.trax_main.127:
	xori	$8, $1, 1
	move	$f17, $f27
	movz	$f17, $f24, $8
.trax_main.128:
	c_olt_s	$f17, $zero
	move	$f12, $7
	movt	$f12, $f9, $fcc0
	.loc	8 89 59	#@in 78
	beqz	$f12, .trax_main.131
	move	$25, $f22
.trax_main.130:
	xori	$8, $f12, 1
	move	$25, $f27
	movz	$25, $f24, $8
.trax_main.131:
	c_olt_s	$f17, $zero
	movt	$f9, $7, $fcc0
	.loc	8 89 59	#@in 79
	bnez	$f9, .trax_main.133.d
	xori	$8, $f9, 1
.trax_main.132:
	j	.trax_main.134
	move	$f27, $f22
.trax_main.133:
	xori	$8, $f9, 1
.trax_main.133.d:
	movz	$f27, $f24, $8
.trax_main.134:
	.loc	8 89 59	#@in 80
	beqz	$f12, .trax_main.137
	lw	$4, 100($sp)
.trax_main.136:
	xori	$8, $f12, 1
	move	$4, $11
	movz	$4, $10, $8
.trax_main.137:
	.loc	8 89 59	#@in 81
	beqz	$f9, .trax_main.140
	lw	$5, 100($sp)
.trax_main.139:
	xori	$8, $f9, 1
	move	$5, $11
	movz	$5, $10, $8
.trax_main.140:
	.loc	8 89 59	#@in 82
	beqz	$1, .trax_main.143
	lw	$2, 100($sp)
.trax_main.142:
	xori	$8, $1, 1
	move	$2, $11
	movz	$2, $10, $8
.trax_main.143:
	.loc	10 48 12	#@in 83
	div_s	$f8, $25, $f17
	.loc	10 48 12	#@in 84
	div_s	$f4, $f27, $f17
	.loc	8 184 46	#@in 87
	addu	$25, $f20, $1
	.loc	8 186 57	#@in 87
	LOAD	$1, $25, 3
	.loc	8 187 57	#@in 87
	LOAD	$26, $25, 6
	.loc	8 184 14	#@in 87
	addu	$f12, $f20, $f12
	.loc	8 184 30	#@in 87
	addu	$f9, $f20, $f9
	.loc	8 186 17	#@in 87
	LOAD	$3, $f12, 3
	.loc	8 186 37	#@in 87
	LOAD	$f0, $f9, 3
	.loc	8 187 17	#@in 87
	LOAD	$9, $f12, 6
	.loc	8 187 37	#@in 87
	LOAD	$8, $f9, 6
	.loc	8 197 52	#@in 87
	sub_s	$26, $26, $2
	.loc	8 196 52	#@in 87
	sub_s	$1, $1, $2
	.loc	8 197 16	#@in 87
	sub_s	$7, $9, $4
	.loc	8 196 34	#@in 87
	sub_s	$f0, $f0, $5
	.loc	8 197 34	#@in 87
	sub_s	$f14, $8, $5
	.loc	8 200 21	#@in 87
	mul_s	$f2, $f8, $26
	.loc	8 199 43	#@in 87
	mul_s	$f16, $f4, $1
	.loc	8 200 43	#@in 87
	mul_s	$8, $f4, $26
	.loc	8 196 16	#@in 87
	sub_s	$9, $3, $4
	.loc	8 199 21	#@in 87
	mul_s	$3, $f8, $1
	.loc	8 200 16	#@in 87
	sub_s	$7, $7, $f2
	.loc	8 199 38	#@in 87
	sub_s	$f2, $f0, $f16
	.loc	8 200 38	#@in 87
	sub_s	$f0, $f14, $8
	.loc	8 199 16	#@in 87
	sub_s	$3, $9, $3
	.loc	8 185 17	#@in 87
	LOAD	$f12, $f12, 0
	.loc	8 185 57	#@in 87
	LOAD	$16, $25, 0
	.loc	8 143 15	#@in 88
	mul_s	$17, $7, $f2
	.loc	8 143 23	#@in 88
	mul_s	$f14, $f0, $3
	.loc	8 143 15	#@in 88
	sub_s	$25, $17, $f14
	.loc	8 144 23	#@in 88
	c_eq_s	$25, $zero
	bc1f	.trax_main.146
	.loc	8 185 37	#@in 87
	LOAD	$f9, $f9, 0
.trax_main.145:
	.loc	8 133 16	#@in 89
	mul_s	$25, $f15, $7
	.loc	8 133 34	#@in 89
	mul_s	$f16, $f15, $f2
	.loc	8 133 16	#@in 90
	mul_s	$f30, $f15, $f0
	.loc	8 133 34	#@in 90
	mul_s	$f28, $f15, $3
	.loc	8 134 22	#@in 89
	sub_s	$8, $25, $7
	.loc	8 134 42	#@in 89
	sub_s	$9, $f16, $f2
	.loc	8 134 22	#@in 90
	sub_s	$18, $f30, $f0
	.loc	8 134 42	#@in 90
	sub_s	$19, $f28, $3
	.loc	8 134 16	#@in 89
	sub_s	$25, $25, $8
	.loc	8 134 36	#@in 89
	sub_s	$21, $f16, $9
	.loc	8 134 16	#@in 90
	sub_s	$f27, $f30, $18
	.loc	8 134 36	#@in 90
	sub_s	$20, $f28, $19
	.loc	8 135 16	#@in 89
	sub_s	$f16, $7, $25
	.loc	8 136 29	#@in 89
	mul_s	$8, $25, $21
	.loc	8 135 16	#@in 90
	sub_s	$18, $f0, $f27
	.loc	8 136 29	#@in 90
	mul_s	$9, $f27, $20
	.loc	8 135 29	#@in 89
	sub_s	$19, $f2, $21
	.loc	8 136 25	#@in 89
	sub_s	$8, $17, $8
	.loc	8 136 40	#@in 89
	mul_s	$21, $f16, $21
	.loc	8 135 29	#@in 90
	sub_s	$17, $3, $20
	.loc	8 136 25	#@in 90
	sub_s	$9, $f14, $9
	.loc	8 136 40	#@in 90
	mul_s	$20, $18, $20
	.loc	8 136 24	#@in 89
	sub_s	$f14, $8, $21
	.loc	8 136 51	#@in 89
	mul_s	$8, $25, $19
	.loc	8 136 24	#@in 90
	sub_s	$25, $9, $20
	.loc	8 136 51	#@in 90
	mul_s	$9, $f27, $17
	.loc	8 136 12	#@in 89
	mul_s	$f16, $f16, $19
	.loc	8 136 23	#@in 89
	sub_s	$f14, $f14, $8
	.loc	8 136 12	#@in 90
	mul_s	$8, $18, $17
	.loc	8 136 23	#@in 90
	sub_s	$25, $25, $9
	.loc	8 136 12	#@in 89
	sub_s	$f14, $f16, $f14
	.loc	8 136 12	#@in 90
	sub_s	$25, $8, $25
	.loc	8 145 13	#@in 88
	sub_s	$25, $f14, $25
.trax_main.146:
	.loc	8 195 52	#@in 87
	sub_s	$2, $16, $2
	.loc	8 195 16	#@in 87
	sub_s	$4, $f12, $4
	.loc	8 198 21	#@in 87
	mul_s	$f8, $f8, $2
	.loc	8 195 34	#@in 87
	sub_s	$5, $f9, $5
	.loc	8 198 43	#@in 87
	mul_s	$f4, $f4, $2
	.loc	8 198 16	#@in 87
	sub_s	$4, $4, $f8
	.loc	8 198 38	#@in 87
	sub_s	$f8, $5, $f4
	.loc	8 143 15	#@in 91
	mul_s	$f9, $4, $f0
	.loc	8 143 23	#@in 91
	mul_s	$f4, $f8, $7
	.loc	8 143 15	#@in 91
	sub_s	$5, $f9, $f4
	.loc	8 144 23	#@in 91
	c_eq_s	$5, $zero
	bc1f	.trax_main.149
	nop
.trax_main.148:
	.loc	8 133 16	#@in 92
	mul_s	$5, $f15, $4
	mul_s	$f12, $f15, $f0
	.loc	8 133 16	#@in 93
	mul_s	$f14, $f15, $f8
	mul_s	$f16, $f15, $7
	.loc	8 134 22	#@in 92
	sub_s	$8, $5, $4
	sub_s	$9, $f12, $f0
	.loc	8 134 22	#@in 93
	sub_s	$16, $f14, $f8
	sub_s	$18, $f16, $7
	.loc	8 134 16	#@in 92
	sub_s	$5, $5, $8
	sub_s	$17, $f12, $9
	.loc	8 134 16	#@in 93
	sub_s	$f12, $f14, $16
	sub_s	$16, $f16, $18
	.loc	8 135 16	#@in 92
	sub_s	$f14, $4, $5
	.loc	8 136 29	#@in 92
	mul_s	$9, $5, $17
	.loc	8 135 16	#@in 93
	sub_s	$f16, $f8, $f12
	.loc	8 136 29	#@in 93
	mul_s	$8, $f12, $16
	sub_s	$f0, $f0, $17
	.loc	8 136 25	#@in 92
	sub_s	$f9, $f9, $9
	.loc	8 136 40	#@in 92
	mul_s	$9, $f14, $17
	sub_s	$7, $7, $16
	.loc	8 136 25	#@in 93
	sub_s	$8, $f4, $8
	.loc	8 136 40	#@in 93
	mul_s	$16, $f16, $16
	.loc	8 136 24	#@in 92
	sub_s	$f4, $f9, $9
	.loc	8 136 51	#@in 92
	mul_s	$f9, $5, $f0
	.loc	8 136 24	#@in 93
	sub_s	$5, $8, $16
	.loc	8 136 51	#@in 93
	mul_s	$8, $f12, $7
	.loc	8 136 12	#@in 92
	mul_s	$f12, $f14, $f0
	.loc	8 136 23	#@in 92
	sub_s	$f4, $f4, $f9
	.loc	8 136 12	#@in 93
	mul_s	$7, $f16, $7
	.loc	8 136 23	#@in 93
	sub_s	$5, $5, $8
	.loc	8 136 12	#@in 92
	sub_s	$f0, $f12, $f4
	.loc	8 136 12	#@in 93
	sub_s	$5, $7, $5
	.loc	8 145 13	#@in 91
	sub_s	$5, $f0, $5
.trax_main.149:
	.loc	8 143 15	#@in 94
	mul_s	$f4, $3, $f8
	.loc	8 143 23	#@in 94
	mul_s	$f0, $f2, $4
	.loc	8 143 15	#@in 94
	sub_s	$7, $f4, $f0
	.loc	8 144 23	#@in 94
	c_eq_s	$7, $zero
	bc1f	.trax_main.152.d
	.loc	8 204 14	#@in 87
	c_olt_s	$25, $zero
.trax_main.151:
	mul_s	$7, $f15, $3
	mul_s	$f9, $f15, $f8
	mul_s	$f12, $f15, $f2
	mul_s	$f16, $f15, $4
	sub_s	$f14, $7, $3
	sub_s	$8, $f9, $f8
	sub_s	$9, $f12, $f2
	sub_s	$16, $f16, $4
	sub_s	$7, $7, $f14
	sub_s	$f14, $f9, $8
	sub_s	$f9, $f12, $9
	sub_s	$f12, $f16, $16
	sub_s	$3, $3, $7
	.loc	8 136 29	#@in 95
	mul_s	$8, $7, $f14
	sub_s	$f2, $f2, $f9
	.loc	8 136 29	#@in 96
	mul_s	$f16, $f9, $f12
	sub_s	$f8, $f8, $f14
	.loc	8 136 25	#@in 95
	sub_s	$f4, $f4, $8
	.loc	8 136 40	#@in 95
	mul_s	$f14, $3, $f14
	sub_s	$4, $4, $f12
	.loc	8 136 25	#@in 96
	sub_s	$f16, $f0, $f16
	.loc	8 136 40	#@in 96
	mul_s	$f12, $f2, $f12
	.loc	8 136 24	#@in 95
	sub_s	$f0, $f4, $f14
	.loc	8 136 51	#@in 95
	mul_s	$f4, $7, $f8
	.loc	8 136 24	#@in 96
	sub_s	$7, $f16, $f12
	.loc	8 136 51	#@in 96
	mul_s	$f9, $f9, $4
	.loc	8 136 12	#@in 95
	mul_s	$f8, $3, $f8
	.loc	8 136 23	#@in 95
	sub_s	$f4, $f0, $f4
	.loc	8 136 12	#@in 96
	mul_s	$3, $f2, $4
	.loc	8 136 23	#@in 96
	sub_s	$4, $7, $f9
	.loc	8 136 12	#@in 95
	sub_s	$7, $f8, $f4
	.loc	8 136 12	#@in 96
	sub_s	$3, $3, $4
	.loc	8 145 13	#@in 94
	sub_s	$7, $7, $3
.trax_main.152:
	.loc	8 204 14	#@in 87
	c_olt_s	$25, $zero
.trax_main.152.d:
	bc1t	.trax_main.159.d
	.loc	8 204 52	#@in 87
	c_olt_s	$zero, $25
.trax_main.154:
	.loc	8 204 26	#@in 87
	c_olt_s	$5, $zero
	bc1t	.trax_main.159.d
	.loc	8 204 52	#@in 87
	c_olt_s	$zero, $25
.trax_main.156:
	.loc	8 204 38	#@in 87
	c_olt_s	$7, $zero
	bc1f	.trax_main.166.d
	.loc	8 206 17	#@in 87
	add_s	$f2, $25, $5
.trax_main.159:
	.loc	8 204 52	#@in 87
	c_olt_s	$zero, $25
.trax_main.159.d:
	bc1f	.trax_main.161
	lw	$f4, 36($sp)
.trax_main.160:
	lw	$f8, 36($sp)
	lw	$f9, 36($sp)
	j	.trax_main.179
	move	$f12, $f18
.trax_main.161:
	.loc	8 204 64	#@in 87
	c_olt_s	$zero, $5
	bc1f	.trax_main.163
	lw	$f4, 36($sp)
.trax_main.162:
	lw	$f8, 36($sp)
	lw	$f9, 36($sp)
	j	.trax_main.179
	move	$f12, $f18
.trax_main.163:
	.loc	8 204 76	#@in 87
	c_olt_s	$zero, $7
	bc1f	.trax_main.166
	lw	$f4, 36($sp)
.trax_main.164:
	lw	$f8, 36($sp)
	lw	$f9, 36($sp)
	j	.trax_main.179
	move	$f12, $f18
.trax_main.166:
	.loc	8 206 17	#@in 87
	add_s	$f2, $25, $5
.trax_main.166.d:
	add_s	$3, $f2, $7
	.loc	8 207 11	#@in 87
	and_m	$f2, $3, $f7
	.loc	8 207 24	#@in 87
	c_olt_s	$zero, $f2
	bc1t	.trax_main.168.d
	FPINV	$f0, $f17
.trax_main.167:
	lw	$f4, 36($sp)
	lw	$f8, 36($sp)
	lw	$f9, 36($sp)
	j	.trax_main.179
	move	$f12, $f18
.trax_main.168:
	FPINV	$f0, $f17
.trax_main.168.d:
	mul_s	$f8, $f0, $2
	mul_s	$f9, $f0, $1
	mul_s	$f4, $25, $f8
	mul_s	$f8, $5, $f9
	mul_s	$f9, $f0, $26
	add_s	$f4, $f4, $f8
	mul_s	$f8, $7, $f9
	.loc	8 211 16	#@in 87
	c_olt_s	$3, $zero
	bc1f	.trax_main.171
	add_s	$4, $f4, $f8
.trax_main.169:
	.loc	8 211 29	#@in 87
	neg_s	$4, $4
.trax_main.171:
	.loc	8 212 16	#@in 87
	c_olt_s	$3, $zero
	bc1f	.trax_main.174
	move	$f0, $3
.trax_main.173:
	.loc	8 212 29	#@in 87
	neg_s	$f0, $3
.trax_main.174:
	mul_s	$f12, $zero, $f0
	.loc	8 213 16	#@in 87
	c_olt_s	$f12, $4
	bc1t	.trax_main.176.d
	mul_s	$f12, $f18, $f0
.trax_main.175:
	lw	$f4, 36($sp)
	lw	$f8, 36($sp)
	lw	$f9, 36($sp)
	j	.trax_main.179
	move	$f12, $f18
.trax_main.176:
	mul_s	$f12, $f18, $f0
.trax_main.176.d:
	.loc	8 213 35	#@in 87
	c_ole_s	$4, $f12
	bc1t	.trax_main.178.d
	FPINV	$f8, $f17
.trax_main.177:
	lw	$f4, 36($sp)
	lw	$f8, 36($sp)
	lw	$f9, 36($sp)
	j	.trax_main.179
	move	$f12, $f18
.trax_main.178:
	FPINV	$f8, $f17
.trax_main.178.d:
	FPINV	$f2, $3
	mul_s	$f16, $f8, $2
	mul_s	$f17, $f8, $1
	mul_s	$f14, $25, $f16
	mul_s	$f16, $5, $f17
	mul_s	$f17, $f8, $26
	add_s	$f12, $f14, $f16
	mul_s	$f14, $7, $f17
	.loc	8 232 12	#@in 87
	mul_s	$f4, $25, $f2
	add_s	$f12, $f12, $f14
	.loc	8 233 12	#@in 87
	mul_s	$f8, $5, $f2
	.loc	8 216 15	#@in 87
	mul_s	$f12, $f12, $f2
	.loc	8 234 12	#@in 87
	mul_s	$f9, $7, $f2
.trax_main.179:
	.loc	7 25 72	#@in 97
	mul_s	$12, $12, $f4
	.loc	7 25 72	#@in 98
	mul_s	$15, $15, $f8
	.loc	7 25 81	#@in 97
	mul_s	$f13, $f13, $f4
	.loc	7 25 81	#@in 98
	mul_s	$f17, $14, $f8
	.loc	9 81 31	#@in 19
	and_m	$f12, $12, $f7
	.loc	9 81 45	#@in 19
	and_m	$f14, $15, $f7
	.loc	7 25 72	#@in 99
	mul_s	$13, $13, $f9
	.loc	9 82 31	#@in 19
	and_m	$f16, $f13, $f7
	.loc	9 82 45	#@in 19
	and_m	$8, $f17, $f7
	.loc	7 25 81	#@in 99
	mul_s	$f19, $f19, $f9
	.loc	7 25 90	#@in 97
	mul_s	$1, $f1, $f4
	.loc	7 25 90	#@in 98
	mul_s	$3, $f6, $f8
	.loc	9 81 31	#@in 19
	add_s	$14, $f12, $f14
	.loc	9 82 31	#@in 19
	add_s	$f8, $f16, $8
	.loc	9 81 59	#@in 19
	and_m	$8, $13, $f7
	.loc	9 82 59	#@in 19
	and_m	$f12, $f19, $f7
	.loc	9 83 31	#@in 19
	and_m	$f2, $1, $f7
	.loc	9 83 45	#@in 19
	and_m	$f4, $3, $f7
	.loc	7 25 90	#@in 99
	mul_s	$f0, $f3, $f9
	.loc	9 81 31	#@in 19
	add_s	$8, $14, $8
	.loc	9 82 31	#@in 19
	add_s	$f14, $f8, $f12
	.loc	9 83 31	#@in 19
	add_s	$f4, $f2, $f4
	.loc	9 83 59	#@in 19
	and_m	$f6, $f0, $f7
	lw	$16, 96($sp)
	mul_s	$8, $16, $8
	mul_s	$9, $16, $f14
	.loc	9 83 31	#@in 19
	add_s	$f8, $f4, $f6
	.loc	9 84 15	#@in 19
	and_m	$14, $f29, $f7
	.loc	9 84 33	#@in 19
	and_m	$25, $6, $f7
	.loc	9 84 15	#@in 19
	mul_s	$8, $14, $8
	.loc	9 84 33	#@in 19
	mul_s	$9, $25, $9
	mul_s	$f12, $16, $f8
	.loc	9 84 51	#@in 19
	and_m	$f14, $27, $f7
	.loc	9 84 15	#@in 19
	add_s	$f9, $8, $9
	.loc	9 84 51	#@in 19
	mul_s	$f12, $f14, $f12
	add_s	$f8, $12, $15
	.loc	9 84 15	#@in 19
	add_s	$12, $f9, $f12
	add_s	$f9, $f8, $13
	.loc	9 85 33	#@in 19
	mul_s	$f8, $12, $f29
	.loc	9 60 12	#@in 100
	c_olt_s	$zero, $f8
	bc1f	.trax_main.185
	add_s	$f22, $f9, $f8
.trax_main.180:
	.loc	9 44 15	#@in 101
	and_m	$7, $f22, $f7
	lw	$f30, 92($sp)
	.loc	9 45 13	#@in 101
	c_olt_s	$7, $f30
	bc1f	.trax_main.182
	lw	$8, 40($sp)
.trax_main.181:
	sw	$f30, 92($sp)
	add_s	$f22, $f22, $8
	.loc	9 46 16	#@in 101
	j	.trax_main.193
	lw	$f16, 80($sp)
.trax_main.182:
	lw	$f23, 88($sp)
	.loc	9 47 13	#@in 101
	c_olt_s	$7, $f23
	bc1f	.trax_main.184
	sw	$f30, 92($sp)
.trax_main.183:
	lw	$19, 84($sp)
	sw	$f23, 88($sp)
	mul_s	$7, $f22, $19
	.loc	9 49 21	#@in 101
	and_m	$f2, $7, $f7
	lw	$f16, 80($sp)
	mul_s	$f2, $f2, $f16
	.loc	9 49 17	#@in 101
	add_s	$f1, $7, $f2
	lw	$9, 76($sp)
	.loc	9 49 16	#@in 101
	j	.trax_main.193
	mul_s	$f22, $f1, $9
.trax_main.184:
	lw	$f16, 80($sp)
	sw	$f23, 88($sp)
	mul_s	$f9, $7, $f16
	.loc	9 51 12	#@in 101
	j	.trax_main.193
	add_s	$f22, $f22, $f9
.trax_main.185:
	.loc	9 60 45	#@in 100
	c_olt_s	$f8, $zero
	bc1f	.trax_main.193
	lw	$f16, 80($sp)
.trax_main.186:
	.loc	9 54 70	#@in 102
	neg_s	$8, $f22
	.loc	9 44 15	#@in 103
	and_m	$9, $8, $f7
	lw	$f30, 92($sp)
	.loc	9 45 13	#@in 103
	c_olt_s	$9, $f30
	bc1f	.trax_main.188.d
	lw	$f23, 88($sp)
.trax_main.187:
	lw	$9, 40($sp)
	.loc	9 46 16	#@in 103
	j	.trax_main.191
	add_s	$f8, $8, $9
.trax_main.188:
	lw	$f23, 88($sp)
.trax_main.188.d:
	.loc	9 47 13	#@in 103
	c_olt_s	$9, $f23
	bc1f	.trax_main.190
	lw	$19, 84($sp)
.trax_main.189:
	mul_s	$8, $8, $19
	.loc	9 49 21	#@in 103
	and_m	$9, $8, $f7
	mul_s	$9, $9, $f16
	.loc	9 49 17	#@in 103
	add_s	$8, $8, $9
	lw	$9, 76($sp)
	.loc	9 49 16	#@in 103
	j	.trax_main.191
	mul_s	$f8, $8, $9
.trax_main.190:
	mul_s	$9, $9, $f16
	.loc	9 51 12	#@in 103
	add_s	$f8, $8, $9
.trax_main.191:
	.loc	9 54 55	#@in 102
	neg_s	$f22, $f8
.trax_main.193:
	add_s	$9, $f13, $f17
	.loc	9 85 61	#@in 19
	mul_s	$8, $12, $6
	add_s	$9, $9, $f19
	.loc	9 60 12	#@in 104
	c_olt_s	$zero, $8
	bc1f	.trax_main.199
	add_s	$f24, $9, $8
.trax_main.194:
	.loc	9 44 15	#@in 105
	and_m	$f12, $f24, $f7
	lw	$f30, 92($sp)
	.loc	9 45 13	#@in 105
	c_olt_s	$f12, $f30
	bc1f	.trax_main.196
	lw	$f4, 40($sp)
.trax_main.195:
	.loc	9 46 16	#@in 105
	j	.trax_main.207
	add_s	$f24, $f24, $f4
.trax_main.196:
	lw	$f23, 88($sp)
	.loc	9 47 13	#@in 105
	c_olt_s	$f12, $f23
	bc1f	.trax_main.198
	lw	$19, 84($sp)
.trax_main.197:
	mul_s	$f12, $f24, $19
	.loc	9 49 21	#@in 105
	and_m	$f13, $f12, $f7
	mul_s	$f13, $f13, $f16
	.loc	9 49 17	#@in 105
	add_s	$f12, $f12, $f13
	lw	$9, 76($sp)
	.loc	9 49 16	#@in 105
	j	.trax_main.207
	mul_s	$f24, $f12, $9
.trax_main.198:
	mul_s	$8, $f12, $f16
	.loc	9 51 12	#@in 105
	j	.trax_main.207
	add_s	$f24, $f24, $8
.trax_main.199:
	.loc	9 60 45	#@in 104
	c_olt_s	$8, $zero
	bc1f	.trax_main.207
	.loc	9 54 70	#@in 106
	neg_s	$8, $f24
.trax_main.200:
	.loc	9 44 15	#@in 107
	and_m	$9, $8, $f7
	lw	$f30, 92($sp)
	.loc	9 45 13	#@in 107
	c_olt_s	$9, $f30
	bc1f	.trax_main.202.d
	lw	$f23, 88($sp)
.trax_main.201:
	lw	$9, 40($sp)
	.loc	9 46 16	#@in 107
	j	.trax_main.205
	add_s	$13, $8, $9
.trax_main.202:
	lw	$f23, 88($sp)
.trax_main.202.d:
	.loc	9 47 13	#@in 107
	c_olt_s	$9, $f23
	bc1f	.trax_main.204
	lw	$19, 84($sp)
.trax_main.203:
	mul_s	$8, $8, $19
	.loc	9 49 21	#@in 107
	and_m	$9, $8, $f7
	mul_s	$9, $9, $f16
	.loc	9 49 17	#@in 107
	add_s	$8, $8, $9
	lw	$9, 76($sp)
	.loc	9 49 16	#@in 107
	j	.trax_main.205
	mul_s	$13, $8, $9
.trax_main.204:
	mul_s	$13, $9, $f16
	.loc	9 51 12	#@in 107
	add_s	$13, $8, $13
.trax_main.205:
	.loc	9 54 55	#@in 106
	neg_s	$f24, $13
.trax_main.207:
	add_s	$9, $1, $3
	.loc	9 85 89	#@in 19
	mul_s	$8, $12, $27
	add_s	$9, $9, $f0
	.loc	9 60 12	#@in 20
	c_olt_s	$zero, $8
	bc1f	.trax_main.213
	add_s	$f25, $9, $8
.trax_main.208:
	.loc	9 44 15	#@in 21
	and_m	$f19, $f25, $f7
	lw	$f30, 92($sp)
	.loc	9 45 13	#@in 21
	c_olt_s	$f19, $f30
	bc1f	.trax_main.210
	lw	$8, 40($sp)
.trax_main.209:
	add_s	$f25, $f25, $8
	.loc	9 46 16	#@in 21
	j	.trax_main.221
	lw	$f2, 72($sp)
.trax_main.210:
	lw	$f23, 88($sp)
	.loc	9 47 13	#@in 21
	c_olt_s	$f19, $f23
	bc1f	.trax_main.212
	lw	$19, 84($sp)
.trax_main.211:
	mul_s	$f17, $f25, $19
	.loc	9 49 21	#@in 21
	and_m	$f19, $f17, $f7
	mul_s	$f19, $f19, $f16
	.loc	9 49 17	#@in 21
	add_s	$f17, $f17, $f19
	lw	$9, 76($sp)
	mul_s	$f25, $f17, $9
	.loc	9 49 16	#@in 21
	j	.trax_main.221
	lw	$f2, 72($sp)
.trax_main.212:
	mul_s	$8, $f19, $f16
	.loc	9 51 12	#@in 21
	add_s	$f25, $f25, $8
	j	.trax_main.221
	lw	$f2, 72($sp)
.trax_main.213:
	.loc	9 60 45	#@in 20
	c_olt_s	$8, $zero
	bc1f	.trax_main.220
	.loc	9 54 70	#@in 108
	neg_s	$8, $f25
.trax_main.214:
	.loc	9 44 15	#@in 109
	and_m	$12, $8, $f7
	lw	$f30, 92($sp)
	.loc	9 45 13	#@in 109
	c_olt_s	$12, $f30
	bc1f	.trax_main.216
	lw	$7, 40($sp)
.trax_main.215:
	.loc	9 46 16	#@in 109
	j	.trax_main.219
	add_s	$12, $8, $7
.trax_main.216:
	lw	$f23, 88($sp)
	.loc	9 47 13	#@in 109
	c_olt_s	$12, $f23
	bc1f	.trax_main.218
	lw	$19, 84($sp)
.trax_main.217:
	mul_s	$12, $8, $19
	.loc	9 49 21	#@in 109
	and_m	$14, $12, $f7
	mul_s	$14, $14, $f16
	.loc	9 49 17	#@in 109
	add_s	$13, $12, $14
	lw	$9, 76($sp)
	.loc	9 49 16	#@in 109
	j	.trax_main.219
	mul_s	$12, $13, $9
.trax_main.218:
	mul_s	$2, $12, $f16
	.loc	9 51 12	#@in 109
	add_s	$12, $8, $2
.trax_main.219:
	.loc	9 54 55	#@in 108
	neg_s	$f25, $12
	.loc	9 60 45	#@in 20
	j	.trax_main.221
	lw	$f2, 72($sp)
.trax_main.220:
	lw	$f2, 72($sp)
.trax_main.221:
	.loc	7 53 57	#@in 111
	LOAD	$9, $f2, 0
	.loc	7 53 73	#@in 111
	LOAD	$13, $f2, 1
	.loc	7 53 89	#@in 111
	LOAD	$8, $f2, 2
	.loc	7 23 76	#@in 113
	sub_s	$12, $9, $f22
	.loc	7 23 87	#@in 113
	sub_s	$13, $13, $f24
	.loc	7 27 67	#@in 115
	mul_s	$9, $12, $12
	.loc	7 27 79	#@in 115
	mul_s	$15, $13, $13
	.loc	7 23 98	#@in 113
	sub_s	$14, $8, $f25
	.loc	7 27 67	#@in 115
	add_s	$8, $9, $15
	.loc	7 27 91	#@in 115
	mul_s	$9, $14, $14
	.loc	7 27 67	#@in 115
	add_s	$8, $8, $9
	FPINVSQRT	$15, $8
	.loc	10 58 12	#@in 116
	FPSQRT	$f26, $8
	.loc	7 25 72	#@in 117
	mul_s	$7, $12, $15
	.loc	7 25 81	#@in 117
	mul_s	$4, $13, $15
	.loc	7 27 67	#@in 118
	mul_s	$8, $f29, $7
	.loc	7 27 79	#@in 118
	mul_s	$9, $6, $4
	.loc	7 25 90	#@in 117
	mul_s	$3, $14, $15
	.loc	7 27 67	#@in 118
	add_s	$8, $8, $9
	.loc	7 27 91	#@in 118
	mul_s	$9, $27, $3
	.loc	7 27 67	#@in 118
	add_s	$f27, $8, $9
	.loc	4 85 16	#@in 5
	c_ole_s	$f27, $zero
	bc1f	.trax_main.223
	sw	$f2, 72($sp)
.trax_main.222:
	lw	$25, 44($sp)
	lw	$7, 52($sp)
	lw	$f9, 48($sp)
	j	.trax_main.327
	lw	$f27, 36($sp)
.trax_main.223:
	.loc	8 94 16	#@in 119
	and_m	$f17, $7, $f7
	.loc	8 94 37	#@in 119
	and_m	$f19, $4, $f7
	.loc	8 95 12	#@in 18
	c_ole_s	$f19, $f17
	bc1f	.trax_main.228
	.loc	8 94 58	#@in 119
	and_m	$12, $3, $f7
.trax_main.225:
	.loc	8 95 12	#@in 18
	c_ole_s	$12, $f17
	bc1f	.trax_main.228
	lw	$f9, 68($sp)
.trax_main.226:
	j	.trax_main.229
	lw	$f29, 36($sp)
.trax_main.228:
	and_m	$15, $3, $f7
	c_ole_s	$15, $f19
	lw	$12, 40($sp)
	lw	$f9, 68($sp)
	move	$f29, $f9
	movt	$f29, $12, $fcc0
.trax_main.229:
	lw	$f9, 68($sp)
	.loc	8 96 12	#@in 18
	bne	$f29, $f9, .trax_main.231.d
	addiu	$14, $f29, 1
.trax_main.230:
	lw	$14, 36($sp)
	j	.trax_main.232
	lw	$f9, 68($sp)
.trax_main.231:
	addiu	$14, $f29, 1
.trax_main.231.d:
	lw	$f9, 68($sp)
.trax_main.232:
	lw	$f9, 68($sp)
	.loc	8 97 12	#@in 18
	beq	$14, $f9, .trax_main.235
	lw	$f31, 36($sp)
.trax_main.234:
	addiu	$f31, $14, 1
.trax_main.235:
	.loc	8 89 59	#@in 120
	beqz	$f29, .trax_main.238
	move	$13, $7
.trax_main.237:
	xori	$5, $f29, 1
	move	$13, $3
	movz	$13, $4, $5
.trax_main.238:
	c_olt_s	$13, $zero
	move	$fp, $14
	movt	$fp, $f31, $fcc0
	.loc	8 89 59	#@in 121
	beqz	$fp, .trax_main.241
	move	$12, $7
.trax_main.240:
	xori	$f2, $fp, 1
	move	$12, $3
	movz	$12, $4, $f2
.trax_main.241:
	c_olt_s	$13, $zero
	movt	$f31, $14, $fcc0
	.loc	8 89 59	#@in 122
	beqz	$f31, .trax_main.244
	move	$14, $7
.trax_main.243:
	xori	$f8, $f31, 1
	move	$14, $3
	movz	$14, $4, $f8
.trax_main.244:
	.loc	8 89 59	#@in 123
	beqz	$fp, .trax_main.247
	move	$23, $f22
.trax_main.246:
	xori	$f12, $fp, 1
	move	$23, $f25
	movz	$23, $f24, $f12
.trax_main.247:
	.loc	8 89 59	#@in 124
	beqz	$f31, .trax_main.250
	move	$27, $f22
.trax_main.249:
	xori	$f13, $f31, 1
	move	$27, $f25
	movz	$27, $f24, $f13
.trax_main.250:
	.loc	8 89 59	#@in 125
	beqz	$f29, .trax_main.253
	move	$6, $f22
.trax_main.252:
	xori	$8, $f29, 1
	move	$6, $f25
	movz	$6, $f24, $8
.trax_main.253:
	.loc	5 31 16	#@in 127
	sub_s	$8, $f22, $f22
	.loc	5 31 38	#@in 127
	sub_s	$15, $f24, $f24
	.loc	5 31 60	#@in 127
	sub_s	$9, $f25, $f25
	add_s	$15, $8, $15
	.loc	5 31 82	#@in 127
	sub_s	$8, $7, $7
	add_s	$15, $15, $9
	.loc	5 31 104	#@in 127
	sub_s	$9, $4, $4
	add_s	$8, $15, $8
	.loc	5 31 126	#@in 127
	sub_s	$15, $3, $3
	add_s	$8, $8, $9
	add_s	$8, $8, $15
	.loc	5 32 12	#@in 127
	c_eq_s	$8, $zero
	bc1t	.trax_main.255.d
	.loc	5 32 25	#@in 127
	add_s	$f17, $f17, $f19
.trax_main.254:
	.loc	5 32 12	#@in 127
	j	.trax_main.256
	lw	$f19, 36($sp)
.trax_main.255:
	.loc	5 32 25	#@in 127
	add_s	$f17, $f17, $f19
.trax_main.255.d:
	and_m	$f19, $3, $f7
	add_s	$f17, $f17, $f19
	c_olt_s	$zero, $f17
	lw	$15, 40($sp)
	move	$f19, $15
	movf	$f19, $zero, $fcc0
.trax_main.256:
	.loc	5 44 12	#@in 126
	beqz	$f19, .trax_main.259
	lw	$8, 36($sp)
.trax_main.258:
	c_ole_s	$zero, $f26
	lw	$25, 40($sp)
	move	$8, $25
	movf	$8, $zero, $fcc0
.trax_main.259:
	.loc	6 84 10	#@in 7
	bnez	$8, .trax_main.261
	lw	$8, 36($sp)
.trax_main.260:
	lw	$25, 44($sp)
	lw	$3, 36($sp)
	lw	$7, 52($sp)
	j	.trax_main.326
	lw	$f9, 48($sp)
.trax_main.261:
	FPINV	$1, $7
	FPINV	$5, $4
	FPINV	$f3, $3
	c_olt_s	$1, $zero
	lw	$3, 36($sp)
	lw	$17, 16($sp)
	move	$2, $3
	movt	$2, $17, $fcc0
	c_olt_s	$5, $zero
	move	$4, $3
	movt	$4, $17, $fcc0
	subu	$f0, $17, $2
	c_olt_s	$f3, $zero
	.loc	5 71 59	#@in 129
	addu	$8, $24, $f0
	lw	$f4, 64($sp)
	subu	$f1, $f4, $4
	move	$f8, $3
	movt	$f8, $17, $fcc0
	LOAD	$f9, $8, 0
	.loc	5 72 63	#@in 129
	addu	$9, $24, $f1
	lw	$22, 60($sp)
	subu	$f13, $22, $f8
	.loc	5 71 17	#@in 129
	addu	$8, $24, $2
	.loc	5 72 63	#@in 129
	LOAD	$f17, $9, 0
	.loc	5 73 63	#@in 129
	addu	$9, $24, $f13
	.loc	5 71 17	#@in 129
	LOAD	$26, $8, 0
	addu	$8, $24, $4
	.loc	5 73 63	#@in 129
	LOAD	$3, $9, 0
	.loc	5 72 17	#@in 129
	LOAD	$25, $8, 1
	addu	$8, $24, $f8
	.loc	5 73 17	#@in 129
	LOAD	$15, $8, 2
	.loc	5 71 59	#@in 129
	sub_s	$9, $f9, $f22
	.loc	5 72 63	#@in 129
	sub_s	$8, $f17, $f24
	.loc	5 71 17	#@in 129
	sub_s	$26, $26, $f22
	.loc	5 73 63	#@in 129
	sub_s	$3, $3, $f25
	.loc	5 71 58	#@in 129
	mul_s	$f2, $9, $1
	.loc	5 72 17	#@in 129
	sub_s	$25, $25, $f24
	.loc	5 72 62	#@in 129
	mul_s	$7, $8, $5
	.loc	5 73 17	#@in 129
	sub_s	$15, $15, $f25
	.loc	5 71 16	#@in 129
	mul_s	$26, $26, $1
	.loc	5 73 62	#@in 129
	mul_s	$3, $3, $f3
	mul_s	$f2, $f2, $f5
	.loc	5 72 16	#@in 129
	mul_s	$25, $25, $5
	mul_s	$7, $7, $f5
	.loc	5 73 16	#@in 129
	mul_s	$15, $15, $f3
	FPMAX	$9, $26, $zero
	mul_s	$8, $3, $f5
	.loc	5 76 28	#@in 129
	FPMIN	$26, $f2, $f26
	.loc	5 75 20	#@in 129
	FPMAX	$25, $25, $9
	.loc	5 76 20	#@in 129
	FPMIN	$26, $7, $26
	.loc	5 75 12	#@in 129
	FPMAX	$9, $15, $25
	.loc	5 76 12	#@in 129
	FPMIN	$8, $8, $26
	.loc	5 87 12	#@in 128
	c_ole_s	$9, $8
	bc1t	.trax_main.263.d
	.loc	3 10 17	#@in 7
	c_ole_s	$f18, $9
.trax_main.262:
	lw	$8, 36($sp)
	lw	$25, 44($sp)
	lw	$3, 36($sp)
	lw	$7, 52($sp)
	.loc	5 87 12	#@in 128
	j	.trax_main.326
	lw	$f9, 48($sp)
.trax_main.263:
	.loc	3 10 17	#@in 7
	c_ole_s	$f18, $9
.trax_main.263.d:
	bc1f	.trax_main.265
	lw	$8, 36($sp)
.trax_main.264:
	lw	$25, 44($sp)
	lw	$3, 36($sp)
	lw	$7, 52($sp)
	j	.trax_main.326
	lw	$f9, 48($sp)
.trax_main.265:
	.loc	10 48 12	#@in 130
	div_s	$f19, $12, $13
	.loc	10 48 12	#@in 131
	div_s	$12, $14, $13
	FPINV	$13, $13
	.loc	6 80 26	#@in 7
	addiu	$14, $sp, 684
	lw	$15, 36($sp)
	lw	$26, 36($sp)
.trax_main.266:
	sll	$8, $26, 3
	.loc	6 87 20	#@in 7
	addu	$8, $24, $8
	.loc	6 88 21	#@in 7
	LOAD	$25, $8, 6
	.loc	6 90 21	#@in 7
	bgez	$25, .trax_main.275
	.loc	6 89 21	#@in 7
	LOAD	$26, $8, 7
.trax_main.267:
	sll	$25, $26, 3
	.loc	6 91 41	#@in 7
	addu	$3, $24, $25
	.loc	5 71 59	#@in 133
	addu	$f4, $3, $f0
	LOAD	$25, $f4, 0
	.loc	5 72 63	#@in 133
	addu	$f2, $3, $f1
	.loc	5 71 17	#@in 133
	addu	$7, $3, $2
	.loc	5 72 63	#@in 133
	LOAD	$f9, $f2, 0
	.loc	5 73 63	#@in 133
	addu	$f14, $3, $f13
	.loc	5 71 17	#@in 133
	LOAD	$f6, $7, 0
	addu	$16, $3, $4
	.loc	5 73 63	#@in 133
	LOAD	$f28, $f14, 0
	.loc	5 71 59	#@in 135
	LOAD	$f17, $f4, 8
	.loc	5 72 17	#@in 133
	LOAD	$f4, $16, 1
	addu	$17, $3, $f8
	.loc	5 72 63	#@in 135
	LOAD	$f12, $f2, 8
	.loc	5 73 17	#@in 133
	LOAD	$f2, $17, 2
	.loc	5 71 17	#@in 135
	LOAD	$7, $7, 8
	.loc	5 73 63	#@in 135
	LOAD	$f14, $f14, 8
	.loc	5 71 59	#@in 133
	sub_s	$f30, $25, $f22
	.loc	5 72 17	#@in 135
	LOAD	$3, $16, 9
	.loc	5 72 63	#@in 133
	sub_s	$16, $f9, $f24
	.loc	5 73 17	#@in 135
	LOAD	$25, $17, 10
	.loc	5 71 17	#@in 133
	sub_s	$f6, $f6, $f22
	.loc	5 73 63	#@in 133
	sub_s	$f9, $f28, $f25
	.loc	5 71 58	#@in 133
	mul_s	$17, $f30, $1
	sub_s	$20, $f17, $f22
	.loc	5 72 17	#@in 133
	sub_s	$18, $f4, $f24
	.loc	5 72 62	#@in 133
	mul_s	$19, $16, $5
	sub_s	$f12, $f12, $f24
	.loc	5 73 17	#@in 133
	sub_s	$f4, $f2, $f25
	.loc	5 71 16	#@in 133
	mul_s	$f17, $f6, $1
	.loc	5 73 62	#@in 133
	mul_s	$16, $f9, $f3
	mul_s	$17, $17, $f5
	sub_s	$f6, $7, $f22
	sub_s	$f9, $f14, $f25
	mul_s	$f14, $20, $1
	.loc	5 72 16	#@in 133
	mul_s	$f2, $18, $5
	mul_s	$7, $19, $f5
	sub_s	$3, $3, $f24
	mul_s	$f12, $f12, $5
	.loc	5 73 16	#@in 133
	mul_s	$f4, $f4, $f3
	FPMAX	$18, $f17, $zero
	mul_s	$f17, $16, $f5
	.loc	5 76 28	#@in 133
	FPMIN	$16, $17, $f26
	sub_s	$25, $25, $f25
	mul_s	$f6, $f6, $1
	mul_s	$f9, $f9, $f3
	mul_s	$f14, $f14, $f5
	.loc	5 75 20	#@in 133
	FPMAX	$8, $f2, $18
	.loc	5 76 20	#@in 133
	FPMIN	$9, $7, $16
	mul_s	$7, $3, $5
	mul_s	$f2, $f12, $f5
	.loc	5 75 12	#@in 133
	FPMAX	$3, $f4, $8
	.loc	5 76 12	#@in 133
	FPMIN	$f12, $f17, $9
	mul_s	$25, $25, $f3
	FPMAX	$f6, $f6, $zero
	mul_s	$f4, $f9, $f5
	FPMIN	$8, $f14, $f26
	c_ole_s	$3, $f12
	FPMAX	$7, $7, $f6
	FPMIN	$8, $f2, $8
	movf	$3, $f18, $fcc0
	FPMAX	$f2, $25, $7
	FPMIN	$8, $f4, $8
	c_ole_s	$f2, $8
	movf	$f2, $f18, $fcc0
	.loc	6 93 17	#@in 7
	c_olt_s	$3, $f18
	bc1f	.trax_main.271
	addiu	$f4, $26, 1
.trax_main.268:
	.loc	6 93 23	#@in 7
	c_olt_s	$f2, $f18
	bc1f	.trax_main.274
	sll	$f9, $15, 2
.trax_main.270:
	.loc	6 94 17	#@in 7
	addu	$f6, $14, $f9
	sw	$f4, 0($f6)
	.loc	6 95 17	#@in 7
	j	.trax_main.266
	addiu	$15, $15, 1
.trax_main.271:
	.loc	6 98 23	#@in 7
	c_olt_s	$f2, $f18
	bc1t	.trax_main.274.d
	c_olt_s	$3, $f18
.trax_main.273:
	lw	$25, 44($sp)
	lw	$7, 52($sp)
	j	.trax_main.323
	lw	$f9, 48($sp)
.trax_main.274:
	c_olt_s	$3, $f18
.trax_main.274.d:
	movt	$f4, $26, $fcc0
	.loc	6 99 24	#@in 7
	j	.trax_main.266
	move	$26, $f4
.trax_main.275:
	lw	$9, 56($sp)
	mul	$7, $25, $9
	addu	$7, $26, $7
	.loc	6 103 33	#@in 7
	bgtz	$25, .trax_main.278
	addiu	$f17, $7, -11
.trax_main.277:
	lw	$25, 44($sp)
	lw	$7, 52($sp)
	j	.trax_main.323
	lw	$f9, 48($sp)
.trax_main.278:
	.loc	8 184 14	#@in 17
	addu	$f9, $26, $fp
	.loc	8 184 30	#@in 17
	addu	$f14, $26, $f31
	.loc	8 184 46	#@in 17
	addu	$16, $26, $f29
	.loc	8 185 17	#@in 17
	LOAD	$f2, $f9, 0
	.loc	8 185 37	#@in 17
	LOAD	$3, $f14, 0
	.loc	8 185 57	#@in 17
	LOAD	$f4, $16, 0
	.loc	8 186 17	#@in 17
	LOAD	$25, $f9, 3
	.loc	8 186 37	#@in 17
	LOAD	$7, $f14, 3
	.loc	8 186 57	#@in 17
	LOAD	$f6, $16, 3
	.loc	8 187 17	#@in 17
	LOAD	$f12, $f9, 6
	.loc	8 187 37	#@in 17
	LOAD	$f9, $f14, 6
	.loc	8 187 57	#@in 17
	LOAD	$f14, $16, 6
	.loc	8 191 96	#@in 17
	sub_s	$18, $f6, $f4
	.loc	8 191 85	#@in 17
	sub_s	$16, $7, $3
	.loc	8 191 48	#@in 17
	sub_s	$17, $f9, $3
	.loc	8 191 59	#@in 17
	sub_s	$8, $f14, $f4
	.loc	8 191 74	#@in 17
	sub_s	$19, $25, $f2
	.loc	8 191 37	#@in 17
	sub_s	$20, $f12, $f2
	.loc	7 31 15	#@in 136
	mul_s	$9, $17, $18
	.loc	7 31 27	#@in 136
	mul_s	$21, $8, $16
	.loc	7 31 38	#@in 136
	mul_s	$22, $8, $19
	.loc	7 31 50	#@in 136
	mul_s	$18, $20, $18
	.loc	7 31 15	#@in 136
	sub_s	$8, $9, $21
	.loc	7 31 38	#@in 136
	sub_s	$9, $22, $18
	.loc	7 31 61	#@in 136
	mul_s	$16, $20, $16
	.loc	7 31 73	#@in 136
	mul_s	$17, $17, $19
	.loc	7 27 67	#@in 137
	mul_s	$8, $8, $8
	.loc	7 27 79	#@in 137
	mul_s	$9, $9, $9
	.loc	7 31 61	#@in 136
	sub_s	$16, $16, $17
	.loc	7 27 67	#@in 137
	add_s	$8, $8, $9
	.loc	7 27 91	#@in 137
	mul_s	$9, $16, $16
	.loc	7 27 67	#@in 137
	add_s	$8, $8, $9
	.loc	8 192 29	#@in 17
	c_eq_s	$8, $zero
	bc1f	.trax_main.280.d
	.loc	8 197 52	#@in 17
	sub_s	$f21, $f14, $6
.trax_main.279:
	lw	$25, 44($sp)
	lw	$7, 52($sp)
	.loc	8 192 29	#@in 17
	j	.trax_main.320
	lw	$f9, 48($sp)
.trax_main.280:
	.loc	8 197 52	#@in 17
	sub_s	$f21, $f14, $6
.trax_main.280.d:
	.loc	8 196 52	#@in 17
	sub_s	$f6, $f6, $6
	.loc	8 197 16	#@in 17
	sub_s	$f12, $f12, $23
	.loc	8 200 21	#@in 17
	mul_s	$f14, $f19, $f21
	.loc	8 196 34	#@in 17
	sub_s	$7, $7, $27
	.loc	8 199 43	#@in 17
	mul_s	$16, $12, $f6
	.loc	8 197 34	#@in 17
	sub_s	$f9, $f9, $27
	.loc	8 200 43	#@in 17
	mul_s	$8, $12, $f21
	.loc	8 196 16	#@in 17
	sub_s	$9, $25, $23
	.loc	8 199 21	#@in 17
	mul_s	$17, $f19, $f6
	.loc	8 200 16	#@in 17
	sub_s	$21, $f12, $f14
	.loc	8 199 38	#@in 17
	sub_s	$7, $7, $16
	.loc	8 200 38	#@in 17
	sub_s	$25, $f9, $8
	.loc	8 199 16	#@in 17
	sub_s	$22, $9, $17
	.loc	8 143 15	#@in 138
	mul_s	$f14, $21, $7
	.loc	8 143 23	#@in 138
	mul_s	$f9, $25, $22
	.loc	8 143 15	#@in 138
	sub_s	$f12, $f14, $f9
	.loc	8 144 23	#@in 138
	c_eq_s	$f12, $zero
	bc1f	.trax_main.283.d
	.loc	8 195 52	#@in 17
	sub_s	$16, $f4, $6
.trax_main.282:
	.loc	8 133 16	#@in 139
	mul_s	$f12, $f15, $21
	.loc	8 133 34	#@in 139
	mul_s	$16, $f15, $7
	.loc	8 133 16	#@in 140
	mul_s	$17, $f15, $25
	.loc	8 133 34	#@in 140
	mul_s	$18, $f15, $22
	.loc	8 134 22	#@in 139
	sub_s	$8, $f12, $21
	.loc	8 134 42	#@in 139
	sub_s	$9, $16, $7
	.loc	8 134 22	#@in 140
	sub_s	$19, $17, $25
	.loc	8 134 42	#@in 140
	sub_s	$20, $18, $22
	.loc	8 134 16	#@in 139
	sub_s	$f12, $f12, $8
	.loc	8 134 36	#@in 139
	sub_s	$f23, $16, $9
	.loc	8 134 16	#@in 140
	sub_s	$16, $17, $19
	.loc	8 134 36	#@in 140
	sub_s	$19, $18, $20
	.loc	8 135 16	#@in 139
	sub_s	$17, $21, $f12
	.loc	8 136 29	#@in 139
	mul_s	$8, $f12, $f23
	.loc	8 135 16	#@in 140
	sub_s	$f28, $25, $16
	.loc	8 136 29	#@in 140
	mul_s	$9, $16, $19
	.loc	8 135 29	#@in 139
	sub_s	$18, $7, $f23
	.loc	8 136 25	#@in 139
	sub_s	$8, $f14, $8
	.loc	8 136 40	#@in 139
	mul_s	$20, $17, $f23
	.loc	8 135 29	#@in 140
	sub_s	$f14, $22, $19
	.loc	8 136 25	#@in 140
	sub_s	$f9, $f9, $9
	.loc	8 136 40	#@in 140
	mul_s	$19, $f28, $19
	.loc	8 136 24	#@in 139
	sub_s	$8, $8, $20
	.loc	8 136 51	#@in 139
	mul_s	$9, $f12, $18
	.loc	8 136 24	#@in 140
	sub_s	$f9, $f9, $19
	.loc	8 136 51	#@in 140
	mul_s	$16, $16, $f14
	.loc	8 136 12	#@in 139
	mul_s	$f12, $17, $18
	.loc	8 136 23	#@in 139
	sub_s	$8, $8, $9
	.loc	8 136 12	#@in 140
	mul_s	$f14, $f28, $f14
	.loc	8 136 23	#@in 140
	sub_s	$9, $f9, $16
	.loc	8 136 12	#@in 139
	sub_s	$f12, $f12, $8
	.loc	8 136 12	#@in 140
	sub_s	$f14, $f14, $9
	.loc	8 145 13	#@in 138
	sub_s	$f12, $f12, $f14
.trax_main.283:
	.loc	8 195 52	#@in 17
	sub_s	$16, $f4, $6
.trax_main.283.d:
	.loc	8 195 16	#@in 17
	sub_s	$f14, $f2, $23
	.loc	8 198 21	#@in 17
	mul_s	$8, $f19, $16
	.loc	8 195 34	#@in 17
	sub_s	$f9, $3, $27
	.loc	8 198 43	#@in 17
	mul_s	$9, $12, $16
	.loc	8 198 16	#@in 17
	sub_s	$f4, $f14, $8
	.loc	8 198 38	#@in 17
	sub_s	$f2, $f9, $9
	.loc	8 143 15	#@in 141
	mul_s	$f14, $f4, $25
	.loc	8 143 23	#@in 141
	mul_s	$f9, $f2, $21
	.loc	8 143 15	#@in 141
	sub_s	$3, $f14, $f9
	.loc	8 144 23	#@in 141
	c_eq_s	$3, $zero
	bc1f	.trax_main.286
	nop
.trax_main.285:
	.loc	8 133 16	#@in 142
	mul_s	$3, $f15, $f4
	mul_s	$17, $f15, $25
	.loc	8 133 16	#@in 143
	mul_s	$18, $f15, $f2
	mul_s	$19, $f15, $21
	.loc	8 134 22	#@in 142
	sub_s	$8, $3, $f4
	sub_s	$9, $17, $25
	.loc	8 134 22	#@in 143
	sub_s	$20, $18, $f2
	sub_s	$f23, $19, $21
	.loc	8 134 16	#@in 142
	sub_s	$3, $3, $8
	sub_s	$f30, $17, $9
	.loc	8 134 16	#@in 143
	sub_s	$17, $18, $20
	sub_s	$f23, $19, $f23
	.loc	8 135 16	#@in 142
	sub_s	$f28, $f4, $3
	.loc	8 136 29	#@in 142
	mul_s	$8, $3, $f30
	.loc	8 135 16	#@in 143
	sub_s	$18, $f2, $17
	.loc	8 136 29	#@in 143
	mul_s	$9, $17, $f23
	sub_s	$19, $25, $f30
	.loc	8 136 25	#@in 142
	sub_s	$8, $f14, $8
	.loc	8 136 40	#@in 142
	mul_s	$f30, $f28, $f30
	sub_s	$f14, $21, $f23
	.loc	8 136 25	#@in 143
	sub_s	$9, $f9, $9
	.loc	8 136 40	#@in 143
	mul_s	$f9, $18, $f23
	.loc	8 136 24	#@in 142
	sub_s	$8, $8, $f30
	.loc	8 136 51	#@in 142
	mul_s	$3, $3, $19
	.loc	8 136 24	#@in 143
	sub_s	$9, $9, $f9
	.loc	8 136 51	#@in 143
	mul_s	$17, $17, $f14
	.loc	8 136 12	#@in 142
	mul_s	$f9, $f28, $19
	.loc	8 136 23	#@in 142
	sub_s	$8, $8, $3
	.loc	8 136 12	#@in 143
	mul_s	$f14, $18, $f14
	.loc	8 136 23	#@in 143
	sub_s	$9, $9, $17
	.loc	8 136 12	#@in 142
	sub_s	$8, $f9, $8
	.loc	8 136 12	#@in 143
	sub_s	$f14, $f14, $9
	.loc	8 145 13	#@in 141
	sub_s	$3, $8, $f14
.trax_main.286:
	.loc	8 143 15	#@in 144
	mul_s	$f14, $22, $f2
	.loc	8 143 23	#@in 144
	mul_s	$f9, $7, $f4
	.loc	8 143 15	#@in 144
	sub_s	$17, $f14, $f9
	.loc	8 144 23	#@in 144
	c_eq_s	$17, $zero
	bc1f	.trax_main.289.d
	.loc	8 204 14	#@in 17
	c_olt_s	$f12, $zero
.trax_main.288:
	mul_s	$17, $f15, $22
	mul_s	$18, $f15, $f2
	mul_s	$19, $f15, $7
	mul_s	$f23, $f15, $f4
	sub_s	$8, $17, $22
	sub_s	$9, $18, $f2
	sub_s	$f28, $19, $7
	sub_s	$f30, $f23, $f4
	sub_s	$17, $17, $8
	sub_s	$20, $18, $9
	sub_s	$f28, $19, $f28
	sub_s	$f30, $f23, $f30
	sub_s	$18, $22, $17
	.loc	8 136 29	#@in 145
	mul_s	$8, $17, $20
	sub_s	$19, $7, $f28
	.loc	8 136 29	#@in 146
	mul_s	$9, $f28, $f30
	sub_s	$f23, $f2, $20
	.loc	8 136 25	#@in 145
	sub_s	$8, $f14, $8
	.loc	8 136 40	#@in 145
	mul_s	$20, $18, $20
	sub_s	$f14, $f4, $f30
	.loc	8 136 25	#@in 146
	sub_s	$9, $f9, $9
	.loc	8 136 40	#@in 146
	mul_s	$f30, $19, $f30
	.loc	8 136 24	#@in 145
	sub_s	$8, $8, $20
	.loc	8 136 51	#@in 145
	mul_s	$f9, $17, $f23
	.loc	8 136 24	#@in 146
	sub_s	$9, $9, $f30
	.loc	8 136 51	#@in 146
	mul_s	$17, $f28, $f14
	.loc	8 136 12	#@in 145
	mul_s	$f23, $18, $f23
	.loc	8 136 23	#@in 145
	sub_s	$8, $8, $f9
	.loc	8 136 12	#@in 146
	mul_s	$f14, $19, $f14
	.loc	8 136 23	#@in 146
	sub_s	$9, $9, $17
	.loc	8 136 12	#@in 145
	sub_s	$8, $f23, $8
	.loc	8 136 12	#@in 146
	sub_s	$9, $f14, $9
	.loc	8 145 13	#@in 144
	sub_s	$17, $8, $9
.trax_main.289:
	.loc	8 204 14	#@in 17
	c_olt_s	$f12, $zero
.trax_main.289.d:
	bc1t	.trax_main.296.d
	.loc	8 204 52	#@in 17
	c_olt_s	$zero, $f12
.trax_main.291:
	.loc	8 204 26	#@in 17
	c_olt_s	$3, $zero
	bc1t	.trax_main.296.d
	.loc	8 204 52	#@in 17
	c_olt_s	$zero, $f12
.trax_main.293:
	.loc	8 204 38	#@in 17
	c_olt_s	$17, $zero
	bc1f	.trax_main.303.d
	.loc	8 206 17	#@in 17
	add_s	$8, $f12, $3
.trax_main.296:
	.loc	8 204 52	#@in 17
	c_olt_s	$zero, $f12
.trax_main.296.d:
	bc1f	.trax_main.298
	lw	$f9, 48($sp)
.trax_main.297:
	lw	$25, 44($sp)
	j	.trax_main.320
	lw	$7, 52($sp)
.trax_main.298:
	.loc	8 204 64	#@in 17
	c_olt_s	$zero, $3
	bc1f	.trax_main.300
	lw	$f9, 48($sp)
.trax_main.299:
	lw	$25, 44($sp)
	j	.trax_main.320
	lw	$7, 52($sp)
.trax_main.300:
	.loc	8 204 76	#@in 17
	c_olt_s	$zero, $17
	bc1f	.trax_main.303
	lw	$f9, 48($sp)
.trax_main.301:
	lw	$25, 44($sp)
	j	.trax_main.320
	lw	$7, 52($sp)
.trax_main.303:
	.loc	8 206 17	#@in 17
	add_s	$8, $f12, $3
.trax_main.303.d:
	add_s	$f9, $8, $17
	.loc	8 207 11	#@in 17
	and_m	$8, $f9, $f7
	.loc	8 207 24	#@in 17
	c_olt_s	$zero, $8
	bc1t	.trax_main.305.d
	mul_s	$8, $13, $16
.trax_main.304:
	lw	$25, 44($sp)
	lw	$7, 52($sp)
	j	.trax_main.320
	lw	$f9, 48($sp)
.trax_main.305:
	mul_s	$8, $13, $16
.trax_main.305.d:
	mul_s	$9, $13, $f6
	mul_s	$8, $f12, $8
	mul_s	$9, $3, $9
	mul_s	$f14, $13, $f21
	add_s	$8, $8, $9
	mul_s	$9, $17, $f14
	.loc	8 211 16	#@in 17
	c_olt_s	$f9, $zero
	bc1f	.trax_main.308
	add_s	$f14, $8, $9
.trax_main.306:
	.loc	8 211 29	#@in 17
	neg_s	$f14, $f14
.trax_main.308:
	.loc	8 212 16	#@in 17
	c_olt_s	$f9, $zero
	bc1f	.trax_main.311
	move	$8, $f9
.trax_main.310:
	.loc	8 212 29	#@in 17
	neg_s	$8, $f9
.trax_main.311:
	mul_s	$9, $zero, $8
	.loc	8 213 16	#@in 17
	c_olt_s	$9, $f14
	bc1t	.trax_main.313.d
	.loc	8 213 35	#@in 17
	mul_s	$8, $f26, $8
.trax_main.312:
	lw	$25, 44($sp)
	lw	$7, 52($sp)
	.loc	8 213 16	#@in 17
	j	.trax_main.320
	lw	$f9, 48($sp)
.trax_main.313:
	.loc	8 213 35	#@in 17
	mul_s	$8, $f26, $8
.trax_main.313.d:
	c_ole_s	$f14, $8
	bc1t	.trax_main.315.d
	mul_s	$16, $13, $16
.trax_main.314:
	lw	$25, 44($sp)
	lw	$7, 52($sp)
	j	.trax_main.320
	lw	$f9, 48($sp)
.trax_main.315:
	mul_s	$16, $13, $16
.trax_main.315.d:
	mul_s	$f14, $13, $f6
	mul_s	$f6, $13, $f21
	.loc	8 219 32	#@in 17
	and_m	$8, $16, $f7
	.loc	8 219 43	#@in 17
	and_m	$9, $f14, $f7
	.loc	8 221 32	#@in 17
	and_m	$f2, $f2, $f7
	.loc	8 221 43	#@in 17
	and_m	$18, $7, $f7
	.loc	8 219 28	#@in 17
	FPMAX	$9, $8, $9
	.loc	8 219 55	#@in 17
	and_m	$7, $f6, $f7
	.loc	8 221 28	#@in 17
	FPMAX	$8, $f2, $18
	.loc	8 221 55	#@in 17
	and_m	$25, $25, $f7
	.loc	8 219 24	#@in 17
	FPMAX	$f2, $9, $7
	.loc	8 220 32	#@in 17
	and_m	$9, $f4, $f7
	.loc	8 220 43	#@in 17
	and_m	$7, $22, $f7
	.loc	8 221 24	#@in 17
	FPMAX	$25, $8, $25
	.loc	8 220 28	#@in 17
	FPMAX	$8, $9, $7
	.loc	8 220 55	#@in 17
	and_m	$7, $21, $f7
	.loc	8 224 40	#@in 17
	add_s	$9, $25, $f2
	.loc	8 220 24	#@in 17
	FPMAX	$18, $8, $7
	lw	$7, 52($sp)
	mul_s	$8, $7, $18
	mul_s	$9, $f11, $9
	.loc	8 223 40	#@in 17
	add_s	$19, $18, $f2
	FPINV	$f4, $f9
	.loc	8 52 21	#@in 17
	mul_s	$8, $8, $25
	.loc	8 225 65	#@in 17
	mul_s	$9, $9, $18
	mul_s	$18, $f11, $19
	.loc	8 52 21	#@in 17
	add_s	$f9, $8, $9
	.loc	8 225 84	#@in 17
	mul_s	$8, $18, $25
	.loc	8 226 31	#@in 17
	and_m	$9, $f12, $f7
	.loc	8 226 41	#@in 17
	and_m	$25, $3, $f7
	.loc	8 226 27	#@in 17
	FPMAX	$9, $9, $25
	.loc	8 226 52	#@in 17
	and_m	$25, $17, $f7
	.loc	8 52 21	#@in 17
	add_s	$8, $f9, $8
	.loc	8 226 23	#@in 17
	FPMAX	$25, $9, $25
	mul_s	$9, $f10, $25
	lw	$f9, 48($sp)
	mul_s	$f21, $f9, $8
	.loc	8 53 21	#@in 17
	mul_s	$8, $9, $f2
	.loc	8 227 64	#@in 17
	mul_s	$f21, $f21, $f2
	mul_s	$f2, $f10, $f2
	mul_s	$9, $f12, $16
	mul_s	$3, $3, $f14
	.loc	8 53 21	#@in 17
	add_s	$8, $8, $f21
	.loc	8 227 83	#@in 17
	mul_s	$25, $f2, $25
	add_s	$9, $9, $3
	mul_s	$3, $17, $f6
	.loc	8 53 21	#@in 17
	add_s	$f2, $8, $25
	add_s	$8, $9, $3
	lw	$25, 44($sp)
	mul_s	$9, $25, $f2
	.loc	8 227 102	#@in 17
	and_m	$3, $f4, $f7
	.loc	8 216 15	#@in 17
	mul_s	$8, $8, $f4
	.loc	8 227 25	#@in 17
	mul_s	$9, $9, $3
	.loc	8 228 19	#@in 17
	c_olt_s	$9, $8
	bc1f	.trax_main.320
	.loc	3 10 17	#@in 7
	c_olt_s	$8, $f18
.trax_main.317:
	bc1f	.trax_main.320
	lw	$8, 40($sp)
.trax_main.318:
	j	.trax_main.326
	lw	$3, 36($sp)
.trax_main.320:
	.loc	6 103 33	#@in 7
	beq	$26, $f17, .trax_main.323
	addiu	$8, $26, 11
.trax_main.321:
	move	$26, $8
	sw	$25, 44($sp)
	sw	$f9, 48($sp)
	j	.trax_main.278
	sw	$7, 52($sp)
.trax_main.323:
	.loc	6 108 19	#@in 7
	bnez	$15, .trax_main.325
	lw	$8, 36($sp)
.trax_main.324:
	j	.trax_main.326
	lw	$3, 36($sp)
.trax_main.325:
	sll	$26, $15, 2
	addu	$26, $14, $26
	.loc	6 110 16	#@in 7
	lw	$26, -4($26)
	.loc	6 110 22	#@in 7
	addiu	$15, $15, -1
	sw	$25, 44($sp)
	sw	$f9, 48($sp)
	.loc	6 110 9	#@in 7
	j	.trax_main.266
	sw	$7, 52($sp)
.trax_main.326:
	lw	$3, 36($sp)
	movn	$f27, $3, $8
.trax_main.327:
	.loc	8 70 48	#@in 147
	LOAD	$8, $f20, 10
	lw	$12, 24($sp)
	mul_s	$14, $12, $f27
	lw	$f0, 32($sp)
	mul	$8, $8, $f0
	lw	$13, 28($sp)
	.loc	9 28 68	#@in 148
	addu	$15, $13, $8
	.loc	7 53 57	#@in 149
	LOAD	$8, $15, 4
	.loc	7 53 73	#@in 149
	LOAD	$9, $15, 5
	.loc	7 53 89	#@in 149
	LOAD	$1, $15, 6
	lw	$26, 20($sp)
	add_s	$14, $26, $14
	.loc	7 25 72	#@in 150
	mul_s	$27, $8, $14
	.loc	7 25 81	#@in 150
	mul_s	$15, $9, $14
	.loc	7 25 90	#@in 150
	mul_s	$14, $1, $14
	lw	$f4, 8($sp)
.trax_main.328:
	FPMIN	$8, $27, $f4
	lw	$f12, 0($sp)
	lw	$17, 16($sp)
	mul	$9, $f12, $17
	FPMAX	$8, $8, $zero
	lw	$f19, 12($sp)
	.loc	7 58 13	#@in 151
	addu	$f17, $f19, $9
	FPMIN	$9, $15, $f4
	.loc	7 59 5	#@in 151
	STORE	$f17, $8, 0
	FPMAX	$8, $9, $zero
	FPMIN	$9, $14, $f4
	.loc	7 60 5	#@in 151
	STORE	$f17, $8, 1
	FPMAX	$8, $9, $zero
	.loc	7 61 5	#@in 151
	STORE	$f17, $8, 2
	.loc	2 15 59
	ATOMIC_INC	$f12, $zero
	lw	$f17, 4($sp)
	.loc	2 15 40
	slt	$8, $f12, $f17
	beqz	$8, .trax_main.331
	sw	$f12, 0($sp)
.trax_main.329:
	lw	$f12, 0($sp)
	lw	$21, 168($sp)
	sw	$f17, 4($sp)
	sw	$f4, 8($sp)
	sw	$f19, 12($sp)
	sw	$26, 20($sp)
	sw	$12, 24($sp)
	sw	$13, 28($sp)
	sw	$f0, 32($sp)
	sw	$25, 44($sp)
	sw	$f9, 48($sp)
	sw	$7, 52($sp)
	j	.trax_main.3
	sw	$f16, 80($sp)
.trax_main.331:
	jr	$ra
	addiu	$sp, $sp, 944
.TRaX_INIT:
