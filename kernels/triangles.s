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
	.file	2 "kernels/triangles.c"
	.file	3 "runtime/ray.h"
	.file	4 "runtime/scene.h"
	.file	5 "runtime/vec3.h"
	.file	6 "runtime/triangle.h"
	.file	7 "runtime/shade.h"
	.file	8 "runtime/fmath.h"
	#@inline	1 GetCamera 2 12 37 0
	#@inline	2 lambert 2 21 41 0
	#@inline	3 scene_occluded 4 87 12 2
	#@inline	4 camera_load 2 12 25 0
	#@inline	5 v3_load 3 42 13 4
	#@inline	6 v3_load 3 43 14 4
	#@inline	7 v3_load 3 44 11 4
	#@inline	8 v3_load 3 45 11 4
	#@inline	9 tri_intersect_shadow 4 56 13 3
	#@inline	10 tri_test 6 255 12 9
	#@inline	11 tri_watertight 6 243 12 10
	#@inline	12 ray_frame_make 4 54 26 3
	#@inline	13 spawn_origin 4 83 42 2
	#@inline	14 offset_coord 7 85 71 13
	#@inline	15 next_float_up 7 60 25 14
	#@inline	16 scene_closest 2 17 24 0
	#@inline	17 scene_closest_with 4 40 86 16
	#@inline	18 no_hit 4 29 20 17
	#@inline	19 camera_ray 2 16 24 0
	#@inline	20 camera_dir 3 63 26 19
	#@inline	21 v3_scale 3 55 34 20
	#@inline	22 v3_add 3 55 19 20
	#@inline	23 v3_scale 3 55 54 20
	#@inline	24 v3_add 3 55 12 20
	#@inline	25 v3_normalize 3 63 13 19
	#@inline	26 v3_dot 5 42 87 25
	#@inline	27 v3_scale 5 42 64 25
	#@inline	28 ray_frame_make 4 33 30 17
	#@inline	29 v3_get 6 98 16 28
	#@inline	30 v3_get 6 104 21 28
	#@inline	31 v3_get 6 105 21 28
	#@inline	32 v3_get 6 107 12 28
	#@inline	33 v3_get 6 108 12 28
	#@inline	34 v3_get 6 109 12 28
	#@inline	35 trax_div 6 104 12 28
	#@inline	36 trax_div 6 105 12 28
	#@inline	37 tri_closest_with 4 34 9 17
	#@inline	38 tri_test 6 264 19 37
	#@inline	39 tri_watertight 6 243 12 38
	#@inline	40 tri_edge 6 201 15 39
	#@inline	41 tri_product_error 6 145 13 40
	#@inline	42 tri_product_error 6 145 39 40
	#@inline	43 tri_edge 6 202 15 39
	#@inline	44 tri_product_error 6 145 13 43
	#@inline	45 tri_product_error 6 145 39 43
	#@inline	46 tri_edge 6 203 15 39
	#@inline	47 tri_product_error 6 145 13 46
	#@inline	48 tri_product_error 6 145 39 46
	#@inline	49 background 2 18 25 0
	#@inline	50 v3_load 7 32 53 49
	#@inline	51 tri_normal 2 20 42 0
	#@inline	52 tri_load 6 75 25 51
	#@inline	53 v3_load 6 64 12 52
	#@inline	54 v3_load 6 65 12 52
	#@inline	55 v3_load 6 66 12 52
	#@inline	56 v3_sub 6 76 34 51
	#@inline	57 v3_sub 6 76 54 51
	#@inline	58 v3_cross 6 76 25 51
	#@inline	59 v3_normalize 6 76 12 51
	#@inline	60 v3_dot 5 42 87 59
	#@inline	61 v3_scale 5 42 64 59
	#@inline	62 face_forward 2 20 29 0
	#@inline	63 v3_dot 7 35 81 62
	#@inline	64 ray_frame_make 7 75 26 13
	#@inline	65 v3_neg 7 35 105 62
	#@inline	66 v3_get 6 98 16 64
	#@inline	67 v3_get 6 104 21 64
	#@inline	68 v3_get 6 105 21 64
	#@inline	69 v3_get 6 107 12 64
	#@inline	70 v3_get 6 108 12 64
	#@inline	71 v3_get 6 109 12 64
	#@inline	72 trax_div 6 104 12 64
	#@inline	73 trax_div 6 105 12 64
	#@inline	74 tri_hit_again 7 76 24 13
	#@inline	75 tri_test 6 282 12 74
	#@inline	76 tri_watertight 6 243 12 75
	#@inline	77 tri_edge 6 201 15 76
	#@inline	78 tri_product_error 6 145 13 77
	#@inline	79 tri_product_error 6 145 39 77
	#@inline	80 tri_edge 6 202 15 76
	#@inline	81 tri_product_error 6 145 13 80
	#@inline	82 tri_product_error 6 145 39 80
	#@inline	83 tri_edge 6 203 15 76
	#@inline	84 tri_product_error 6 145 13 83
	#@inline	85 tri_product_error 6 145 39 83
	#@inline	86 v3_scale 7 78 22 13
	#@inline	87 v3_scale 7 78 49 13
	#@inline	88 v3_scale 7 78 76 13
	#@inline	89 offset_coord 7 85 15 13
	#@inline	90 next_float_up 7 60 25 89
	#@inline	91 next_float_down 7 60 58 89
	#@inline	92 next_float_up 7 54 56 91
	#@inline	93 offset_coord 7 85 43 13
	#@inline	94 next_float_up 7 60 25 93
	#@inline	95 next_float_down 7 60 58 93
	#@inline	96 next_float_up 7 54 56 95
	#@inline	97 next_float_down 7 60 58 14
	#@inline	98 next_float_up 7 54 56 97
	#@inline	99 light_position 4 83 65 2
	#@inline	100 v3_load 7 30 57 99
	#@inline	101 shadow_ray_to 4 83 28 2
	#@inline	102 v3_sub 4 71 22 101
	#@inline	103 v3_length 4 72 14 101
	#@inline	104 v3_dot 5 44 65 103
	#@inline	105 trax_sqrt 5 44 55 103
	#@inline	106 v3_scale 4 74 15 101
	#@inline	107 v3_dot 4 84 17 2
	#@inline	108 v3_get 6 98 16 12
	#@inline	109 v3_get 6 104 21 12
	#@inline	110 v3_get 6 105 21 12
	#@inline	111 v3_get 6 107 12 12
	#@inline	112 v3_get 6 108 12 12
	#@inline	113 v3_get 6 109 12 12
	#@inline	114 trax_div 6 104 12 12
	#@inline	115 trax_div 6 105 12 12
	#@inline	116 v3_cross 6 191 25 11
	#@inline	117 v3_dot 6 192 13 11
	#@inline	118 tri_edge 6 201 15 11
	#@inline	119 tri_product_error 6 145 13 118
	#@inline	120 tri_product_error 6 145 39 118
	#@inline	121 tri_edge 6 202 15 11
	#@inline	122 tri_edge 6 203 15 11
	#@inline	123 tri_product_error 6 145 13 121
	#@inline	124 tri_product_error 6 145 39 121
	#@inline	125 tri_product_error 6 145 13 122
	#@inline	126 tri_product_error 6 145 39 122
	#@inline	127 tri_material 2 22 38 0
	#@inline	128 material_kd 2 22 26 0
	#@inline	129 v3_load 7 28 60 128
	#@inline	130 v3_scale 2 22 17 0
	#@inline	131 write_pixel 2 24 9 0
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -888
	.loc	1 91 44	#@in 1
	LOAD	$9, $zero, 10
	.loc	3 10 17	#@in 3
	LOADIMM	$8, 1
	LOADIMM	$f0, 1065353216
	LOADIMM	$f9, 3
	sw	$f9, 8($sp)
	.loc	5 53 57	#@in 5
	LOAD	$19, $9, 0
	sw	$19, 48($sp)
	.loc	5 53 73	#@in 5
	LOAD	$10, $9, 1
	.loc	5 53 89	#@in 5
	LOAD	$13, $9, 2
	.loc	5 53 57	#@in 6
	LOAD	$24, $9, 12
	sw	$24, 100($sp)
	.loc	5 53 73	#@in 6
	LOAD	$f14, $9, 13
	sw	$f14, 80($sp)
	.loc	5 53 89	#@in 6
	LOAD	$f2, $9, 14
	sw	$f2, 68($sp)
	.loc	5 53 57	#@in 7
	LOAD	$11, $9, 15
	sw	$11, 104($sp)
	.loc	5 53 73	#@in 7
	LOAD	$f15, $9, 16
	sw	$f15, 84($sp)
	.loc	5 53 89	#@in 7
	LOAD	$f7, $9, 17
	sw	$f7, 72($sp)
	.loc	5 53 57	#@in 8
	LOAD	$f9, $9, 18
	sw	$f9, 88($sp)
	.loc	5 53 73	#@in 8
	LOAD	$22, $9, 19
	sw	$22, 76($sp)
	.loc	5 53 89	#@in 8
	LOAD	$f6, $9, 20
	sw	$f6, 64($sp)
	.loc	2 14 20
	ATOMIC_INC	$6, $zero
	LOAD	$23, $zero, 1
	LOAD	$9, $zero, 4
	LOAD	$11, $zero, 2
	sw	$11, 108($sp)
	LOAD	$26, $zero, 5
	sw	$26, 92($sp)
	LOAD	$f13, $zero, 29
	sw	$f13, 44($sp)
	LOAD	$27, $zero, 28
	sw	$27, 40($sp)
	LOAD	$f13, $zero, 11
	sw	$f13, 52($sp)
	LOAD	$f18, $zero, 12
	LOAD	$1, $zero, 9
	sw	$1, 20($sp)
	LOAD	$3, $zero, 7
	sw	$3, 4($sp)
	.loc	2 14 40
	mul	$14, $23, $9
	sw	$14, 0($sp)
	sw	$23, 112($sp)
	LOADIMM	$4, 1045220557
	sw	$4, 12($sp)
	LOADIMM	$5, 1061997773
	sw	$5, 16($sp)
	LOADIMM	$f1, 25
	sw	$f1, 24($sp)
	LOADIMM	$f5, 0
	sw	$f5, 28($sp)
	.loc	3 10 17	#@in 3
	LOADIMM	$f3, 2139095040
	.loc	6 227 102	#@in 11
	LOADIMM	$f4, 2147483647
	LOADIMM	$f13, 1077936128
	sw	$f13, 32($sp)
	LOADIMM	$f12, 876609538
	LOADIMM	$f10, 1073741824
	LOADIMM	$f11, 882900995
	LOADIMM	$9, 872415233
	sw	$9, 36($sp)
	LOADIMM	$f16, 1166018560
	.loc	6 97 12	#@in 12
	LOADIMM	$f17, 2
	LOADIMM	$f31, 528482304
	LOADIMM	$16, 864026625
	LOADIMM	$17, 1602224128
	.loc	2 14 40
	slt	$f6, $6, $14
	.loc	7 47 13	#@in 15
	LOADIMM	$18, 226492416
	.loc	3 27 13	#@in 18
	negu	$f9, $8
	sw	$f9, 56($sp)
	.loc	7 45 13	#@in 15
	LOADIMM	$20, 16777216
	LOADIMM	$21, 887095302
	LOADIMM	$14, 11
	sw	$14, 60($sp)
	LOADIMM	$7, 1056964608
	.loc	2 14 40
	beqz	$f6, .trax_main.282
	sw	$7, 96($sp)
.trax_main.1:
	lw	$23, 112($sp)
.trax_main.3:
	.loc	2 15 17
	div	$zero, $6, $23
	sw	$23, 112($sp)
	mfhi	$f14
	.loc	3 53 17	#@in 20
	cvt_s_w	$f14, $f14
	.loc	2 15 33
	mflo	$f7
	lw	$7, 96($sp)
	add_s	$f15, $f14, $7
	.loc	3 54 17	#@in 20
	cvt_s_w	$f7, $f7
	mul_s	$f15, $f15, $f10
	add_s	$f8, $f7, $7
	lw	$9, 108($sp)
	mul_s	$f19, $f15, $9
	mul_s	$f8, $f8, $f10
	sub_s	$4, $f19, $f0
	lw	$26, 92($sp)
	.loc	3 54 16	#@in 20
	mul_s	$f9, $f8, $26
	lw	$9, 104($sp)
	.loc	5 25 72	#@in 21
	mul_s	$f19, $9, $4
	sub_s	$5, $f9, $f0
	lw	$f15, 84($sp)
	.loc	5 25 81	#@in 21
	mul_s	$f7, $f15, $4
	lw	$24, 100($sp)
	.loc	5 22 76	#@in 22
	add_s	$f14, $24, $f19
	lw	$f9, 88($sp)
	.loc	5 25 72	#@in 23
	mul_s	$f13, $f9, $5
	lw	$f19, 80($sp)
	.loc	5 22 87	#@in 22
	add_s	$f6, $f19, $f7
	lw	$22, 76($sp)
	.loc	5 25 81	#@in 23
	mul_s	$f8, $22, $5
	lw	$f7, 72($sp)
	.loc	5 25 90	#@in 21
	mul_s	$f5, $f7, $4
	.loc	5 22 76	#@in 24
	add_s	$3, $f14, $f13
	.loc	5 22 87	#@in 24
	add_s	$4, $f6, $f8
	lw	$f2, 68($sp)
	.loc	5 22 98	#@in 22
	add_s	$f1, $f2, $f5
	lw	$f6, 64($sp)
	.loc	5 25 90	#@in 23
	mul_s	$f5, $f6, $5
	.loc	5 27 67	#@in 26
	mul_s	$f13, $3, $3
	.loc	5 27 79	#@in 26
	mul_s	$f14, $4, $4
	.loc	5 22 98	#@in 24
	add_s	$f24, $f1, $f5
	.loc	5 27 67	#@in 26
	add_s	$f5, $f13, $f14
	.loc	5 27 91	#@in 26
	mul_s	$f6, $f24, $f24
	.loc	5 27 67	#@in 26
	add_s	$f5, $f5, $f6
	FPINVSQRT	$f26, $f5
	.loc	5 25 72	#@in 27
	mul_s	$f20, $3, $f26
	.loc	5 25 81	#@in 27
	mul_s	$f21, $4, $f26
	.loc	6 94 16	#@in 28
	and_m	$f23, $f20, $f4
	.loc	6 94 37	#@in 28
	and_m	$f22, $f21, $f4
	.loc	6 95 12	#@in 28
	c_ole_s	$f22, $f23
	bc1f	.trax_main.8
	.loc	5 25 90	#@in 27
	mul_s	$f13, $f24, $f26
.trax_main.5:
	.loc	6 94 58	#@in 28
	and_m	$f13, $f13, $f4
	.loc	6 95 12	#@in 28
	c_ole_s	$f13, $f23
	bc1t	.trax_main.9
	lw	$9, 28($sp)
.trax_main.8:
	mul_s	$f13, $f24, $f26
	and_m	$f13, $f13, $f4
	c_ole_s	$f13, $f22
	move	$9, $f17
	movt	$9, $8, $fcc0
.trax_main.9:
	.loc	6 96 12	#@in 28
	beq	$9, $f17, .trax_main.12
	lw	$15, 28($sp)
.trax_main.11:
	addiu	$15, $9, 1
.trax_main.12:
	.loc	6 97 12	#@in 28
	beq	$15, $f17, .trax_main.15
	lw	$11, 28($sp)
.trax_main.14:
	addiu	$11, $15, 1
.trax_main.15:
	.loc	6 89 59	#@in 29
	beqz	$9, .trax_main.20
	move	$26, $f20
.trax_main.17:
	.loc	6 89 75	#@in 29
	beq	$9, $8, .trax_main.20
	move	$26, $f21
.trax_main.19:
	mul_s	$26, $f24, $f26
.trax_main.20:
	c_olt_s	$26, $zero
	move	$12, $15
	movt	$12, $11, $fcc0
	.loc	6 89 59	#@in 30
	beqz	$12, .trax_main.25
	move	$27, $f20
.trax_main.22:
	.loc	6 89 75	#@in 30
	beq	$12, $8, .trax_main.25
	move	$27, $f21
.trax_main.24:
	mul_s	$27, $f24, $f26
.trax_main.25:
	c_olt_s	$26, $zero
	movt	$11, $15, $fcc0
	.loc	6 89 59	#@in 31
	beqz	$11, .trax_main.30
	move	$1, $f20
.trax_main.27:
	.loc	6 89 75	#@in 31
	beq	$11, $8, .trax_main.30
	move	$1, $f21
.trax_main.29:
	mul_s	$1, $f24, $f26
.trax_main.30:
	.loc	6 89 59	#@in 32
	beqz	$12, .trax_main.33
	lw	$15, 48($sp)
.trax_main.32:
	xori	$14, $12, 1
	move	$15, $13
	movz	$15, $10, $14
.trax_main.33:
	.loc	6 89 59	#@in 33
	beqz	$11, .trax_main.36
	lw	$24, 48($sp)
.trax_main.35:
	xori	$14, $11, 1
	move	$24, $13
	movz	$24, $10, $14
.trax_main.36:
	.loc	6 89 59	#@in 34
	beqz	$9, .trax_main.39
	lw	$19, 48($sp)
.trax_main.38:
	xori	$14, $9, 1
	move	$19, $13
	movz	$19, $10, $14
.trax_main.39:
	.loc	8 48 12	#@in 35
	div_s	$f25, $27, $26
	.loc	8 48 12	#@in 36
	div_s	$f28, $1, $26
	FPINV	$f29, $26
	lw	$14, 60($sp)
	lw	$f13, 44($sp)
	mul	$25, $f13, $14
	lw	$27, 40($sp)
	addu	$25, $27, $25
	.loc	6 262 25	#@in 37
	blez	$f13, .trax_main.41
	addiu	$fp, $25, -11
.trax_main.40:
	lw	$26, 40($sp)
	lw	$f27, 56($sp)
	j	.trax_main.42
	move	$f30, $f3
.trax_main.41:
	lw	$7, 52($sp)
	lw	$f27, 56($sp)
	j	.trax_main.84
	move	$f30, $f3
.trax_main.42:
	.loc	6 184 46	#@in 39
	addu	$3, $26, $9
	.loc	6 186 57	#@in 39
	LOAD	$14, $3, 3
	.loc	6 187 57	#@in 39
	LOAD	$27, $3, 6
	.loc	6 184 14	#@in 39
	addu	$4, $26, $12
	.loc	6 184 30	#@in 39
	addu	$f7, $26, $11
	.loc	6 186 17	#@in 39
	LOAD	$2, $4, 3
	.loc	6 186 37	#@in 39
	LOAD	$f2, $f7, 3
	.loc	6 187 17	#@in 39
	LOAD	$5, $4, 6
	.loc	6 187 37	#@in 39
	LOAD	$f5, $f7, 6
	.loc	6 197 52	#@in 39
	sub_s	$27, $27, $19
	.loc	6 196 52	#@in 39
	sub_s	$1, $14, $19
	.loc	6 197 16	#@in 39
	sub_s	$5, $5, $15
	.loc	6 200 21	#@in 39
	mul_s	$f1, $f25, $27
	.loc	6 196 34	#@in 39
	sub_s	$f2, $f2, $24
	.loc	6 199 43	#@in 39
	mul_s	$f6, $f28, $1
	.loc	6 197 34	#@in 39
	sub_s	$f8, $f5, $24
	.loc	6 200 43	#@in 39
	mul_s	$f9, $f28, $27
	.loc	6 196 16	#@in 39
	sub_s	$2, $2, $15
	.loc	6 199 21	#@in 39
	mul_s	$7, $f25, $1
	.loc	6 200 16	#@in 39
	sub_s	$f5, $5, $f1
	.loc	6 199 38	#@in 39
	sub_s	$5, $f2, $f6
	.loc	6 200 38	#@in 39
	sub_s	$f6, $f8, $f9
	.loc	6 199 16	#@in 39
	sub_s	$f1, $2, $7
	.loc	6 185 17	#@in 39
	LOAD	$f2, $4, 0
	.loc	6 185 37	#@in 39
	LOAD	$f19, $f7, 0
	.loc	6 185 57	#@in 39
	LOAD	$4, $3, 0
	.loc	6 143 15	#@in 40
	mul_s	$f9, $f5, $5
	.loc	6 143 23	#@in 40
	mul_s	$f7, $f6, $f1
	.loc	6 143 15	#@in 40
	sub_s	$3, $f9, $f7
	.loc	6 144 23	#@in 40
	c_eq_s	$3, $zero
	bc1f	.trax_main.45
	nop
.trax_main.44:
	mul_s	$f8, $f16, $f5
	mul_s	$f15, $f16, $5
	mul_s	$14, $f16, $f6
	mul_s	$2, $f16, $f1
	.loc	6 134 22	#@in 41
	sub_s	$f13, $f8, $f5
	.loc	6 134 42	#@in 41
	sub_s	$25, $f15, $5
	.loc	6 134 22	#@in 42
	sub_s	$3, $14, $f6
	.loc	6 134 42	#@in 42
	sub_s	$7, $2, $f1
	.loc	6 134 16	#@in 41
	sub_s	$f14, $f8, $f13
	.loc	6 134 36	#@in 41
	sub_s	$23, $f15, $25
	.loc	6 134 16	#@in 42
	sub_s	$3, $14, $3
	.loc	6 134 36	#@in 42
	sub_s	$14, $2, $7
	.loc	6 135 16	#@in 41
	sub_s	$f15, $f5, $f14
	.loc	6 136 29	#@in 41
	mul_s	$f13, $f14, $23
	.loc	6 135 16	#@in 42
	sub_s	$22, $f6, $3
	.loc	6 136 29	#@in 42
	mul_s	$7, $3, $14
	.loc	6 135 29	#@in 41
	sub_s	$2, $5, $23
	.loc	6 136 25	#@in 41
	sub_s	$f8, $f9, $f13
	.loc	6 136 40	#@in 41
	mul_s	$f13, $f15, $23
	.loc	6 135 29	#@in 42
	sub_s	$f9, $f1, $14
	.loc	6 136 25	#@in 42
	sub_s	$7, $f7, $7
	.loc	6 136 40	#@in 42
	mul_s	$f7, $22, $14
	.loc	6 136 24	#@in 41
	sub_s	$14, $f8, $f13
	.loc	6 136 51	#@in 41
	mul_s	$f13, $f14, $2
	.loc	6 136 24	#@in 42
	sub_s	$7, $7, $f7
	.loc	6 136 51	#@in 42
	mul_s	$f7, $3, $f9
	.loc	6 136 12	#@in 41
	mul_s	$f14, $f15, $2
	.loc	6 136 23	#@in 41
	sub_s	$f15, $14, $f13
	.loc	6 136 12	#@in 42
	mul_s	$f8, $22, $f9
	.loc	6 136 23	#@in 42
	sub_s	$f7, $7, $f7
	.loc	6 136 12	#@in 41
	sub_s	$7, $f14, $f15
	.loc	6 136 12	#@in 42
	sub_s	$f7, $f8, $f7
	.loc	6 145 13	#@in 40
	sub_s	$3, $7, $f7
.trax_main.45:
	.loc	6 195 52	#@in 39
	sub_s	$4, $4, $19
	.loc	6 195 16	#@in 39
	sub_s	$7, $f2, $15
	.loc	6 198 21	#@in 39
	mul_s	$f2, $f25, $4
	.loc	6 195 34	#@in 39
	sub_s	$f8, $f19, $24
	.loc	6 198 43	#@in 39
	mul_s	$f9, $f28, $4
	.loc	6 198 16	#@in 39
	sub_s	$f7, $7, $f2
	.loc	6 198 38	#@in 39
	sub_s	$f19, $f8, $f9
	.loc	6 143 15	#@in 43
	mul_s	$f14, $f7, $f6
	.loc	6 143 23	#@in 43
	mul_s	$f9, $f19, $f5
	.loc	6 143 15	#@in 43
	sub_s	$f2, $f14, $f9
	.loc	6 144 23	#@in 43
	c_eq_s	$f2, $zero
	bc1f	.trax_main.48
	nop
.trax_main.47:
	mul_s	$f2, $f16, $f7
	mul_s	$f8, $f16, $f6
	mul_s	$14, $f16, $f19
	mul_s	$2, $f16, $f5
	.loc	6 134 22	#@in 44
	sub_s	$f13, $f2, $f7
	sub_s	$f15, $f8, $f6
	.loc	6 134 22	#@in 45
	sub_s	$7, $14, $f19
	sub_s	$25, $2, $f5
	.loc	6 134 16	#@in 44
	sub_s	$f2, $f2, $f13
	sub_s	$f8, $f8, $f15
	.loc	6 134 16	#@in 45
	sub_s	$f15, $14, $7
	sub_s	$23, $2, $25
	.loc	6 135 16	#@in 44
	sub_s	$22, $f7, $f2
	.loc	6 136 29	#@in 44
	mul_s	$f13, $f2, $f8
	.loc	6 135 16	#@in 45
	sub_s	$2, $f19, $f15
	.loc	6 136 29	#@in 45
	mul_s	$7, $f15, $23
	sub_s	$14, $f6, $f8
	.loc	6 136 25	#@in 44
	sub_s	$f14, $f14, $f13
	.loc	6 136 40	#@in 44
	mul_s	$f13, $22, $f8
	sub_s	$f5, $f5, $23
	.loc	6 136 25	#@in 45
	sub_s	$7, $f9, $7
	.loc	6 136 40	#@in 45
	mul_s	$f6, $2, $23
	.loc	6 136 24	#@in 44
	sub_s	$f14, $f14, $f13
	.loc	6 136 51	#@in 44
	mul_s	$f13, $f2, $14
	.loc	6 136 24	#@in 45
	sub_s	$7, $7, $f6
	.loc	6 136 51	#@in 45
	mul_s	$f2, $f15, $f5
	.loc	6 136 12	#@in 44
	mul_s	$f15, $22, $14
	.loc	6 136 23	#@in 44
	sub_s	$14, $f14, $f13
	.loc	6 136 12	#@in 45
	mul_s	$f5, $2, $f5
	.loc	6 136 23	#@in 45
	sub_s	$f2, $7, $f2
	.loc	6 136 12	#@in 44
	sub_s	$7, $f15, $14
	.loc	6 136 12	#@in 45
	sub_s	$f2, $f5, $f2
	.loc	6 145 13	#@in 43
	sub_s	$f2, $7, $f2
.trax_main.48:
	.loc	6 143 15	#@in 46
	mul_s	$f9, $f1, $f19
	.loc	6 143 23	#@in 46
	mul_s	$f6, $5, $f7
	.loc	6 143 15	#@in 46
	sub_s	$f5, $f9, $f6
	.loc	6 144 23	#@in 46
	c_eq_s	$f5, $zero
	bc1f	.trax_main.51.d
	.loc	6 204 14	#@in 39
	c_olt_s	$3, $zero
.trax_main.50:
	mul_s	$f5, $f16, $f1
	mul_s	$f8, $f16, $f19
	mul_s	$14, $f16, $5
	mul_s	$2, $f16, $f7
	sub_s	$f13, $f5, $f1
	sub_s	$f14, $f8, $f19
	sub_s	$7, $14, $5
	sub_s	$25, $2, $f7
	sub_s	$f5, $f5, $f13
	sub_s	$f8, $f8, $f14
	sub_s	$f14, $14, $7
	sub_s	$14, $2, $25
	sub_s	$f15, $f1, $f5
	.loc	6 136 29	#@in 47
	mul_s	$f13, $f5, $f8
	sub_s	$2, $5, $f14
	.loc	6 136 29	#@in 48
	mul_s	$f1, $f14, $14
	sub_s	$f19, $f19, $f8
	.loc	6 136 25	#@in 47
	sub_s	$7, $f9, $f13
	.loc	6 136 40	#@in 47
	mul_s	$f13, $f15, $f8
	sub_s	$5, $f7, $14
	.loc	6 136 25	#@in 48
	sub_s	$f1, $f6, $f1
	.loc	6 136 40	#@in 48
	mul_s	$f6, $2, $14
	.loc	6 136 24	#@in 47
	sub_s	$14, $7, $f13
	.loc	6 136 51	#@in 47
	mul_s	$f13, $f5, $f19
	.loc	6 136 24	#@in 48
	sub_s	$7, $f1, $f6
	.loc	6 136 51	#@in 48
	mul_s	$f1, $f14, $5
	.loc	6 136 12	#@in 47
	mul_s	$f14, $f15, $f19
	.loc	6 136 23	#@in 47
	sub_s	$f15, $14, $f13
	.loc	6 136 12	#@in 48
	mul_s	$5, $2, $5
	.loc	6 136 23	#@in 48
	sub_s	$7, $7, $f1
	.loc	6 136 12	#@in 47
	sub_s	$f1, $f14, $f15
	.loc	6 136 12	#@in 48
	sub_s	$7, $5, $7
	.loc	6 145 13	#@in 46
	sub_s	$f5, $f1, $7
.trax_main.51:
	.loc	6 204 14	#@in 39
	c_olt_s	$3, $zero
.trax_main.51.d:
	bc1t	.trax_main.58.d
	.loc	6 204 52	#@in 39
	c_olt_s	$zero, $3
.trax_main.53:
	.loc	6 204 26	#@in 39
	c_olt_s	$f2, $zero
	bc1t	.trax_main.58.d
	.loc	6 204 52	#@in 39
	c_olt_s	$zero, $3
.trax_main.55:
	.loc	6 204 38	#@in 39
	c_olt_s	$f5, $zero
	bc1f	.trax_main.65.d
	.loc	6 206 17	#@in 39
	add_s	$f13, $3, $f2
.trax_main.58:
	.loc	6 204 52	#@in 39
	c_olt_s	$zero, $3
.trax_main.58.d:
	bc1f	.trax_main.60
	move	$14, $f3
.trax_main.59:
	lw	$25, 28($sp)
	lw	$27, 28($sp)
	j	.trax_main.78
	lw	$1, 28($sp)
.trax_main.60:
	.loc	6 204 64	#@in 39
	c_olt_s	$zero, $f2
	bc1f	.trax_main.62
	move	$14, $f3
.trax_main.61:
	lw	$25, 28($sp)
	lw	$27, 28($sp)
	j	.trax_main.78
	lw	$1, 28($sp)
.trax_main.62:
	.loc	6 204 76	#@in 39
	c_olt_s	$zero, $f5
	bc1f	.trax_main.65
	move	$14, $f3
.trax_main.63:
	lw	$25, 28($sp)
	lw	$27, 28($sp)
	j	.trax_main.78
	lw	$1, 28($sp)
.trax_main.65:
	.loc	6 206 17	#@in 39
	add_s	$f13, $3, $f2
.trax_main.65.d:
	add_s	$5, $f13, $f5
	.loc	6 207 11	#@in 39
	and_m	$f14, $5, $f4
	.loc	6 207 24	#@in 39
	c_olt_s	$zero, $f14
	bc1t	.trax_main.67.d
	mul_s	$f19, $f29, $4
.trax_main.66:
	move	$14, $f3
	lw	$25, 28($sp)
	lw	$27, 28($sp)
	j	.trax_main.78
	lw	$1, 28($sp)
.trax_main.67:
	mul_s	$f19, $f29, $4
.trax_main.67.d:
	mul_s	$14, $f29, $1
	mul_s	$f15, $3, $f19
	mul_s	$f19, $f2, $14
	mul_s	$14, $f29, $27
	add_s	$f15, $f15, $f19
	mul_s	$f19, $f5, $14
	.loc	6 211 16	#@in 39
	c_olt_s	$5, $zero
	bc1f	.trax_main.70
	add_s	$f14, $f15, $f19
.trax_main.68:
	.loc	6 211 29	#@in 39
	neg_s	$f14, $f14
.trax_main.70:
	.loc	6 212 16	#@in 39
	c_olt_s	$5, $zero
	bc1f	.trax_main.73
	move	$14, $5
.trax_main.72:
	.loc	6 212 29	#@in 39
	neg_s	$14, $5
.trax_main.73:
	mul_s	$25, $zero, $14
	.loc	6 213 16	#@in 39
	c_olt_s	$25, $f14
	bc1t	.trax_main.75.d
	.loc	6 213 35	#@in 39
	mul_s	$14, $f30, $14
.trax_main.74:
	move	$14, $f3
	lw	$25, 28($sp)
	lw	$27, 28($sp)
	.loc	6 213 16	#@in 39
	j	.trax_main.78
	lw	$1, 28($sp)
.trax_main.75:
	.loc	6 213 35	#@in 39
	mul_s	$14, $f30, $14
.trax_main.75.d:
	c_ole_s	$f14, $14
	bc1t	.trax_main.77.d
	FPINV	$f14, $5
.trax_main.76:
	move	$14, $f3
	lw	$25, 28($sp)
	lw	$27, 28($sp)
	j	.trax_main.78
	lw	$1, 28($sp)
.trax_main.77:
	FPINV	$f14, $5
.trax_main.77.d:
	mul_s	$14, $f29, $4
	mul_s	$25, $f29, $1
	mul_s	$14, $3, $14
	mul_s	$25, $f2, $25
	mul_s	$27, $f29, $27
	add_s	$14, $14, $25
	mul_s	$25, $f5, $27
	add_s	$14, $14, $25
	.loc	6 216 15	#@in 39
	mul_s	$14, $14, $f14
	.loc	6 232 12	#@in 39
	mul_s	$25, $3, $f14
	.loc	6 233 12	#@in 39
	mul_s	$27, $f2, $f14
	.loc	6 234 12	#@in 39
	mul_s	$1, $f5, $f14
.trax_main.78:
	.loc	6 265 17	#@in 37
	c_olt_s	$14, $f30
	bc1f	.trax_main.81
	nop
.trax_main.80:
	move	$f27, $26
	move	$f30, $14
.trax_main.81:
	.loc	6 262 25	#@in 37
	bne	$26, $fp, .trax_main.42
	addiu	$26, $26, 11
.trax_main.83:
	lw	$7, 52($sp)
.trax_main.84:
	.loc	5 53 57	#@in 50
	LOAD	$12, $7, 0
	.loc	5 53 73	#@in 50
	LOAD	$11, $7, 1
	.loc	2 19 22
	bgez	$f27, .trax_main.86
	.loc	5 53 89	#@in 50
	LOAD	$9, $7, 2
.trax_main.85:
	lw	$14, 36($sp)
	lw	$1, 20($sp)
	lw	$4, 12($sp)
	lw	$5, 16($sp)
	lw	$f1, 24($sp)
	lw	$f5, 28($sp)
	.loc	2 19 22
	j	.trax_main.279
	lw	$f6, 32($sp)
.trax_main.86:
	.loc	5 53 57	#@in 53
	LOAD	$11, $f27, 0
	.loc	5 53 73	#@in 53
	LOAD	$19, $f27, 1
	.loc	5 53 89	#@in 53
	LOAD	$f28, $f27, 2
	.loc	5 53 57	#@in 54
	LOAD	$24, $f27, 3
	.loc	5 53 73	#@in 54
	LOAD	$9, $f27, 4
	.loc	5 53 89	#@in 54
	LOAD	$f29, $f27, 5
	.loc	5 53 57	#@in 55
	LOAD	$15, $f27, 6
	.loc	5 53 73	#@in 55
	LOAD	$12, $f27, 7
	.loc	5 53 89	#@in 55
	LOAD	$f25, $f27, 8
	.loc	5 23 87	#@in 56
	sub_s	$26, $9, $19
	.loc	5 23 98	#@in 56
	sub_s	$27, $f29, $f28
	.loc	5 23 87	#@in 57
	sub_s	$14, $12, $19
	.loc	5 23 98	#@in 57
	sub_s	$1, $f25, $f28
	.loc	5 23 76	#@in 57
	sub_s	$2, $15, $11
	.loc	5 23 76	#@in 56
	sub_s	$3, $24, $11
	.loc	5 31 15	#@in 58
	mul_s	$25, $26, $1
	.loc	5 31 27	#@in 58
	mul_s	$4, $27, $14
	.loc	5 31 38	#@in 58
	mul_s	$5, $27, $2
	.loc	5 31 50	#@in 58
	mul_s	$1, $3, $1
	.loc	5 31 15	#@in 58
	sub_s	$27, $25, $4
	.loc	5 31 38	#@in 58
	sub_s	$1, $5, $1
	.loc	5 31 61	#@in 58
	mul_s	$14, $3, $14
	.loc	5 31 73	#@in 58
	mul_s	$26, $26, $2
	.loc	5 27 67	#@in 60
	mul_s	$25, $27, $27
	.loc	5 27 79	#@in 60
	mul_s	$2, $1, $1
	.loc	5 31 61	#@in 58
	sub_s	$14, $14, $26
	.loc	5 27 67	#@in 60
	add_s	$25, $25, $2
	.loc	5 27 91	#@in 60
	mul_s	$2, $14, $14
	mul_s	$26, $f24, $f26
	.loc	5 27 67	#@in 60
	add_s	$25, $25, $2
	FPINVSQRT	$2, $25
	.loc	5 25 72	#@in 61
	mul_s	$f24, $27, $2
	.loc	5 25 81	#@in 61
	mul_s	$f26, $1, $2
	.loc	5 27 67	#@in 63
	mul_s	$25, $f24, $f20
	.loc	5 27 79	#@in 63
	mul_s	$27, $f26, $f21
	.loc	5 25 90	#@in 61
	mul_s	$f30, $14, $2
	.loc	5 27 67	#@in 63
	add_s	$14, $25, $27
	.loc	5 27 91	#@in 63
	mul_s	$25, $f30, $26
	.loc	5 27 67	#@in 63
	add_s	$14, $14, $25
	.loc	7 35 81	#@in 62
	c_olt_s	$zero, $14
	bc1f	.trax_main.89.d
	.loc	6 95 12	#@in 64
	c_ole_s	$f22, $f23
.trax_main.88:
	.loc	5 26 61	#@in 65
	neg_s	$f24, $f24
	.loc	5 26 67	#@in 65
	neg_s	$f26, $f26
	.loc	5 26 73	#@in 65
	neg_s	$f30, $f30
.trax_main.89:
	.loc	6 95 12	#@in 64
	c_ole_s	$f22, $f23
.trax_main.89.d:
	bc1f	.trax_main.94
	and_m	$14, $26, $f4
.trax_main.91:
	c_ole_s	$14, $f23
	bc1t	.trax_main.95
	lw	$4, 28($sp)
.trax_main.94:
	and_m	$14, $26, $f4
	c_ole_s	$14, $f22
	move	$4, $f17
	movt	$4, $8, $fcc0
.trax_main.95:
	.loc	6 96 12	#@in 64
	beq	$4, $f17, .trax_main.98
	lw	$f1, 28($sp)
.trax_main.97:
	addiu	$f1, $4, 1
.trax_main.98:
	.loc	6 97 12	#@in 64
	beq	$f1, $f17, .trax_main.101
	lw	$27, 28($sp)
.trax_main.100:
	addiu	$27, $f1, 1
.trax_main.101:
	.loc	6 89 59	#@in 66
	beqz	$4, .trax_main.104
	move	$f22, $f20
.trax_main.103:
	xori	$25, $4, 1
	move	$f22, $26
	movz	$f22, $f21, $25
.trax_main.104:
	c_olt_s	$f22, $zero
	move	$1, $f1
	movt	$1, $27, $fcc0
	.loc	6 89 59	#@in 67
	beqz	$1, .trax_main.107
	move	$f19, $f20
.trax_main.106:
	xori	$3, $1, 1
	move	$f19, $26
	movz	$f19, $f21, $3
.trax_main.107:
	c_olt_s	$f22, $zero
	movt	$27, $f1, $fcc0
	.loc	6 89 59	#@in 68
	bnez	$27, .trax_main.109.d
	xori	$f1, $27, 1
.trax_main.108:
	j	.trax_main.110
	move	$26, $f20
.trax_main.109:
	xori	$f1, $27, 1
.trax_main.109.d:
	movz	$26, $f21, $f1
.trax_main.110:
	.loc	6 89 59	#@in 69
	beqz	$1, .trax_main.113
	lw	$f1, 48($sp)
.trax_main.112:
	xori	$f2, $1, 1
	move	$f1, $13
	movz	$f1, $10, $f2
.trax_main.113:
	.loc	6 89 59	#@in 70
	beqz	$27, .trax_main.116
	lw	$f2, 48($sp)
.trax_main.115:
	xori	$f5, $27, 1
	move	$f2, $13
	movz	$f2, $10, $f5
.trax_main.116:
	.loc	6 89 59	#@in 71
	beqz	$4, .trax_main.119
	lw	$3, 48($sp)
.trax_main.118:
	xori	$f5, $4, 1
	move	$3, $13
	movz	$3, $10, $f5
.trax_main.119:
	.loc	8 48 12	#@in 72
	div_s	$f21, $f19, $f22
	.loc	8 48 12	#@in 73
	div_s	$f20, $26, $f22
	.loc	6 184 46	#@in 76
	addu	$f23, $f27, $4
	.loc	6 186 57	#@in 76
	LOAD	$5, $f23, 3
	.loc	6 187 57	#@in 76
	LOAD	$f5, $f23, 6
	.loc	6 184 14	#@in 76
	addu	$f7, $f27, $1
	.loc	6 184 30	#@in 76
	addu	$f9, $f27, $27
	.loc	6 186 17	#@in 76
	LOAD	$4, $f7, 3
	.loc	6 186 37	#@in 76
	LOAD	$f6, $f9, 3
	.loc	6 187 17	#@in 76
	LOAD	$f13, $f7, 6
	.loc	6 187 37	#@in 76
	LOAD	$f8, $f9, 6
	.loc	6 197 52	#@in 76
	sub_s	$26, $f5, $3
	.loc	6 196 52	#@in 76
	sub_s	$27, $5, $3
	.loc	6 197 16	#@in 76
	sub_s	$f14, $f13, $f1
	.loc	6 196 34	#@in 76
	sub_s	$f6, $f6, $f2
	.loc	6 197 34	#@in 76
	sub_s	$f8, $f8, $f2
	.loc	6 200 21	#@in 76
	mul_s	$f15, $f21, $26
	.loc	6 199 43	#@in 76
	mul_s	$f19, $f20, $27
	.loc	6 200 43	#@in 76
	mul_s	$14, $f20, $26
	.loc	6 196 16	#@in 76
	sub_s	$1, $4, $f1
	.loc	6 199 21	#@in 76
	mul_s	$f13, $f21, $27
	.loc	6 200 16	#@in 76
	sub_s	$f5, $f14, $f15
	.loc	6 199 38	#@in 76
	sub_s	$4, $f6, $f19
	.loc	6 200 38	#@in 76
	sub_s	$f6, $f8, $14
	.loc	6 199 16	#@in 76
	sub_s	$5, $1, $f13
	.loc	6 185 17	#@in 76
	LOAD	$f19, $f7, 0
	.loc	6 185 37	#@in 76
	LOAD	$f7, $f9, 0
	.loc	6 143 15	#@in 77
	mul_s	$f14, $f5, $4
	.loc	6 143 23	#@in 77
	mul_s	$f9, $f6, $5
	.loc	6 143 15	#@in 77
	sub_s	$1, $f14, $f9
	.loc	6 144 23	#@in 77
	c_eq_s	$1, $zero
	bc1f	.trax_main.122
	.loc	6 185 57	#@in 76
	LOAD	$f23, $f23, 0
.trax_main.121:
	mul_s	$14, $f16, $f5
	mul_s	$1, $f16, $4
	mul_s	$2, $f16, $f6
	mul_s	$22, $f16, $5
	.loc	6 134 22	#@in 78
	sub_s	$25, $14, $f5
	.loc	6 134 42	#@in 78
	sub_s	$f8, $1, $4
	.loc	6 134 22	#@in 79
	sub_s	$f13, $2, $f6
	.loc	6 134 42	#@in 79
	sub_s	$23, $22, $5
	.loc	6 134 16	#@in 78
	sub_s	$f15, $14, $25
	.loc	6 134 36	#@in 78
	sub_s	$f8, $1, $f8
	.loc	6 134 16	#@in 79
	sub_s	$1, $2, $f13
	.loc	6 134 36	#@in 79
	sub_s	$23, $22, $23
	.loc	6 135 16	#@in 78
	sub_s	$2, $f5, $f15
	.loc	6 136 29	#@in 78
	mul_s	$25, $f15, $f8
	.loc	6 135 16	#@in 79
	sub_s	$22, $f6, $1
	.loc	6 136 29	#@in 79
	mul_s	$f13, $1, $23
	.loc	6 135 29	#@in 78
	sub_s	$14, $4, $f8
	.loc	6 136 25	#@in 78
	sub_s	$25, $f14, $25
	.loc	6 136 40	#@in 78
	mul_s	$f8, $2, $f8
	.loc	6 135 29	#@in 79
	sub_s	$f14, $5, $23
	.loc	6 136 25	#@in 79
	sub_s	$f13, $f9, $f13
	.loc	6 136 40	#@in 79
	mul_s	$f9, $22, $23
	.loc	6 136 24	#@in 78
	sub_s	$25, $25, $f8
	.loc	6 136 51	#@in 78
	mul_s	$f8, $f15, $14
	.loc	6 136 24	#@in 79
	sub_s	$f13, $f13, $f9
	.loc	6 136 51	#@in 79
	mul_s	$f15, $1, $f14
	.loc	6 136 12	#@in 78
	mul_s	$14, $2, $14
	.loc	6 136 23	#@in 78
	sub_s	$25, $25, $f8
	.loc	6 136 12	#@in 79
	mul_s	$f14, $22, $f14
	.loc	6 136 23	#@in 79
	sub_s	$1, $f13, $f15
	.loc	6 136 12	#@in 78
	sub_s	$f15, $14, $25
	.loc	6 136 12	#@in 79
	sub_s	$14, $f14, $1
	.loc	6 145 13	#@in 77
	sub_s	$1, $f15, $14
.trax_main.122:
	.loc	6 195 52	#@in 76
	sub_s	$3, $f23, $3
	.loc	6 195 16	#@in 76
	sub_s	$f13, $f19, $f1
	.loc	6 198 21	#@in 76
	mul_s	$f15, $f21, $3
	.loc	6 195 34	#@in 76
	sub_s	$f14, $f7, $f2
	.loc	6 198 43	#@in 76
	mul_s	$f19, $f20, $3
	.loc	6 198 16	#@in 76
	sub_s	$f2, $f13, $f15
	.loc	6 198 38	#@in 76
	sub_s	$f7, $f14, $f19
	.loc	6 143 15	#@in 80
	mul_s	$f14, $f2, $f6
	.loc	6 143 23	#@in 80
	mul_s	$f9, $f7, $f5
	.loc	6 143 15	#@in 80
	sub_s	$f1, $f14, $f9
	.loc	6 144 23	#@in 80
	c_eq_s	$f1, $zero
	bc1f	.trax_main.125
	nop
.trax_main.124:
	mul_s	$f19, $f16, $f2
	mul_s	$14, $f16, $f6
	mul_s	$2, $f16, $f7
	mul_s	$22, $f16, $f5
	.loc	6 134 22	#@in 81
	sub_s	$25, $f19, $f2
	sub_s	$f1, $14, $f6
	.loc	6 134 22	#@in 82
	sub_s	$f13, $2, $f7
	sub_s	$23, $22, $f5
	.loc	6 134 16	#@in 81
	sub_s	$f15, $f19, $25
	sub_s	$f8, $14, $f1
	.loc	6 134 16	#@in 82
	sub_s	$f1, $2, $f13
	sub_s	$22, $22, $23
	.loc	6 135 16	#@in 81
	sub_s	$2, $f2, $f15
	.loc	6 136 29	#@in 81
	mul_s	$25, $f15, $f8
	.loc	6 135 16	#@in 82
	sub_s	$f19, $f7, $f1
	.loc	6 136 29	#@in 82
	mul_s	$f13, $f1, $22
	sub_s	$14, $f6, $f8
	.loc	6 136 25	#@in 81
	sub_s	$25, $f14, $25
	.loc	6 136 40	#@in 81
	mul_s	$f6, $2, $f8
	sub_s	$f14, $f5, $22
	.loc	6 136 25	#@in 82
	sub_s	$f13, $f9, $f13
	.loc	6 136 40	#@in 82
	mul_s	$f8, $f19, $22
	.loc	6 136 24	#@in 81
	sub_s	$25, $25, $f6
	.loc	6 136 51	#@in 81
	mul_s	$f5, $f15, $14
	.loc	6 136 24	#@in 82
	sub_s	$f13, $f13, $f8
	.loc	6 136 51	#@in 82
	mul_s	$f15, $f1, $f14
	.loc	6 136 12	#@in 81
	mul_s	$14, $2, $14
	.loc	6 136 23	#@in 81
	sub_s	$25, $25, $f5
	.loc	6 136 12	#@in 82
	mul_s	$f14, $f19, $f14
	.loc	6 136 23	#@in 82
	sub_s	$f15, $f13, $f15
	.loc	6 136 12	#@in 81
	sub_s	$f13, $14, $25
	.loc	6 136 12	#@in 82
	sub_s	$f15, $f14, $f15
	.loc	6 145 13	#@in 80
	sub_s	$f1, $f13, $f15
.trax_main.125:
	.loc	6 143 15	#@in 83
	mul_s	$f9, $5, $f7
	.loc	6 143 23	#@in 83
	mul_s	$f6, $4, $f2
	.loc	6 143 15	#@in 83
	sub_s	$f5, $f9, $f6
	.loc	6 144 23	#@in 83
	c_eq_s	$f5, $zero
	bc1f	.trax_main.128.d
	.loc	6 204 14	#@in 76
	c_olt_s	$1, $zero
.trax_main.127:
	mul_s	$f19, $f16, $5
	mul_s	$14, $f16, $f7
	mul_s	$f5, $f16, $4
	mul_s	$f15, $f16, $f2
	sub_s	$25, $f19, $5
	sub_s	$2, $14, $f7
	sub_s	$f13, $f5, $4
	sub_s	$22, $f15, $f2
	sub_s	$f14, $f19, $25
	sub_s	$f8, $14, $2
	sub_s	$f5, $f5, $f13
	sub_s	$f19, $f15, $22
	sub_s	$2, $5, $f14
	.loc	6 136 29	#@in 84
	mul_s	$25, $f14, $f8
	sub_s	$f15, $4, $f5
	.loc	6 136 29	#@in 85
	mul_s	$f13, $f5, $f19
	sub_s	$14, $f7, $f8
	.loc	6 136 25	#@in 84
	sub_s	$25, $f9, $25
	.loc	6 136 40	#@in 84
	mul_s	$4, $2, $f8
	sub_s	$f8, $f2, $f19
	.loc	6 136 25	#@in 85
	sub_s	$f13, $f6, $f13
	.loc	6 136 40	#@in 85
	mul_s	$f19, $f15, $f19
	.loc	6 136 24	#@in 84
	sub_s	$25, $25, $4
	.loc	6 136 51	#@in 84
	mul_s	$4, $f14, $14
	.loc	6 136 24	#@in 85
	sub_s	$f13, $f13, $f19
	.loc	6 136 51	#@in 85
	mul_s	$f14, $f5, $f8
	.loc	6 136 12	#@in 84
	mul_s	$14, $2, $14
	.loc	6 136 23	#@in 84
	sub_s	$25, $25, $4
	.loc	6 136 12	#@in 85
	mul_s	$f15, $f15, $f8
	.loc	6 136 23	#@in 85
	sub_s	$f14, $f13, $f14
	.loc	6 136 12	#@in 84
	sub_s	$f13, $14, $25
	.loc	6 136 12	#@in 85
	sub_s	$f14, $f15, $f14
	.loc	6 145 13	#@in 83
	sub_s	$f5, $f13, $f14
.trax_main.128:
	.loc	6 204 14	#@in 76
	c_olt_s	$1, $zero
.trax_main.128.d:
	bc1t	.trax_main.135.d
	.loc	6 204 52	#@in 76
	c_olt_s	$zero, $1
.trax_main.130:
	.loc	6 204 26	#@in 76
	c_olt_s	$f1, $zero
	bc1t	.trax_main.135.d
	.loc	6 204 52	#@in 76
	c_olt_s	$zero, $1
.trax_main.132:
	.loc	6 204 38	#@in 76
	c_olt_s	$f5, $zero
	bc1f	.trax_main.142.d
	.loc	6 206 17	#@in 76
	add_s	$14, $1, $f1
.trax_main.135:
	.loc	6 204 52	#@in 76
	c_olt_s	$zero, $1
.trax_main.135.d:
	bc1f	.trax_main.137
	lw	$f6, 28($sp)
.trax_main.136:
	move	$f7, $f3
	lw	$f9, 28($sp)
	j	.trax_main.155
	lw	$f14, 28($sp)
.trax_main.137:
	.loc	6 204 64	#@in 76
	c_olt_s	$zero, $f1
	bc1f	.trax_main.139
	lw	$f6, 28($sp)
.trax_main.138:
	move	$f7, $f3
	lw	$f9, 28($sp)
	j	.trax_main.155
	lw	$f14, 28($sp)
.trax_main.139:
	.loc	6 204 76	#@in 76
	c_olt_s	$zero, $f5
	bc1f	.trax_main.142
	lw	$f6, 28($sp)
.trax_main.140:
	move	$f7, $f3
	lw	$f9, 28($sp)
	j	.trax_main.155
	lw	$f14, 28($sp)
.trax_main.142:
	.loc	6 206 17	#@in 76
	add_s	$14, $1, $f1
.trax_main.142.d:
	add_s	$f6, $14, $f5
	.loc	6 207 11	#@in 76
	and_m	$14, $f6, $f4
	.loc	6 207 24	#@in 76
	c_olt_s	$zero, $14
	bc1t	.trax_main.144.d
	FPINV	$14, $f22
.trax_main.143:
	lw	$f6, 28($sp)
	move	$f7, $f3
	lw	$f9, 28($sp)
	j	.trax_main.155
	lw	$f14, 28($sp)
.trax_main.144:
	FPINV	$14, $f22
.trax_main.144.d:
	mul_s	$25, $14, $3
	mul_s	$2, $14, $27
	mul_s	$25, $1, $25
	mul_s	$2, $f1, $2
	mul_s	$14, $14, $26
	add_s	$25, $25, $2
	mul_s	$14, $f5, $14
	.loc	6 211 16	#@in 76
	c_olt_s	$f6, $zero
	bc1f	.trax_main.147
	add_s	$2, $25, $14
.trax_main.145:
	.loc	6 211 29	#@in 76
	neg_s	$2, $2
.trax_main.147:
	.loc	6 212 16	#@in 76
	c_olt_s	$f6, $zero
	bc1f	.trax_main.150
	move	$14, $f6
.trax_main.149:
	.loc	6 212 29	#@in 76
	neg_s	$14, $f6
.trax_main.150:
	mul_s	$25, $zero, $14
	.loc	6 213 16	#@in 76
	c_olt_s	$25, $2
	bc1t	.trax_main.152.d
	mul_s	$14, $f3, $14
.trax_main.151:
	lw	$f6, 28($sp)
	move	$f7, $f3
	lw	$f9, 28($sp)
	j	.trax_main.155
	lw	$f14, 28($sp)
.trax_main.152:
	mul_s	$14, $f3, $14
.trax_main.152.d:
	.loc	6 213 35	#@in 76
	c_ole_s	$2, $14
	bc1t	.trax_main.154.d
	FPINV	$14, $f22
.trax_main.153:
	lw	$f6, 28($sp)
	move	$f7, $f3
	lw	$f9, 28($sp)
	j	.trax_main.155
	lw	$f14, 28($sp)
.trax_main.154:
	FPINV	$14, $f22
.trax_main.154.d:
	FPINV	$2, $f6
	mul_s	$25, $14, $3
	mul_s	$27, $14, $27
	mul_s	$25, $1, $25
	mul_s	$27, $f1, $27
	mul_s	$26, $14, $26
	add_s	$14, $25, $27
	mul_s	$25, $f5, $26
	.loc	6 232 12	#@in 76
	mul_s	$f6, $1, $2
	add_s	$14, $14, $25
	.loc	6 233 12	#@in 76
	mul_s	$f9, $f1, $2
	.loc	6 216 15	#@in 76
	mul_s	$f7, $14, $2
	.loc	6 234 12	#@in 76
	mul_s	$f14, $f5, $2
.trax_main.155:
	.loc	5 25 72	#@in 86
	mul_s	$f2, $11, $f6
	.loc	5 25 72	#@in 87
	mul_s	$f5, $24, $f9
	.loc	5 25 81	#@in 86
	mul_s	$26, $19, $f6
	.loc	5 25 81	#@in 87
	mul_s	$27, $9, $f9
	.loc	7 81 31	#@in 13
	and_m	$14, $f2, $f4
	.loc	7 81 45	#@in 13
	and_m	$24, $f5, $f4
	.loc	5 25 72	#@in 88
	mul_s	$f7, $15, $f14
	.loc	7 82 31	#@in 13
	and_m	$15, $26, $f4
	.loc	7 82 45	#@in 13
	and_m	$25, $27, $f4
	.loc	5 25 81	#@in 88
	mul_s	$12, $12, $f14
	.loc	5 25 90	#@in 86
	mul_s	$9, $f28, $f6
	.loc	5 25 90	#@in 87
	mul_s	$11, $f29, $f9
	.loc	7 81 31	#@in 13
	add_s	$14, $14, $24
	.loc	7 82 31	#@in 13
	add_s	$24, $15, $25
	.loc	7 81 59	#@in 13
	and_m	$25, $f7, $f4
	.loc	7 82 59	#@in 13
	and_m	$1, $12, $f4
	.loc	7 83 31	#@in 13
	and_m	$2, $9, $f4
	.loc	7 83 45	#@in 13
	and_m	$3, $11, $f4
	.loc	5 25 90	#@in 88
	mul_s	$15, $f25, $f14
	.loc	7 81 31	#@in 13
	add_s	$14, $14, $25
	.loc	7 82 31	#@in 13
	add_s	$24, $24, $1
	.loc	7 83 31	#@in 13
	add_s	$1, $2, $3
	.loc	7 83 59	#@in 13
	and_m	$2, $15, $f4
	mul_s	$25, $21, $14
	mul_s	$14, $21, $24
	.loc	7 83 31	#@in 13
	add_s	$24, $1, $2
	.loc	7 84 15	#@in 13
	and_m	$1, $f24, $f4
	.loc	7 84 33	#@in 13
	and_m	$2, $f26, $f4
	.loc	7 84 15	#@in 13
	mul_s	$25, $1, $25
	.loc	7 84 33	#@in 13
	mul_s	$14, $2, $14
	mul_s	$24, $21, $24
	.loc	7 84 51	#@in 13
	and_m	$1, $f30, $f4
	.loc	7 84 15	#@in 13
	add_s	$14, $25, $14
	.loc	7 84 51	#@in 13
	mul_s	$24, $1, $24
	add_s	$25, $f2, $f5
	.loc	7 84 15	#@in 13
	add_s	$24, $14, $24
	add_s	$25, $25, $f7
	.loc	7 85 33	#@in 13
	mul_s	$14, $24, $f24
	.loc	7 60 12	#@in 89
	c_olt_s	$zero, $14
	bc1f	.trax_main.161
	add_s	$f20, $25, $14
.trax_main.156:
	.loc	7 44 15	#@in 90
	and_m	$14, $f20, $f4
	.loc	7 45 13	#@in 90
	c_olt_s	$14, $20
	bc1f	.trax_main.158.d
	.loc	7 47 13	#@in 90
	c_olt_s	$14, $18
.trax_main.157:
	.loc	7 46 16	#@in 90
	j	.trax_main.169
	add_s	$f20, $f20, $8
.trax_main.158:
	.loc	7 47 13	#@in 90
	c_olt_s	$14, $18
.trax_main.158.d:
	bc1f	.trax_main.160
	nop
.trax_main.159:
	mul_s	$14, $f20, $17
	.loc	7 49 21	#@in 90
	and_m	$25, $14, $f4
	mul_s	$25, $25, $16
	.loc	7 49 17	#@in 90
	add_s	$14, $14, $25
	.loc	7 49 16	#@in 90
	j	.trax_main.169
	mul_s	$f20, $14, $f31
.trax_main.160:
	mul_s	$14, $14, $16
	.loc	7 51 12	#@in 90
	j	.trax_main.169
	add_s	$f20, $f20, $14
.trax_main.161:
	.loc	7 60 45	#@in 89
	c_olt_s	$14, $zero
	bc1f	.trax_main.169
	.loc	7 54 70	#@in 91
	neg_s	$14, $f20
.trax_main.162:
	.loc	7 44 15	#@in 92
	and_m	$25, $14, $f4
	.loc	7 45 13	#@in 92
	c_olt_s	$25, $20
	bc1t	.trax_main.167
	add_s	$f9, $14, $8
.trax_main.164:
	.loc	7 47 13	#@in 92
	c_olt_s	$25, $18
	bc1f	.trax_main.166
	nop
.trax_main.165:
	mul_s	$25, $14, $17
	.loc	7 49 21	#@in 92
	and_m	$1, $25, $f4
	mul_s	$1, $1, $16
	.loc	7 49 17	#@in 92
	add_s	$1, $25, $1
	.loc	7 49 16	#@in 92
	j	.trax_main.167
	mul_s	$f9, $1, $f31
.trax_main.166:
	mul_s	$f1, $25, $16
	.loc	7 51 12	#@in 92
	add_s	$f9, $14, $f1
.trax_main.167:
	.loc	7 54 55	#@in 91
	neg_s	$f20, $f9
.trax_main.169:
	add_s	$25, $26, $27
	.loc	7 85 61	#@in 13
	mul_s	$14, $24, $f26
	add_s	$12, $25, $12
	.loc	7 60 12	#@in 93
	c_olt_s	$zero, $14
	bc1f	.trax_main.175
	add_s	$12, $12, $14
.trax_main.170:
	.loc	7 44 15	#@in 94
	and_m	$14, $12, $f4
	.loc	7 45 13	#@in 94
	c_olt_s	$14, $20
	bc1f	.trax_main.172.d
	.loc	7 47 13	#@in 94
	c_olt_s	$14, $18
.trax_main.171:
	.loc	7 46 16	#@in 94
	j	.trax_main.183
	add_s	$12, $12, $8
.trax_main.172:
	.loc	7 47 13	#@in 94
	c_olt_s	$14, $18
.trax_main.172.d:
	bc1f	.trax_main.174
	nop
.trax_main.173:
	mul_s	$12, $12, $17
	.loc	7 49 21	#@in 94
	and_m	$14, $12, $f4
	mul_s	$14, $14, $16
	.loc	7 49 17	#@in 94
	add_s	$12, $12, $14
	.loc	7 49 16	#@in 94
	j	.trax_main.183
	mul_s	$12, $12, $f31
.trax_main.174:
	mul_s	$14, $14, $16
	.loc	7 51 12	#@in 94
	j	.trax_main.183
	add_s	$12, $12, $14
.trax_main.175:
	.loc	7 60 45	#@in 93
	c_olt_s	$14, $zero
	bc1f	.trax_main.183
	.loc	7 54 70	#@in 95
	neg_s	$27, $12
.trax_main.176:
	.loc	7 44 15	#@in 96
	and_m	$f1, $27, $f4
	.loc	7 45 13	#@in 96
	c_olt_s	$f1, $20
	bc1t	.trax_main.181
	add_s	$14, $27, $8
.trax_main.178:
	.loc	7 47 13	#@in 96
	c_olt_s	$f1, $18
	bc1f	.trax_main.180
	nop
.trax_main.179:
	mul_s	$f1, $27, $17
	.loc	7 49 21	#@in 96
	and_m	$f5, $f1, $f4
	mul_s	$f5, $f5, $16
	.loc	7 49 17	#@in 96
	add_s	$f5, $f1, $f5
	.loc	7 49 16	#@in 96
	j	.trax_main.181
	mul_s	$14, $f5, $f31
.trax_main.180:
	mul_s	$f13, $f1, $16
	.loc	7 51 12	#@in 96
	add_s	$14, $27, $f13
.trax_main.181:
	.loc	7 54 55	#@in 95
	neg_s	$12, $14
.trax_main.183:
	add_s	$1, $9, $11
	.loc	7 85 89	#@in 13
	mul_s	$27, $24, $f30
	add_s	$2, $1, $15
	.loc	7 60 12	#@in 14
	c_olt_s	$zero, $27
	bc1f	.trax_main.189
	add_s	$26, $2, $27
.trax_main.184:
	.loc	7 44 15	#@in 15
	and_m	$9, $26, $f4
	.loc	7 45 13	#@in 15
	c_olt_s	$9, $20
	bc1f	.trax_main.186.d
	.loc	7 47 13	#@in 15
	c_olt_s	$9, $18
.trax_main.185:
	.loc	7 46 16	#@in 15
	j	.trax_main.197
	add_s	$26, $26, $8
.trax_main.186:
	.loc	7 47 13	#@in 15
	c_olt_s	$9, $18
.trax_main.186.d:
	bc1f	.trax_main.188
	nop
.trax_main.187:
	mul_s	$9, $26, $17
	.loc	7 49 21	#@in 15
	and_m	$11, $9, $f4
	mul_s	$11, $11, $16
	.loc	7 49 17	#@in 15
	add_s	$9, $9, $11
	.loc	7 49 16	#@in 15
	j	.trax_main.197
	mul_s	$26, $9, $f31
.trax_main.188:
	mul_s	$27, $9, $16
	.loc	7 51 12	#@in 15
	j	.trax_main.197
	add_s	$26, $26, $27
.trax_main.189:
	.loc	7 60 45	#@in 14
	c_olt_s	$27, $zero
	bc1f	.trax_main.197
	.loc	7 54 70	#@in 97
	neg_s	$f2, $26
.trax_main.190:
	.loc	7 44 15	#@in 98
	and_m	$f13, $f2, $f4
	.loc	7 45 13	#@in 98
	c_olt_s	$f13, $20
	bc1t	.trax_main.195
	add_s	$9, $f2, $8
.trax_main.192:
	.loc	7 47 13	#@in 98
	c_olt_s	$f13, $18
	bc1f	.trax_main.194
	nop
.trax_main.193:
	mul_s	$f13, $f2, $17
	.loc	7 49 21	#@in 98
	and_m	$f14, $f13, $f4
	mul_s	$f14, $f14, $16
	.loc	7 49 17	#@in 98
	add_s	$f13, $f13, $f14
	.loc	7 49 16	#@in 98
	j	.trax_main.195
	mul_s	$9, $f13, $f31
.trax_main.194:
	mul_s	$9, $f13, $16
	.loc	7 51 12	#@in 98
	add_s	$9, $f2, $9
.trax_main.195:
	.loc	7 54 55	#@in 97
	neg_s	$26, $9
.trax_main.197:
	.loc	5 53 57	#@in 100
	LOAD	$f2, $f18, 0
	.loc	5 53 73	#@in 100
	LOAD	$f5, $f18, 1
	.loc	5 53 89	#@in 100
	LOAD	$f1, $f18, 2
	.loc	5 23 76	#@in 102
	sub_s	$4, $f2, $f20
	.loc	5 23 87	#@in 102
	sub_s	$5, $f5, $12
	.loc	5 27 67	#@in 104
	mul_s	$f5, $4, $4
	.loc	5 27 79	#@in 104
	mul_s	$f6, $5, $5
	.loc	5 23 98	#@in 102
	sub_s	$3, $f1, $26
	.loc	5 27 67	#@in 104
	add_s	$f5, $f5, $f6
	.loc	5 27 91	#@in 104
	mul_s	$f6, $3, $3
	.loc	5 27 67	#@in 104
	add_s	$f5, $f5, $f6
	FPINVSQRT	$f1, $f5
	.loc	8 58 12	#@in 105
	FPSQRT	$f21, $f5
	.loc	5 25 72	#@in 106
	mul_s	$15, $4, $f1
	.loc	5 25 81	#@in 106
	mul_s	$11, $5, $f1
	.loc	5 27 67	#@in 107
	mul_s	$f5, $f24, $15
	.loc	5 27 79	#@in 107
	mul_s	$f7, $f26, $11
	.loc	5 25 90	#@in 106
	mul_s	$f2, $3, $f1
	.loc	5 27 67	#@in 107
	add_s	$f5, $f5, $f7
	.loc	5 27 91	#@in 107
	mul_s	$f6, $f30, $f2
	.loc	5 27 67	#@in 107
	add_s	$f22, $f5, $f6
	.loc	4 85 16	#@in 2
	c_ole_s	$f22, $zero
	bc1f	.trax_main.199
	lw	$14, 36($sp)
.trax_main.198:
	lw	$f5, 28($sp)
	lw	$f6, 32($sp)
	j	.trax_main.278
	lw	$f22, 28($sp)
.trax_main.199:
	.loc	6 94 16	#@in 12
	and_m	$f7, $15, $f4
	.loc	6 94 37	#@in 12
	and_m	$f6, $11, $f4
	.loc	6 95 12	#@in 12
	c_ole_s	$f6, $f7
	bc1f	.trax_main.204
	.loc	6 94 58	#@in 12
	and_m	$f13, $f2, $f4
.trax_main.201:
	.loc	6 95 12	#@in 12
	c_ole_s	$f13, $f7
	bc1t	.trax_main.205
	lw	$f23, 28($sp)
.trax_main.204:
	and_m	$f14, $f2, $f4
	c_ole_s	$f14, $f6
	move	$f23, $f17
	movt	$f23, $8, $fcc0
.trax_main.205:
	.loc	6 96 12	#@in 12
	beq	$f23, $f17, .trax_main.208
	lw	$f19, 28($sp)
.trax_main.207:
	addiu	$f19, $f23, 1
.trax_main.208:
	.loc	6 97 12	#@in 12
	beq	$f19, $f17, .trax_main.211
	lw	$f24, 28($sp)
.trax_main.210:
	addiu	$f24, $f19, 1
.trax_main.211:
	.loc	6 89 59	#@in 108
	beqz	$f23, .trax_main.214
	move	$27, $15
.trax_main.213:
	xori	$9, $f23, 1
	move	$27, $f2
	movz	$27, $11, $9
.trax_main.214:
	c_olt_s	$27, $zero
	move	$9, $f19
	movt	$9, $f24, $fcc0
	.loc	6 89 59	#@in 109
	beqz	$9, .trax_main.217
	move	$24, $15
.trax_main.216:
	xori	$14, $9, 1
	move	$24, $f2
	movz	$24, $11, $14
.trax_main.217:
	c_olt_s	$27, $zero
	movt	$f24, $f19, $fcc0
	.loc	6 89 59	#@in 110
	bnez	$f24, .trax_main.219.d
	xori	$14, $f24, 1
.trax_main.218:
	j	.trax_main.220
	move	$f2, $15
.trax_main.219:
	xori	$14, $f24, 1
.trax_main.219.d:
	movz	$f2, $11, $14
.trax_main.220:
	.loc	6 89 59	#@in 111
	beqz	$9, .trax_main.223
	move	$15, $f20
.trax_main.222:
	xori	$11, $9, 1
	move	$15, $26
	movz	$15, $12, $11
.trax_main.223:
	.loc	6 89 59	#@in 112
	beqz	$f24, .trax_main.226
	move	$11, $f20
.trax_main.225:
	xori	$14, $f24, 1
	move	$11, $26
	movz	$11, $12, $14
.trax_main.226:
	.loc	6 89 59	#@in 113
	beqz	$f23, .trax_main.229
	xori	$14, $f23, 1
.trax_main.228:
	movz	$26, $12, $14
	move	$f20, $26
.trax_main.229:
	.loc	8 48 12	#@in 114
	div_s	$12, $24, $27
	.loc	8 48 12	#@in 115
	div_s	$24, $f2, $27
	FPINV	$19, $27
	lw	$f13, 44($sp)
	.loc	4 55 25	#@in 3
	bgtz	$f13, .trax_main.232
	lw	$f25, 40($sp)
.trax_main.231:
	lw	$9, 28($sp)
	lw	$14, 36($sp)
	lw	$f5, 28($sp)
	j	.trax_main.277
	lw	$f6, 32($sp)
.trax_main.232:
	.loc	6 184 14	#@in 11
	addu	$14, $f25, $9
	.loc	6 184 30	#@in 11
	addu	$27, $f25, $f24
	.loc	6 184 46	#@in 11
	addu	$2, $f25, $f23
	.loc	6 185 17	#@in 11
	LOAD	$5, $14, 0
	.loc	6 185 37	#@in 11
	LOAD	$3, $27, 0
	.loc	6 185 57	#@in 11
	LOAD	$4, $2, 0
	.loc	6 186 17	#@in 11
	LOAD	$f19, $14, 3
	.loc	6 186 37	#@in 11
	LOAD	$26, $27, 3
	.loc	6 186 57	#@in 11
	LOAD	$1, $2, 3
	.loc	6 187 17	#@in 11
	LOAD	$f2, $14, 6
	.loc	6 187 37	#@in 11
	LOAD	$f1, $27, 6
	.loc	6 187 57	#@in 11
	LOAD	$27, $2, 6
	.loc	6 191 96	#@in 11
	sub_s	$14, $1, $4
	.loc	6 191 85	#@in 11
	sub_s	$2, $26, $3
	.loc	6 191 48	#@in 11
	sub_s	$f5, $f1, $3
	.loc	6 191 59	#@in 11
	sub_s	$25, $27, $4
	.loc	6 191 74	#@in 11
	sub_s	$f6, $f19, $5
	.loc	6 191 37	#@in 11
	sub_s	$f7, $f2, $5
	.loc	5 31 15	#@in 116
	mul_s	$f8, $f5, $14
	.loc	5 31 27	#@in 116
	mul_s	$f9, $25, $2
	.loc	5 31 38	#@in 116
	mul_s	$25, $25, $f6
	.loc	5 31 50	#@in 116
	mul_s	$f13, $f7, $14
	.loc	5 31 15	#@in 116
	sub_s	$f8, $f8, $f9
	.loc	5 31 38	#@in 116
	sub_s	$f9, $25, $f13
	.loc	5 31 61	#@in 116
	mul_s	$14, $f7, $2
	.loc	5 31 73	#@in 116
	mul_s	$25, $f5, $f6
	.loc	5 27 67	#@in 117
	mul_s	$2, $f8, $f8
	.loc	5 27 79	#@in 117
	mul_s	$f5, $f9, $f9
	.loc	5 31 61	#@in 116
	sub_s	$14, $14, $25
	.loc	5 27 67	#@in 117
	add_s	$25, $2, $f5
	.loc	5 27 91	#@in 117
	mul_s	$2, $14, $14
	.loc	5 27 67	#@in 117
	add_s	$14, $25, $2
	.loc	6 192 29	#@in 11
	c_eq_s	$14, $zero
	bc1f	.trax_main.234.d
	.loc	6 197 52	#@in 11
	sub_s	$27, $27, $f20
.trax_main.233:
	lw	$14, 36($sp)
	.loc	6 192 29	#@in 11
	j	.trax_main.274
	lw	$f6, 32($sp)
.trax_main.234:
	.loc	6 197 52	#@in 11
	sub_s	$27, $27, $f20
.trax_main.234.d:
	.loc	6 196 52	#@in 11
	sub_s	$1, $1, $f20
	.loc	6 197 16	#@in 11
	sub_s	$2, $f2, $15
	.loc	6 200 21	#@in 11
	mul_s	$f2, $12, $27
	.loc	6 196 34	#@in 11
	sub_s	$14, $26, $11
	.loc	6 199 43	#@in 11
	mul_s	$f5, $24, $1
	.loc	6 197 34	#@in 11
	sub_s	$f1, $f1, $11
	.loc	6 200 43	#@in 11
	mul_s	$25, $24, $27
	.loc	6 196 16	#@in 11
	sub_s	$f6, $f19, $15
	.loc	6 199 21	#@in 11
	mul_s	$f7, $12, $1
	.loc	6 200 16	#@in 11
	sub_s	$26, $2, $f2
	.loc	6 199 38	#@in 11
	sub_s	$f29, $14, $f5
	.loc	6 200 38	#@in 11
	sub_s	$f28, $f1, $25
	.loc	6 199 16	#@in 11
	sub_s	$f26, $f6, $f7
	.loc	6 143 15	#@in 118
	mul_s	$f2, $26, $f29
	.loc	6 143 23	#@in 118
	mul_s	$f1, $f28, $f26
	.loc	6 143 15	#@in 118
	sub_s	$f30, $f2, $f1
	.loc	6 144 23	#@in 118
	c_eq_s	$f30, $zero
	bc1f	.trax_main.237
	nop
.trax_main.236:
	mul_s	$2, $f16, $26
	mul_s	$f6, $f16, $f29
	mul_s	$14, $f16, $f28
	mul_s	$f7, $f16, $f26
	.loc	6 134 22	#@in 119
	sub_s	$f5, $2, $26
	.loc	6 134 42	#@in 119
	sub_s	$f8, $f6, $f29
	.loc	6 134 22	#@in 120
	sub_s	$25, $14, $f28
	.loc	6 134 42	#@in 120
	sub_s	$f9, $f7, $f26
	.loc	6 134 16	#@in 119
	sub_s	$f5, $2, $f5
	.loc	6 134 36	#@in 119
	sub_s	$f8, $f6, $f8
	.loc	6 134 16	#@in 120
	sub_s	$f6, $14, $25
	.loc	6 134 36	#@in 120
	sub_s	$14, $f7, $f9
	.loc	6 135 16	#@in 119
	sub_s	$f7, $26, $f5
	.loc	6 136 29	#@in 119
	mul_s	$f13, $f5, $f8
	.loc	6 135 16	#@in 120
	sub_s	$2, $f28, $f6
	.loc	6 136 29	#@in 120
	mul_s	$25, $f6, $14
	.loc	6 135 29	#@in 119
	sub_s	$f9, $f29, $f8
	.loc	6 136 25	#@in 119
	sub_s	$f13, $f2, $f13
	.loc	6 136 40	#@in 119
	mul_s	$f8, $f7, $f8
	.loc	6 135 29	#@in 120
	sub_s	$f2, $f26, $14
	.loc	6 136 25	#@in 120
	sub_s	$25, $f1, $25
	.loc	6 136 40	#@in 120
	mul_s	$f1, $2, $14
	.loc	6 136 24	#@in 119
	sub_s	$f8, $f13, $f8
	.loc	6 136 51	#@in 119
	mul_s	$f5, $f5, $f9
	.loc	6 136 24	#@in 120
	sub_s	$25, $25, $f1
	.loc	6 136 51	#@in 120
	mul_s	$f1, $f6, $f2
	.loc	6 136 12	#@in 119
	mul_s	$f6, $f7, $f9
	.loc	6 136 23	#@in 119
	sub_s	$f7, $f8, $f5
	.loc	6 136 12	#@in 120
	mul_s	$2, $2, $f2
	.loc	6 136 23	#@in 120
	sub_s	$f1, $25, $f1
	.loc	6 136 12	#@in 119
	sub_s	$25, $f6, $f7
	.loc	6 136 12	#@in 120
	sub_s	$2, $2, $f1
	.loc	6 145 13	#@in 118
	sub_s	$f30, $25, $2
.trax_main.237:
	.loc	6 195 52	#@in 11
	sub_s	$4, $4, $f20
	.loc	6 195 16	#@in 11
	sub_s	$25, $5, $15
	.loc	6 198 21	#@in 11
	mul_s	$2, $12, $4
	.loc	6 195 34	#@in 11
	sub_s	$14, $3, $11
	.loc	6 198 43	#@in 11
	mul_s	$5, $24, $4
	.loc	6 198 16	#@in 11
	sub_s	$3, $25, $2
	.loc	6 198 38	#@in 11
	sub_s	$5, $14, $5
	.loc	6 143 15	#@in 121
	mul_s	$f5, $3, $f28
	.loc	6 143 23	#@in 121
	mul_s	$f2, $5, $26
	.loc	6 143 15	#@in 121
	sub_s	$f1, $f5, $f2
	.loc	6 144 23	#@in 121
	c_eq_s	$f1, $zero
	bc1f	.trax_main.240.d
	.loc	6 143 15	#@in 122
	mul_s	$f6, $f26, $5
.trax_main.239:
	mul_s	$2, $f16, $3
	mul_s	$f6, $f16, $f28
	mul_s	$14, $f16, $5
	mul_s	$f7, $f16, $26
	.loc	6 134 22	#@in 123
	sub_s	$f1, $2, $3
	sub_s	$f8, $f6, $f28
	.loc	6 134 22	#@in 124
	sub_s	$25, $14, $5
	sub_s	$f9, $f7, $26
	.loc	6 134 16	#@in 123
	sub_s	$f1, $2, $f1
	sub_s	$f8, $f6, $f8
	.loc	6 134 16	#@in 124
	sub_s	$f6, $14, $25
	sub_s	$14, $f7, $f9
	.loc	6 135 16	#@in 123
	sub_s	$f7, $3, $f1
	.loc	6 136 29	#@in 123
	mul_s	$f13, $f1, $f8
	.loc	6 135 16	#@in 124
	sub_s	$2, $5, $f6
	.loc	6 136 29	#@in 124
	mul_s	$25, $f6, $14
	sub_s	$f9, $f28, $f8
	.loc	6 136 25	#@in 123
	sub_s	$f13, $f5, $f13
	.loc	6 136 40	#@in 123
	mul_s	$f8, $f7, $f8
	sub_s	$f5, $26, $14
	.loc	6 136 25	#@in 124
	sub_s	$25, $f2, $25
	.loc	6 136 40	#@in 124
	mul_s	$f2, $2, $14
	.loc	6 136 24	#@in 123
	sub_s	$f8, $f13, $f8
	.loc	6 136 51	#@in 123
	mul_s	$f13, $f1, $f9
	.loc	6 136 24	#@in 124
	sub_s	$25, $25, $f2
	.loc	6 136 51	#@in 124
	mul_s	$f1, $f6, $f5
	.loc	6 136 12	#@in 123
	mul_s	$f6, $f7, $f9
	.loc	6 136 23	#@in 123
	sub_s	$f7, $f8, $f13
	.loc	6 136 12	#@in 124
	mul_s	$2, $2, $f5
	.loc	6 136 23	#@in 124
	sub_s	$f1, $25, $f1
	.loc	6 136 12	#@in 123
	sub_s	$f2, $f6, $f7
	.loc	6 136 12	#@in 124
	sub_s	$2, $2, $f1
	.loc	6 145 13	#@in 121
	sub_s	$f1, $f2, $2
.trax_main.240:
	.loc	6 143 15	#@in 122
	mul_s	$f6, $f26, $5
.trax_main.240.d:
	.loc	6 143 23	#@in 122
	mul_s	$f5, $f29, $3
	.loc	6 143 15	#@in 122
	sub_s	$f2, $f6, $f5
	.loc	6 144 23	#@in 122
	c_eq_s	$f2, $zero
	bc1f	.trax_main.243.d
	.loc	6 204 14	#@in 11
	c_olt_s	$f30, $zero
.trax_main.242:
	mul_s	$f2, $f16, $f26
	mul_s	$f7, $f16, $5
	mul_s	$14, $f16, $f29
	mul_s	$2, $f16, $3
	sub_s	$f8, $f2, $f26
	sub_s	$f9, $f7, $5
	sub_s	$25, $14, $f29
	sub_s	$f13, $2, $3
	sub_s	$f2, $f2, $f8
	sub_s	$f8, $f7, $f9
	sub_s	$f7, $14, $25
	sub_s	$14, $2, $f13
	sub_s	$f9, $f26, $f2
	.loc	6 136 29	#@in 125
	mul_s	$f13, $f2, $f8
	sub_s	$2, $f29, $f7
	.loc	6 136 29	#@in 126
	mul_s	$f15, $f7, $14
	sub_s	$f14, $5, $f8
	.loc	6 136 25	#@in 125
	sub_s	$f13, $f6, $f13
	.loc	6 136 40	#@in 125
	mul_s	$f8, $f9, $f8
	sub_s	$f6, $3, $14
	.loc	6 136 25	#@in 126
	sub_s	$f5, $f5, $f15
	.loc	6 136 40	#@in 126
	mul_s	$f15, $2, $14
	.loc	6 136 24	#@in 125
	sub_s	$f8, $f13, $f8
	.loc	6 136 51	#@in 125
	mul_s	$f13, $f2, $f14
	.loc	6 136 24	#@in 126
	sub_s	$f2, $f5, $f15
	.loc	6 136 51	#@in 126
	mul_s	$f5, $f7, $f6
	.loc	6 136 12	#@in 125
	mul_s	$f9, $f9, $f14
	.loc	6 136 23	#@in 125
	sub_s	$f13, $f8, $f13
	.loc	6 136 12	#@in 126
	mul_s	$2, $2, $f6
	.loc	6 136 23	#@in 126
	sub_s	$f2, $f2, $f5
	.loc	6 136 12	#@in 125
	sub_s	$f5, $f9, $f13
	.loc	6 136 12	#@in 126
	sub_s	$f2, $2, $f2
	.loc	6 145 13	#@in 122
	sub_s	$f2, $f5, $f2
.trax_main.243:
	.loc	6 204 14	#@in 11
	c_olt_s	$f30, $zero
.trax_main.243.d:
	bc1t	.trax_main.250.d
	.loc	6 204 52	#@in 11
	c_olt_s	$zero, $f30
.trax_main.245:
	.loc	6 204 26	#@in 11
	c_olt_s	$f1, $zero
	bc1t	.trax_main.250.d
	.loc	6 204 52	#@in 11
	c_olt_s	$zero, $f30
.trax_main.247:
	.loc	6 204 38	#@in 11
	c_olt_s	$f2, $zero
	bc1f	.trax_main.257.d
	.loc	6 206 17	#@in 11
	add_s	$f9, $f30, $f1
.trax_main.250:
	.loc	6 204 52	#@in 11
	c_olt_s	$zero, $f30
.trax_main.250.d:
	bc1f	.trax_main.252
	lw	$14, 36($sp)
.trax_main.251:
	j	.trax_main.274
	lw	$f6, 32($sp)
.trax_main.252:
	.loc	6 204 64	#@in 11
	c_olt_s	$zero, $f1
	bc1f	.trax_main.254
	lw	$14, 36($sp)
.trax_main.253:
	j	.trax_main.274
	lw	$f6, 32($sp)
.trax_main.254:
	.loc	6 204 76	#@in 11
	c_olt_s	$zero, $f2
	bc1f	.trax_main.257
	lw	$14, 36($sp)
.trax_main.255:
	j	.trax_main.274
	lw	$f6, 32($sp)
.trax_main.257:
	.loc	6 206 17	#@in 11
	add_s	$f9, $f30, $f1
.trax_main.257.d:
	add_s	$f5, $f9, $f2
	.loc	6 207 11	#@in 11
	and_m	$f13, $f5, $f4
	.loc	6 207 24	#@in 11
	c_olt_s	$zero, $f13
	bc1t	.trax_main.259.d
	mul_s	$f13, $19, $4
.trax_main.258:
	lw	$14, 36($sp)
	j	.trax_main.274
	lw	$f6, 32($sp)
.trax_main.259:
	mul_s	$f13, $19, $4
.trax_main.259.d:
	mul_s	$f14, $19, $1
	mul_s	$f13, $f30, $f13
	mul_s	$f14, $f1, $f14
	mul_s	$f15, $19, $27
	add_s	$f13, $f13, $f14
	mul_s	$f14, $f2, $f15
	.loc	6 211 16	#@in 11
	c_olt_s	$f5, $zero
	bc1f	.trax_main.262
	add_s	$2, $f13, $f14
.trax_main.260:
	.loc	6 211 29	#@in 11
	neg_s	$2, $2
.trax_main.262:
	.loc	6 212 16	#@in 11
	c_olt_s	$f5, $zero
	bc1f	.trax_main.265
	move	$14, $f5
.trax_main.264:
	.loc	6 212 29	#@in 11
	neg_s	$14, $f5
.trax_main.265:
	mul_s	$f19, $zero, $14
	.loc	6 213 16	#@in 11
	c_olt_s	$f19, $2
	bc1t	.trax_main.267.d
	.loc	6 213 35	#@in 11
	mul_s	$f19, $f21, $14
.trax_main.266:
	lw	$14, 36($sp)
	.loc	6 213 16	#@in 11
	j	.trax_main.274
	lw	$f6, 32($sp)
.trax_main.267:
	.loc	6 213 35	#@in 11
	mul_s	$f19, $f21, $14
.trax_main.267.d:
	c_ole_s	$2, $f19
	bc1t	.trax_main.269.d
	mul_s	$f7, $19, $4
.trax_main.268:
	lw	$14, 36($sp)
	j	.trax_main.274
	lw	$f6, 32($sp)
.trax_main.269:
	mul_s	$f7, $19, $4
.trax_main.269.d:
	mul_s	$f19, $19, $1
	mul_s	$f6, $19, $27
	.loc	6 219 32	#@in 11
	and_m	$f8, $f7, $f4
	.loc	6 219 43	#@in 11
	and_m	$f9, $f19, $f4
	.loc	6 221 32	#@in 11
	and_m	$1, $5, $f4
	.loc	6 221 43	#@in 11
	and_m	$4, $f29, $f4
	.loc	6 219 28	#@in 11
	FPMAX	$f8, $f8, $f9
	.loc	6 219 55	#@in 11
	and_m	$f13, $f6, $f4
	.loc	6 221 28	#@in 11
	FPMAX	$2, $1, $4
	.loc	6 221 55	#@in 11
	and_m	$4, $f28, $f4
	.loc	6 219 24	#@in 11
	FPMAX	$27, $f8, $f13
	.loc	6 220 32	#@in 11
	and_m	$f8, $3, $f4
	.loc	6 220 43	#@in 11
	and_m	$f13, $f26, $f4
	.loc	6 221 24	#@in 11
	FPMAX	$1, $2, $4
	.loc	6 220 28	#@in 11
	FPMAX	$f8, $f8, $f13
	.loc	6 220 55	#@in 11
	and_m	$f13, $26, $f4
	.loc	6 224 40	#@in 11
	add_s	$f9, $1, $27
	.loc	6 220 24	#@in 11
	FPMAX	$5, $f8, $f13
	lw	$14, 36($sp)
	mul_s	$f8, $14, $5
	mul_s	$f9, $f11, $f9
	.loc	6 223 40	#@in 11
	add_s	$f13, $5, $27
	FPINV	$26, $f5
	.loc	6 52 21	#@in 11
	mul_s	$f5, $f8, $1
	.loc	6 225 65	#@in 11
	mul_s	$f8, $f9, $5
	mul_s	$f9, $f11, $f13
	.loc	6 52 21	#@in 11
	add_s	$f5, $f5, $f8
	.loc	6 225 84	#@in 11
	mul_s	$f8, $f9, $1
	.loc	6 226 31	#@in 11
	and_m	$25, $f30, $f4
	.loc	6 226 41	#@in 11
	and_m	$1, $f1, $f4
	.loc	6 226 27	#@in 11
	FPMAX	$25, $25, $1
	.loc	6 226 52	#@in 11
	and_m	$1, $f2, $f4
	.loc	6 52 21	#@in 11
	add_s	$f8, $f5, $f8
	.loc	6 226 23	#@in 11
	FPMAX	$f5, $25, $1
	mul_s	$25, $f12, $f5
	mul_s	$f9, $f10, $f8
	.loc	6 53 21	#@in 11
	mul_s	$f8, $25, $27
	.loc	6 227 64	#@in 11
	mul_s	$f9, $f9, $27
	mul_s	$f13, $f12, $27
	mul_s	$2, $f30, $f7
	mul_s	$4, $f1, $f19
	.loc	6 53 21	#@in 11
	add_s	$f7, $f8, $f9
	.loc	6 227 83	#@in 11
	mul_s	$f5, $f13, $f5
	add_s	$2, $2, $4
	mul_s	$4, $f2, $f6
	.loc	6 53 21	#@in 11
	add_s	$f7, $f7, $f5
	add_s	$3, $2, $4
	lw	$f6, 32($sp)
	mul_s	$f5, $f6, $f7
	.loc	6 227 102	#@in 11
	and_m	$f7, $26, $f4
	.loc	6 216 15	#@in 11
	mul_s	$f2, $3, $26
	.loc	6 227 25	#@in 11
	mul_s	$f5, $f5, $f7
	.loc	6 228 19	#@in 11
	c_olt_s	$f5, $f2
	bc1f	.trax_main.274
	.loc	3 10 17	#@in 3
	c_olt_s	$f2, $f3
.trax_main.271:
	bc1f	.trax_main.274
	lw	$f5, 28($sp)
.trax_main.272:
	j	.trax_main.277
	move	$9, $8
.trax_main.274:
	.loc	4 55 25	#@in 3
	beq	$f25, $fp, .trax_main.276
	addiu	$f7, $f25, 11
.trax_main.275:
	move	$f25, $f7
	sw	$f6, 32($sp)
	j	.trax_main.232
	sw	$14, 36($sp)
.trax_main.276:
	lw	$9, 28($sp)
	lw	$f5, 28($sp)
.trax_main.277:
	movn	$f22, $f5, $9
.trax_main.278:
	.loc	6 70 48	#@in 127
	LOAD	$f8, $f27, 10
	lw	$5, 16($sp)
	mul_s	$f7, $5, $f22
	lw	$f1, 24($sp)
	mul	$f8, $f8, $f1
	lw	$1, 20($sp)
	.loc	7 28 68	#@in 128
	addu	$f13, $1, $f8
	.loc	5 53 57	#@in 129
	LOAD	$f8, $f13, 4
	.loc	5 53 73	#@in 129
	LOAD	$f9, $f13, 5
	.loc	5 53 89	#@in 129
	LOAD	$f13, $f13, 6
	lw	$4, 12($sp)
	add_s	$f7, $4, $f7
	.loc	5 25 72	#@in 130
	mul_s	$12, $f8, $f7
	.loc	5 25 81	#@in 130
	mul_s	$11, $f9, $f7
	.loc	5 25 90	#@in 130
	mul_s	$9, $f13, $f7
.trax_main.279:
	FPMIN	$f7, $12, $f0
	lw	$f9, 8($sp)
	mul	$f8, $6, $f9
	FPMAX	$f7, $f7, $zero
	lw	$3, 4($sp)
	.loc	5 58 13	#@in 131
	addu	$6, $3, $f8
	FPMIN	$f8, $11, $f0
	.loc	5 59 5	#@in 131
	STORE	$6, $f7, 0
	FPMAX	$f7, $f8, $zero
	FPMIN	$f8, $9, $f0
	.loc	5 60 5	#@in 131
	STORE	$6, $f7, 1
	FPMAX	$f7, $f8, $zero
	.loc	5 61 5	#@in 131
	STORE	$6, $f7, 2
	.loc	2 14 59
	ATOMIC_INC	$6, $zero
	lw	$9, 0($sp)
	.loc	2 14 40
	slt	$f7, $6, $9
	beqz	$f7, .trax_main.282
	lw	$23, 112($sp)
.trax_main.280:
	sw	$9, 0($sp)
	sw	$3, 4($sp)
	sw	$f9, 8($sp)
	sw	$4, 12($sp)
	sw	$5, 16($sp)
	sw	$1, 20($sp)
	sw	$f1, 24($sp)
	sw	$f5, 28($sp)
	sw	$f6, 32($sp)
	sw	$14, 36($sp)
	j	.trax_main.3
	sw	$7, 52($sp)
.trax_main.282:
	jr	$ra
	addiu	$sp, $sp, 888
.TRaX_INIT:
