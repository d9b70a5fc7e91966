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
	.file	1 "kernels/triangles.c"
	.file	2 "runtime/trax.h"
	.file	3 "runtime/shade.h"
	.file	4 "runtime/scene.h"
	.file	5 "runtime/vec3.h"
	.file	6 "runtime/ray.h"
	.file	7 "runtime/triangle.h"
	.file	8 "runtime/fmath.h"
	#@inline	1 GetCamera 1 12 37 0
	#@inline	2 background 1 18 25 0
	#@inline	3 lambert 1 21 41 0
	#@inline	4 light_position 4 83 65 3
	#@inline	5 GetLight 3 30 65 4
	#@inline	6 GetXRes 1 10 16 0
	#@inline	7 GetYRes 1 10 34 0
	#@inline	8 camera_load 1 12 25 0
	#@inline	9 v3_load 6 43 14 8
	#@inline	10 v3_load 6 44 11 8
	#@inline	11 GetInvXRes 1 11 19 0
	#@inline	12 v3_load 6 45 11 8
	#@inline	13 GetInvYRes 1 11 41 0
	#@inline	14 v3_load 6 42 13 8
	#@inline	15 scene_load 1 13 22 0
	#@inline	16 GetNumTriangles 4 22 15 15
	#@inline	17 GetTriangles 4 21 14 15
	#@inline	18 v3_load 3 32 53 2
	#@inline	19 v3_load 3 30 57 4
	#@inline	20 material_kd 1 22 26 0
	#@inline	21 GetMaterials 3 28 68 20
	#@inline	22 GetFrameBuffer 1 10 50 0
	#@inline	23 scene_occluded 4 87 12 3
	#@inline	24 tri_intersect_shadow 4 56 13 23
	#@inline	25 tri_test 7 255 12 24
	#@inline	26 tri_watertight 7 243 12 25
	#@inline	27 ray_frame_make 4 54 26 23
	#@inline	28 scene_closest 1 17 24 0
	#@inline	29 scene_closest_with 4 40 86 28
	#@inline	30 no_hit 4 29 20 29
	#@inline	31 spawn_origin 4 83 42 3
	#@inline	32 offset_coord 3 85 71 31
	#@inline	33 next_float_up 3 60 25 32
	#@inline	34 camera_ray 1 16 24 0
	#@inline	35 camera_dir 6 63 26 34
	#@inline	36 v3_scale 6 55 34 35
	#@inline	37 v3_add 6 55 19 35
	#@inline	38 v3_scale 6 55 54 35
	#@inline	39 v3_add 6 55 12 35
	#@inline	40 v3_normalize 6 63 13 34
	#@inline	41 v3_dot 5 42 87 40
	#@inline	42 v3_scale 5 42 64 40
	#@inline	43 ray_frame_make 4 33 30 29
	#@inline	44 v3_get 7 98 16 43
	#@inline	45 v3_get 7 104 21 43
	#@inline	46 v3_get 7 105 21 43
	#@inline	47 v3_get 7 107 12 43
	#@inline	48 v3_get 7 108 12 43
	#@inline	49 v3_get 7 109 12 43
	#@inline	50 trax_div 7 104 12 43
	#@inline	51 trax_div 7 105 12 43
	#@inline	52 tri_closest_with 4 34 9 29
	#@inline	53 tri_test 7 264 19 52
	#@inline	54 tri_watertight 7 243 12 53
	#@inline	55 tri_edge 7 201 15 54
	#@inline	56 tri_product_error 7 145 13 55
	#@inline	57 tri_product_error 7 145 39 55
	#@inline	58 tri_edge 7 202 15 54
	#@inline	59 tri_product_error 7 145 13 58
	#@inline	60 tri_product_error 7 145 39 58
	#@inline	61 tri_edge 7 203 15 54
	#@inline	62 tri_product_error 7 145 13 61
	#@inline	63 tri_product_error 7 145 39 61
	#@inline	64 tri_normal 1 20 42 0
	#@inline	65 tri_load 7 75 25 64
	#@inline	66 v3_load 7 65 12 65
	#@inline	67 v3_load 7 64 12 65
	#@inline	68 v3_load 7 66 12 65
	#@inline	69 v3_sub 7 76 34 64
	#@inline	70 v3_sub 7 76 54 64
	#@inline	71 v3_cross 7 76 25 64
	#@inline	72 v3_normalize 7 76 12 64
	#@inline	73 v3_dot 5 42 87 72
	#@inline	74 v3_scale 5 42 64 72
	#@inline	75 face_forward 1 20 29 0
	#@inline	76 v3_dot 3 35 81 75
	#@inline	77 ray_frame_make 3 75 26 31
	#@inline	78 v3_neg 3 35 105 75
	#@inline	79 v3_get 7 98 16 77
	#@inline	80 v3_get 7 104 21 77
	#@inline	81 v3_get 7 105 21 77
	#@inline	82 v3_get 7 107 12 77
	#@inline	83 v3_get 7 108 12 77
	#@inline	84 v3_get 7 109 12 77
	#@inline	85 trax_div 7 104 12 77
	#@inline	86 trax_div 7 105 12 77
	#@inline	87 tri_hit_again 3 76 24 31
	#@inline	88 tri_test 7 282 12 87
	#@inline	89 tri_watertight 7 243 12 88
	#@inline	90 tri_edge 7 201 15 89
	#@inline	91 tri_product_error 7 145 13 90
	#@inline	92 tri_product_error 7 145 39 90
	#@inline	93 tri_edge 7 202 15 89
	#@inline	94 tri_product_error 7 145 13 93
	#@inline	95 tri_product_error 7 145 39 93
	#@inline	96 tri_edge 7 203 15 89
	#@inline	97 tri_product_error 7 145 13 96
	#@inline	98 tri_product_error 7 145 39 96
	#@inline	99 v3_scale 3 78 22 31
	#@inline	100 v3_scale 3 78 49 31
	#@inline	101 v3_scale 3 78 76 31
	#@inline	102 offset_coord 3 85 15 31
	#@inline	103 next_float_up 3 60 25 102
	#@inline	104 next_float_down 3 60 58 102
	#@inline	105 next_float_up 3 54 56 104
	#@inline	106 offset_coord 3 85 43 31
	#@inline	107 next_float_up 3 60 25 106
	#@inline	108 next_float_down 3 60 58 106
	#@inline	109 next_float_up 3 54 56 108
	#@inline	110 next_float_down 3 60 58 32
	#@inline	111 next_float_up 3 54 56 110
	#@inline	112 shadow_ray_to 4 83 28 3
	#@inline	113 v3_sub 4 71 22 112
	#@inline	114 v3_length 4 72 14 112
	#@inline	115 v3_dot 5 44 65 114
	#@inline	116 trax_sqrt 5 44 55 114
	#@inline	117 v3_scale 4 74 15 112
	#@inline	118 v3_dot 4 84 17 3
	#@inline	119 v3_get 7 98 16 27
	#@inline	120 v3_get 7 104 21 27
	#@inline	121 v3_get 7 105 21 27
	#@inline	122 v3_get 7 107 12 27
	#@inline	123 v3_get 7 108 12 27
	#@inline	124 v3_get 7 109 12 27
	#@inline	125 trax_div 7 104 12 27
	#@inline	126 trax_div 7 105 12 27
	#@inline	127 v3_cross 7 191 25 26
	#@inline	128 v3_dot 7 192 13 26
	#@inline	129 tri_edge 7 201 15 26
	#@inline	130 tri_product_error 7 145 13 129
	#@inline	131 tri_product_error 7 145 39 129
	#@inline	132 tri_edge 7 202 15 26
	#@inline	133 tri_edge 7 203 15 26
	#@inline	134 tri_product_error 7 145 13 132
	#@inline	135 tri_product_error 7 145 39 132
	#@inline	136 tri_product_error 7 145 13 133
	#@inline	137 tri_product_error 7 145 39 133
	#@inline	138 tri_material 1 22 38 0
	#@inline	139 v3_load 3 28 60 20
	#@inline	140 v3_scale 1 22 17 0
	#@inline	141 write_pixel 1 24 9 0
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -888
	.loc	1 14 20
	ATOMIC_INC	$11, $zero
	.loc	2 91 44	#@in 1
	LOAD	$12, $zero, 10
	.loc	3 32 61	#@in 2
	LOAD	$13, $zero, 11
	.loc	2 92 43	#@in 5
	LOAD	$10, $zero, 12
	.loc	2 84 42	#@in 6
	LOAD	$8, $zero, 1
	.loc	2 85 42	#@in 7
	LOAD	$9, $zero, 4
	.loc	5 53 57	#@in 9
	LOAD	$f19, $12, 12
	sw	$f19, 104($sp)
	.loc	5 53 57	#@in 10
	LOAD	$14, $12, 15
	sw	$14, 108($sp)
	.loc	2 86 47	#@in 11
	LOAD	$14, $zero, 2
	sw	$14, 112($sp)
	.loc	5 53 57	#@in 12
	LOAD	$f14, $12, 18
	sw	$f14, 92($sp)
	.loc	2 87 47	#@in 13
	LOAD	$f18, $zero, 5
	sw	$f18, 96($sp)
	.loc	5 53 73	#@in 9
	LOAD	$f13, $12, 13
	sw	$f13, 84($sp)
	.loc	5 53 73	#@in 10
	LOAD	$f17, $12, 16
	sw	$f17, 88($sp)
	.loc	5 53 73	#@in 12
	LOAD	$f13, $12, 19
	sw	$f13, 80($sp)
	.loc	5 53 89	#@in 9
	LOAD	$f5, $12, 14
	sw	$f5, 72($sp)
	.loc	5 53 89	#@in 10
	LOAD	$f10, $12, 17
	sw	$f10, 76($sp)
	.loc	5 53 89	#@in 12
	LOAD	$f6, $12, 20
	sw	$f6, 68($sp)
	.loc	5 53 57	#@in 14
	LOAD	$f1, $12, 0
	sw	$f1, 48($sp)
	.loc	5 53 73	#@in 14
	LOAD	$5, $12, 1
	.loc	5 53 89	#@in 14
	LOAD	$f0, $12, 2
	.loc	2 94 50	#@in 16
	LOAD	$12, $zero, 29
	.loc	2 93 47	#@in 17
	LOAD	$4, $zero, 28
	sw	$4, 32($sp)
	.loc	5 53 57	#@in 18
	LOAD	$6, $13, 0
	sw	$6, 52($sp)
	.loc	5 53 73	#@in 18
	LOAD	$7, $13, 1
	sw	$7, 56($sp)
	.loc	5 53 89	#@in 18
	LOAD	$19, $13, 2
	sw	$19, 60($sp)
	.loc	5 53 57	#@in 19
	LOAD	$15, $10, 0
	sw	$15, 44($sp)
	.loc	5 53 73	#@in 19
	LOAD	$24, $10, 1
	sw	$24, 40($sp)
	.loc	5 53 89	#@in 19
	LOAD	$f18, $10, 2
	sw	$f18, 36($sp)
	.loc	2 90 47	#@in 21
	LOAD	$25, $zero, 9
	sw	$25, 20($sp)
	.loc	2 88 49	#@in 22
	LOAD	$3, $zero, 7
	sw	$3, 4($sp)
	.loc	6 10 17	#@in 23
	LOADIMM	$f2, 1
	.loc	1 14 40
	mul	$f21, $8, $9
	sw	$8, 116($sp)
	LOADIMM	$27, 1065353216
	LOADIMM	$9, 3
	sw	$9, 8($sp)
	LOADIMM	$14, 1045220557
	sw	$14, 12($sp)
	LOADIMM	$f6, 1061997773
	sw	$f6, 16($sp)
	LOADIMM	$3, 25
	sw	$3, 24($sp)
	LOADIMM	$f7, 0
	sw	$f7, 28($sp)
	.loc	6 10 17	#@in 23
	LOADIMM	$f8, 2139095040
	.loc	7 227 102	#@in 26
	LOADIMM	$f12, 2147483647
	LOADIMM	$f15, 1077936128
	LOADIMM	$f9, 876609538
	LOADIMM	$f16, 1073741824
	LOADIMM	$f25, 882900995
	LOADIMM	$16, 872415233
	LOADIMM	$17, 1166018560
	.loc	1 14 40
	slt	$f6, $11, $f21
	sw	$f21, 0($sp)
	.loc	7 97 12	#@in 27
	LOADIMM	$18, 2
	.loc	6 27 13	#@in 30
	negu	$f13, $f2
	sw	$f13, 64($sp)
	LOADIMM	$20, 528482304
	LOADIMM	$21, 864026625
	LOADIMM	$22, 1602224128
	.loc	3 47 13	#@in 33
	LOADIMM	$23, 226492416
	.loc	3 45 13	#@in 33
	LOADIMM	$fp, 16777216
	LOADIMM	$f20, 887095302
	LOADIMM	$f3, 1056964608
	.loc	1 14 40
	beqz	$f6, .trax_main.282
	sw	$f3, 100($sp)
.trax_main.1:
	lw	$26, 116($sp)
.trax_main.3:
	.loc	1 15 17
	div	$zero, $11, $26
	sw	$26, 116($sp)
	mfhi	$f17
	.loc	6 53 17	#@in 35
	cvt_s_w	$f17, $f17
	.loc	1 15 33
	mflo	$f10
	lw	$8, 100($sp)
	add_s	$f18, $f17, $8
	.loc	6 54 17	#@in 35
	cvt_s_w	$f10, $f10
	mul_s	$f18, $f18, $f16
	add_s	$f11, $f10, $8
	lw	$14, 112($sp)
	mul_s	$f19, $f18, $14
	mul_s	$f11, $f11, $f16
	sub_s	$7, $f19, $27
	lw	$f18, 96($sp)
	.loc	6 54 16	#@in 35
	mul_s	$f13, $f11, $f18
	lw	$10, 108($sp)
	.loc	5 25 72	#@in 36
	mul_s	$8, $10, $7
	sub_s	$f1, $f13, $27
	lw	$f17, 88($sp)
	.loc	5 25 81	#@in 36
	mul_s	$f10, $f17, $7
	lw	$f19, 104($sp)
	.loc	5 22 76	#@in 37
	add_s	$f13, $f19, $8
	lw	$f14, 92($sp)
	.loc	5 25 72	#@in 38
	mul_s	$f17, $f14, $f1
	lw	$8, 84($sp)
	.loc	5 22 87	#@in 37
	add_s	$f10, $8, $f10
	lw	$f5, 80($sp)
	.loc	5 25 81	#@in 38
	mul_s	$f11, $f5, $f1
	lw	$8, 76($sp)
	.loc	5 25 90	#@in 36
	mul_s	$f6, $8, $7
	.loc	5 22 76	#@in 39
	add_s	$6, $f13, $f17
	.loc	5 22 87	#@in 39
	add_s	$7, $f10, $f11
	lw	$f5, 72($sp)
	.loc	5 22 98	#@in 37
	add_s	$f4, $f5, $f6
	lw	$8, 68($sp)
	.loc	5 25 90	#@in 38
	mul_s	$f6, $8, $f1
	.loc	5 27 67	#@in 41
	mul_s	$f14, $6, $6
	.loc	5 27 79	#@in 41
	mul_s	$f17, $7, $7
	.loc	5 22 98	#@in 39
	add_s	$f26, $f4, $f6
	.loc	5 27 67	#@in 41
	add_s	$f7, $f14, $f17
	.loc	5 27 91	#@in 41
	mul_s	$f10, $f26, $f26
	.loc	5 27 67	#@in 41
	add_s	$f10, $f7, $f10
	FPINVSQRT	$f31, $f10
	.loc	5 25 72	#@in 42
	mul_s	$f22, $6, $f31
	.loc	5 25 81	#@in 42
	mul_s	$f23, $7, $f31
	.loc	7 94 16	#@in 43
	and_m	$f28, $f22, $f12
	.loc	7 94 37	#@in 43
	and_m	$f24, $f23, $f12
	.loc	7 95 12	#@in 43
	c_ole_s	$f24, $f28
	bc1f	.trax_main.8
	.loc	5 25 90	#@in 42
	mul_s	$f13, $f26, $f31
.trax_main.5:
	.loc	7 94 58	#@in 43
	and_m	$f13, $f13, $f12
	.loc	7 95 12	#@in 43
	c_ole_s	$f13, $f28
	bc1f	.trax_main.8.d
	mul_s	$f17, $f26, $f31
.trax_main.6:
	j	.trax_main.9
	lw	$13, 28($sp)
.trax_main.8:
	mul_s	$f17, $f26, $f31
.trax_main.8.d:
	and_m	$f17, $f17, $f12
	c_ole_s	$f17, $f24
	move	$13, $18
	movt	$13, $f2, $fcc0
.trax_main.9:
	.loc	7 96 12	#@in 43
	bne	$13, $18, .trax_main.11
	nop
.trax_main.10:
	j	.trax_main.12
	lw	$10, 28($sp)
.trax_main.11:
	addiu	$10, $13, 1
.trax_main.12:
	.loc	7 97 12	#@in 43
	bne	$10, $18, .trax_main.14
	nop
.trax_main.13:
	j	.trax_main.15
	lw	$1, 28($sp)
.trax_main.14:
	addiu	$1, $10, 1
.trax_main.15:
	.loc	7 89 59	#@in 44
	beqz	$13, .trax_main.20
	move	$9, $f22
.trax_main.17:
	.loc	7 89 75	#@in 44
	beq	$13, $f2, .trax_main.20
	move	$9, $f23
.trax_main.19:
	mul_s	$9, $f26, $f31
.trax_main.20:
	c_olt_s	$9, $zero
	move	$2, $10
	movt	$2, $1, $fcc0
	.loc	7 89 59	#@in 45
	beqz	$2, .trax_main.25
	move	$14, $f22
.trax_main.22:
	.loc	7 89 75	#@in 45
	beq	$2, $f2, .trax_main.25
	move	$14, $f23
.trax_main.24:
	mul_s	$14, $f26, $f31
.trax_main.25:
	c_olt_s	$9, $zero
	movt	$1, $10, $fcc0
	.loc	7 89 59	#@in 46
	beqz	$1, .trax_main.30
	move	$f3, $f22
.trax_main.27:
	.loc	7 89 75	#@in 46
	beq	$1, $f2, .trax_main.30
	move	$f3, $f23
.trax_main.29:
	mul_s	$f3, $f26, $f31
.trax_main.30:
	.loc	7 89 59	#@in 47
	bnez	$2, .trax_main.32.d
	xori	$10, $2, 1
.trax_main.31:
	j	.trax_main.33
	lw	$4, 48($sp)
.trax_main.32:
	xori	$10, $2, 1
.trax_main.32.d:
	move	$4, $f0
	movz	$4, $5, $10
.trax_main.33:
	.loc	7 89 59	#@in 48
	bnez	$1, .trax_main.35.d
	xori	$15, $1, 1
.trax_main.34:
	j	.trax_main.36
	lw	$6, 48($sp)
.trax_main.35:
	xori	$15, $1, 1
.trax_main.35.d:
	move	$6, $f0
	movz	$6, $5, $15
.trax_main.36:
	.loc	7 89 59	#@in 49
	bnez	$13, .trax_main.38.d
	xori	$15, $13, 1
.trax_main.37:
	j	.trax_main.39
	lw	$7, 48($sp)
.trax_main.38:
	xori	$15, $13, 1
.trax_main.38.d:
	move	$7, $f0
	movz	$7, $5, $15
.trax_main.39:
	.loc	8 48 12	#@in 50
	div_s	$f1, $14, $9
	.loc	8 48 12	#@in 51
	div_s	$19, $f3, $9
	.loc	7 262 25	#@in 52
	blez	$12, .trax_main.41
	FPINV	$f27, $9
.trax_main.40:
	lw	$9, 32($sp)
	lw	$10, 28($sp)
	move	$f29, $f8
	j	.trax_main.42
	lw	$f30, 64($sp)
.trax_main.41:
	move	$f29, $f8
	j	.trax_main.84
	lw	$f30, 64($sp)
.trax_main.42:
	.loc	7 184 46	#@in 54
	addu	$f4, $9, $13
	.loc	7 187 57	#@in 54
	LOAD	$3, $f4, 6
	.loc	7 186 57	#@in 54
	LOAD	$25, $f4, 3
	.loc	7 184 14	#@in 54
	addu	$f5, $9, $2
	.loc	7 184 30	#@in 54
	addu	$f6, $9, $1
	.loc	7 187 17	#@in 54
	LOAD	$f3, $f5, 6
	.loc	7 186 37	#@in 54
	LOAD	$f11, $f6, 3
	.loc	7 187 37	#@in 54
	LOAD	$f7, $f6, 6
	.loc	7 186 17	#@in 54
	LOAD	$24, $f5, 3
	.loc	7 197 52	#@in 54
	sub_s	$14, $3, $7
	.loc	7 196 52	#@in 54
	sub_s	$15, $25, $7
	.loc	7 197 16	#@in 54
	sub_s	$f3, $f3, $4
	.loc	7 200 21	#@in 54
	mul_s	$f10, $f1, $14
	.loc	7 196 34	#@in 54
	sub_s	$f11, $f11, $6
	.loc	7 199 43	#@in 54
	mul_s	$f13, $19, $15
	.loc	7 197 34	#@in 54
	sub_s	$f7, $f7, $6
	.loc	7 200 43	#@in 54
	mul_s	$f14, $19, $14
	.loc	7 196 16	#@in 54
	sub_s	$f17, $24, $4
	.loc	7 199 21	#@in 54
	mul_s	$f18, $f1, $15
	.loc	7 200 16	#@in 54
	sub_s	$3, $f3, $f10
	.loc	7 199 38	#@in 54
	sub_s	$24, $f11, $f13
	.loc	7 200 38	#@in 54
	sub_s	$f11, $f7, $f14
	.loc	7 199 16	#@in 54
	sub_s	$25, $f17, $f18
	.loc	7 143 15	#@in 55
	mul_s	$f10, $3, $24
	.loc	7 143 23	#@in 55
	mul_s	$f7, $f11, $25
	.loc	7 143 15	#@in 55
	sub_s	$f3, $f10, $f7
	.loc	7 144 23	#@in 55
	c_eq_s	$f3, $zero
	bc1f	.trax_main.45
	mul_s	$f13, $17, $3
.trax_main.44:
	mul_s	$f14, $17, $24
	mul_s	$f17, $17, $f11
	mul_s	$f18, $17, $25
	.loc	7 134 22	#@in 56
	sub_s	$f19, $f13, $3
	.loc	7 134 42	#@in 56
	sub_s	$8, $f14, $24
	.loc	7 134 22	#@in 57
	sub_s	$26, $f17, $f11
	.loc	7 134 42	#@in 57
	sub_s	$f21, $f18, $25
	.loc	7 134 16	#@in 56
	sub_s	$f3, $f13, $f19
	.loc	7 134 36	#@in 56
	sub_s	$8, $f14, $8
	.loc	7 134 16	#@in 57
	sub_s	$f13, $f17, $26
	.loc	7 134 36	#@in 57
	sub_s	$f19, $f18, $f21
	.loc	7 135 16	#@in 56
	sub_s	$f14, $3, $f3
	.loc	7 136 29	#@in 56
	mul_s	$26, $f3, $8
	.loc	7 135 16	#@in 57
	sub_s	$f17, $f11, $f13
	.loc	7 136 29	#@in 57
	mul_s	$f21, $f13, $f19
	.loc	7 135 29	#@in 56
	sub_s	$f18, $24, $8
	.loc	7 136 25	#@in 56
	sub_s	$26, $f10, $26
	.loc	7 136 40	#@in 56
	mul_s	$8, $f14, $8
	.loc	7 135 29	#@in 57
	sub_s	$f10, $25, $f19
	.loc	7 136 25	#@in 57
	sub_s	$f7, $f7, $f21
	.loc	7 136 40	#@in 57
	mul_s	$f21, $f17, $f19
	.loc	7 136 24	#@in 56
	sub_s	$f19, $26, $8
	.loc	7 136 51	#@in 56
	mul_s	$8, $f3, $f18
	.loc	7 136 24	#@in 57
	sub_s	$f3, $f7, $f21
	.loc	7 136 51	#@in 57
	mul_s	$f7, $f13, $f10
	.loc	7 136 12	#@in 56
	mul_s	$f18, $f14, $f18
	.loc	7 136 23	#@in 56
	sub_s	$f19, $f19, $8
	.loc	7 136 12	#@in 57
	mul_s	$f10, $f17, $f10
	.loc	7 136 23	#@in 57
	sub_s	$f7, $f3, $f7
	.loc	7 136 12	#@in 56
	sub_s	$f3, $f18, $f19
	.loc	7 136 12	#@in 57
	sub_s	$f7, $f10, $f7
	.loc	7 145 13	#@in 55
	sub_s	$f3, $f3, $f7
.trax_main.45:
	.loc	7 185 57	#@in 54
	LOAD	$f4, $f4, 0
	.loc	7 185 17	#@in 54
	LOAD	$f5, $f5, 0
	.loc	7 185 37	#@in 54
	LOAD	$f6, $f6, 0
	.loc	7 195 52	#@in 54
	sub_s	$f4, $f4, $7
	.loc	7 195 16	#@in 54
	sub_s	$f5, $f5, $4
	.loc	7 198 21	#@in 54
	mul_s	$f7, $f1, $f4
	.loc	7 195 34	#@in 54
	sub_s	$f10, $f6, $6
	.loc	7 198 43	#@in 54
	mul_s	$f13, $19, $f4
	.loc	7 198 16	#@in 54
	sub_s	$f6, $f5, $f7
	.loc	7 198 38	#@in 54
	sub_s	$f7, $f10, $f13
	.loc	7 143 15	#@in 58
	mul_s	$f13, $f6, $f11
	.loc	7 143 23	#@in 58
	mul_s	$f10, $f7, $3
	.loc	7 143 15	#@in 58
	sub_s	$f5, $f13, $f10
	.loc	7 144 23	#@in 58
	c_eq_s	$f5, $zero
	bc1f	.trax_main.48
	nop
.trax_main.47:
	mul_s	$f5, $17, $f6
	mul_s	$f14, $17, $f11
	mul_s	$f17, $17, $f7
	mul_s	$f18, $17, $3
	.loc	7 134 22	#@in 59
	sub_s	$f19, $f5, $f6
	sub_s	$8, $f14, $f11
	.loc	7 134 22	#@in 60
	sub_s	$26, $f17, $f7
	sub_s	$f21, $f18, $3
	.loc	7 134 16	#@in 59
	sub_s	$f5, $f5, $f19
	sub_s	$8, $f14, $8
	.loc	7 134 16	#@in 60
	sub_s	$f14, $f17, $26
	sub_s	$f19, $f18, $f21
	.loc	7 135 16	#@in 59
	sub_s	$f17, $f6, $f5
	.loc	7 136 29	#@in 59
	mul_s	$26, $f5, $8
	.loc	7 135 16	#@in 60
	sub_s	$f18, $f7, $f14
	.loc	7 136 29	#@in 60
	mul_s	$f21, $f14, $f19
	sub_s	$f11, $f11, $8
	.loc	7 136 25	#@in 59
	sub_s	$26, $f13, $26
	.loc	7 136 40	#@in 59
	mul_s	$8, $f17, $8
	sub_s	$f13, $3, $f19
	.loc	7 136 25	#@in 60
	sub_s	$f10, $f10, $f21
	.loc	7 136 40	#@in 60
	mul_s	$3, $f18, $f19
	.loc	7 136 24	#@in 59
	sub_s	$f19, $26, $8
	.loc	7 136 51	#@in 59
	mul_s	$8, $f5, $f11
	.loc	7 136 24	#@in 60
	sub_s	$f5, $f10, $3
	.loc	7 136 51	#@in 60
	mul_s	$f10, $f14, $f13
	.loc	7 136 12	#@in 59
	mul_s	$f17, $f17, $f11
	.loc	7 136 23	#@in 59
	sub_s	$f19, $f19, $8
	.loc	7 136 12	#@in 60
	mul_s	$f11, $f18, $f13
	.loc	7 136 23	#@in 60
	sub_s	$f5, $f5, $f10
	.loc	7 136 12	#@in 59
	sub_s	$f10, $f17, $f19
	.loc	7 136 12	#@in 60
	sub_s	$f5, $f11, $f5
	.loc	7 145 13	#@in 58
	sub_s	$f5, $f10, $f5
.trax_main.48:
	.loc	7 143 15	#@in 61
	mul_s	$f11, $25, $f7
	.loc	7 143 23	#@in 61
	mul_s	$f10, $24, $f6
	.loc	7 143 15	#@in 61
	sub_s	$3, $f11, $f10
	.loc	7 144 23	#@in 61
	c_eq_s	$3, $zero
	bc1f	.trax_main.51.d
	.loc	7 204 14	#@in 54
	c_olt_s	$f3, $zero
.trax_main.50:
	mul_s	$f13, $17, $25
	mul_s	$f14, $17, $f7
	mul_s	$3, $17, $24
	mul_s	$f17, $17, $f6
	sub_s	$f18, $f13, $25
	sub_s	$f19, $f14, $f7
	sub_s	$26, $3, $24
	sub_s	$f21, $f17, $f6
	sub_s	$f13, $f13, $f18
	sub_s	$8, $f14, $f19
	sub_s	$3, $3, $26
	sub_s	$f19, $f17, $f21
	sub_s	$f14, $25, $f13
	.loc	7 136 29	#@in 62
	mul_s	$26, $f13, $8
	sub_s	$f17, $24, $3
	.loc	7 136 29	#@in 63
	mul_s	$25, $3, $f19
	sub_s	$f18, $f7, $8
	.loc	7 136 25	#@in 62
	sub_s	$24, $f11, $26
	.loc	7 136 40	#@in 62
	mul_s	$8, $f14, $8
	sub_s	$f6, $f6, $f19
	.loc	7 136 25	#@in 63
	sub_s	$f7, $f10, $25
	.loc	7 136 40	#@in 63
	mul_s	$f10, $f17, $f19
	.loc	7 136 24	#@in 62
	sub_s	$f19, $24, $8
	.loc	7 136 51	#@in 62
	mul_s	$8, $f13, $f18
	.loc	7 136 24	#@in 63
	sub_s	$f7, $f7, $f10
	.loc	7 136 51	#@in 63
	mul_s	$f10, $3, $f6
	.loc	7 136 12	#@in 62
	mul_s	$f18, $f14, $f18
	.loc	7 136 23	#@in 62
	sub_s	$f19, $f19, $8
	.loc	7 136 12	#@in 63
	mul_s	$f6, $f17, $f6
	.loc	7 136 23	#@in 63
	sub_s	$f7, $f7, $f10
	.loc	7 136 12	#@in 62
	sub_s	$f10, $f18, $f19
	.loc	7 136 12	#@in 63
	sub_s	$f6, $f6, $f7
	.loc	7 145 13	#@in 61
	sub_s	$3, $f10, $f6
.trax_main.51:
	.loc	7 204 14	#@in 54
	c_olt_s	$f3, $zero
.trax_main.51.d:
	bc1t	.trax_main.58.d
	.loc	7 204 52	#@in 54
	c_olt_s	$zero, $f3
.trax_main.53:
	.loc	7 204 26	#@in 54
	c_olt_s	$f5, $zero
	bc1t	.trax_main.58.d
	.loc	7 204 52	#@in 54
	c_olt_s	$zero, $f3
.trax_main.55:
	.loc	7 204 38	#@in 54
	c_olt_s	$3, $zero
	bc1f	.trax_main.65.d
	.loc	7 206 17	#@in 54
	add_s	$f17, $f3, $f5
.trax_main.58:
	.loc	7 204 52	#@in 54
	c_olt_s	$zero, $f3
.trax_main.58.d:
	bc1f	.trax_main.60
	move	$8, $f8
.trax_main.59:
	lw	$14, 28($sp)
	lw	$15, 28($sp)
	j	.trax_main.78
	lw	$24, 28($sp)
.trax_main.60:
	.loc	7 204 64	#@in 54
	c_olt_s	$zero, $f5
	bc1f	.trax_main.62
	move	$8, $f8
.trax_main.61:
	lw	$14, 28($sp)
	lw	$15, 28($sp)
	j	.trax_main.78
	lw	$24, 28($sp)
.trax_main.62:
	.loc	7 204 76	#@in 54
	c_olt_s	$zero, $3
	bc1f	.trax_main.65
	move	$8, $f8
.trax_main.63:
	lw	$14, 28($sp)
	lw	$15, 28($sp)
	j	.trax_main.78
	lw	$24, 28($sp)
.trax_main.65:
	.loc	7 206 17	#@in 54
	add_s	$f17, $f3, $f5
.trax_main.65.d:
	add_s	$f6, $f17, $3
	.loc	7 207 11	#@in 54
	and_m	$f17, $f6, $f12
	.loc	7 207 24	#@in 54
	c_olt_s	$zero, $f17
	bc1t	.trax_main.67.d
	mul_s	$f19, $f27, $f4
.trax_main.66:
	move	$8, $f8
	lw	$14, 28($sp)
	lw	$15, 28($sp)
	j	.trax_main.78
	lw	$24, 28($sp)
.trax_main.67:
	mul_s	$f19, $f27, $f4
.trax_main.67.d:
	mul_s	$8, $f27, $15
	mul_s	$f18, $f3, $f19
	mul_s	$8, $f5, $8
	mul_s	$f19, $f27, $14
	add_s	$f18, $f18, $8
	mul_s	$8, $3, $f19
	.loc	7 211 16	#@in 54
	c_olt_s	$f6, $zero
	bc1f	.trax_main.70
	add_s	$f17, $f18, $8
.trax_main.68:
	.loc	7 211 29	#@in 54
	neg_s	$f17, $f17
.trax_main.70:
	.loc	7 212 16	#@in 54
	c_olt_s	$f6, $zero
	bc1f	.trax_main.73
	move	$8, $f6
.trax_main.72:
	.loc	7 212 29	#@in 54
	neg_s	$8, $f6
.trax_main.73:
	mul_s	$24, $zero, $8
	.loc	7 213 16	#@in 54
	c_olt_s	$24, $f17
	bc1t	.trax_main.75.d
	.loc	7 213 35	#@in 54
	mul_s	$8, $f29, $8
.trax_main.74:
	move	$8, $f8
	lw	$14, 28($sp)
	lw	$15, 28($sp)
	.loc	7 213 16	#@in 54
	j	.trax_main.78
	lw	$24, 28($sp)
.trax_main.75:
	.loc	7 213 35	#@in 54
	mul_s	$8, $f29, $8
.trax_main.75.d:
	c_ole_s	$f17, $8
	bc1t	.trax_main.77.d
	FPINV	$f17, $f6
.trax_main.76:
	move	$8, $f8
	lw	$14, 28($sp)
	lw	$15, 28($sp)
	j	.trax_main.78
	lw	$24, 28($sp)
.trax_main.77:
	FPINV	$f17, $f6
.trax_main.77.d:
	mul_s	$8, $f27, $f4
	mul_s	$15, $f27, $15
	mul_s	$8, $f3, $8
	mul_s	$15, $f5, $15
	mul_s	$14, $f27, $14
	add_s	$8, $8, $15
	mul_s	$14, $3, $14
	add_s	$8, $8, $14
	.loc	7 216 15	#@in 54
	mul_s	$8, $8, $f17
	.loc	7 232 12	#@in 54
	mul_s	$14, $f3, $f17
	.loc	7 233 12	#@in 54
	mul_s	$15, $f5, $f17
	.loc	7 234 12	#@in 54
	mul_s	$24, $3, $f17
.trax_main.78:
	.loc	7 265 17	#@in 52
	c_olt_s	$8, $f29
	bc1f	.trax_main.81
	nop
.trax_main.80:
	move	$f29, $8
	move	$f30, $9
.trax_main.81:
	addiu	$10, $10, 1
	.loc	7 262 25	#@in 52
	bne	$10, $12, .trax_main.42
	addiu	$9, $9, 11
.trax_main.84:
	.loc	1 19 22
	bgez	$f30, .trax_main.86
	nop
.trax_main.85:
	lw	$9, 44($sp)
	lw	$10, 12($sp)
	lw	$13, 52($sp)
	lw	$14, 40($sp)
	lw	$15, 56($sp)
	lw	$24, 60($sp)
	lw	$25, 20($sp)
	lw	$3, 24($sp)
	lw	$f6, 16($sp)
	j	.trax_main.279
	lw	$f7, 28($sp)
.trax_main.86:
	.loc	5 53 73	#@in 66
	LOAD	$7, $f30, 4
	.loc	5 53 73	#@in 67
	LOAD	$f1, $f30, 1
	.loc	5 53 89	#@in 68
	LOAD	$f29, $f30, 8
	.loc	5 53 89	#@in 67
	LOAD	$13, $f30, 2
	.loc	5 53 89	#@in 66
	LOAD	$4, $f30, 5
	.loc	5 53 73	#@in 68
	LOAD	$6, $f30, 7
	.loc	5 53 57	#@in 68
	LOAD	$19, $f30, 6
	.loc	5 53 57	#@in 67
	LOAD	$1, $f30, 0
	.loc	5 53 57	#@in 66
	LOAD	$2, $f30, 3
	.loc	5 23 87	#@in 69
	sub_s	$9, $7, $f1
	.loc	5 23 98	#@in 70
	sub_s	$10, $f29, $13
	.loc	5 23 98	#@in 69
	sub_s	$14, $4, $13
	.loc	5 23 87	#@in 70
	sub_s	$8, $6, $f1
	.loc	5 23 76	#@in 70
	sub_s	$15, $19, $1
	.loc	5 23 76	#@in 69
	sub_s	$24, $2, $1
	.loc	5 31 15	#@in 71
	mul_s	$25, $9, $10
	.loc	5 31 27	#@in 71
	mul_s	$26, $14, $8
	.loc	5 31 38	#@in 71
	mul_s	$14, $14, $15
	.loc	5 31 50	#@in 71
	mul_s	$3, $24, $10
	.loc	5 31 15	#@in 71
	sub_s	$10, $25, $26
	.loc	5 31 38	#@in 71
	sub_s	$14, $14, $3
	.loc	5 31 61	#@in 71
	mul_s	$8, $24, $8
	.loc	5 31 73	#@in 71
	mul_s	$9, $9, $15
	.loc	5 27 67	#@in 73
	mul_s	$24, $10, $10
	.loc	5 27 79	#@in 73
	mul_s	$25, $14, $14
	.loc	5 31 61	#@in 71
	sub_s	$15, $8, $9
	.loc	5 27 67	#@in 73
	add_s	$8, $24, $25
	.loc	5 27 91	#@in 73
	mul_s	$24, $15, $15
	mul_s	$9, $f26, $f31
	.loc	5 27 67	#@in 73
	add_s	$8, $8, $24
	FPINVSQRT	$8, $8
	.loc	5 25 72	#@in 74
	mul_s	$f26, $10, $8
	.loc	5 25 81	#@in 74
	mul_s	$f27, $14, $8
	.loc	5 27 67	#@in 76
	mul_s	$10, $f26, $f22
	.loc	5 27 79	#@in 76
	mul_s	$14, $f27, $f23
	.loc	5 25 90	#@in 74
	mul_s	$f31, $15, $8
	.loc	5 27 67	#@in 76
	add_s	$8, $10, $14
	.loc	5 27 91	#@in 76
	mul_s	$10, $f31, $9
	.loc	5 27 67	#@in 76
	add_s	$8, $8, $10
	.loc	3 35 81	#@in 75
	c_olt_s	$zero, $8
	bc1f	.trax_main.89.d
	.loc	7 95 12	#@in 77
	c_ole_s	$f24, $f28
.trax_main.88:
	.loc	5 26 61	#@in 78
	neg_s	$f26, $f26
	.loc	5 26 67	#@in 78
	neg_s	$f27, $f27
	.loc	5 26 73	#@in 78
	neg_s	$f31, $f31
.trax_main.89:
	.loc	7 95 12	#@in 77
	c_ole_s	$f24, $f28
.trax_main.89.d:
	bc1f	.trax_main.94
	and_m	$8, $9, $f12
.trax_main.91:
	c_ole_s	$8, $f28
	bc1f	.trax_main.94.d
	and_m	$10, $9, $f12
.trax_main.92:
	j	.trax_main.95
	lw	$f4, 28($sp)
.trax_main.94:
	and_m	$10, $9, $f12
.trax_main.94.d:
	c_ole_s	$10, $f24
	move	$f4, $18
	movt	$f4, $f2, $fcc0
.trax_main.95:
	.loc	7 96 12	#@in 77
	bne	$f4, $18, .trax_main.97
	nop
.trax_main.96:
	j	.trax_main.98
	lw	$f3, 28($sp)
.trax_main.97:
	addiu	$f3, $f4, 1
.trax_main.98:
	.loc	7 97 12	#@in 77
	bne	$f3, $18, .trax_main.100
	nop
.trax_main.99:
	j	.trax_main.101
	lw	$10, 28($sp)
.trax_main.100:
	addiu	$10, $f3, 1
.trax_main.101:
	.loc	7 89 59	#@in 79
	beqz	$f4, .trax_main.104
	move	$f24, $f22
.trax_main.103:
	xori	$26, $f4, 1
	move	$f24, $9
	movz	$f24, $f23, $26
.trax_main.104:
	c_olt_s	$f24, $zero
	move	$14, $f3
	movt	$14, $10, $fcc0
	.loc	7 89 59	#@in 80
	beqz	$14, .trax_main.107
	move	$24, $f22
.trax_main.106:
	xori	$f5, $14, 1
	move	$24, $9
	movz	$24, $f23, $f5
.trax_main.107:
	c_olt_s	$f24, $zero
	movt	$10, $f3, $fcc0
	.loc	7 89 59	#@in 81
	bnez	$10, .trax_main.109.d
	xori	$f3, $10, 1
.trax_main.108:
	j	.trax_main.110
	move	$9, $f22
.trax_main.109:
	xori	$f3, $10, 1
.trax_main.109.d:
	movz	$9, $f23, $f3
.trax_main.110:
	.loc	7 89 59	#@in 82
	bnez	$14, .trax_main.112.d
	xori	$f3, $14, 1
.trax_main.111:
	j	.trax_main.113
	lw	$3, 48($sp)
.trax_main.112:
	xori	$f3, $14, 1
.trax_main.112.d:
	move	$3, $f0
	movz	$3, $5, $f3
.trax_main.113:
	.loc	7 89 59	#@in 83
	bnez	$10, .trax_main.115.d
	xori	$f5, $10, 1
.trax_main.114:
	j	.trax_main.116
	lw	$f3, 48($sp)
.trax_main.115:
	xori	$f5, $10, 1
.trax_main.115.d:
	move	$f3, $f0
	movz	$f3, $5, $f5
.trax_main.116:
	.loc	7 89 59	#@in 84
	bnez	$f4, .trax_main.118.d
	xori	$f6, $f4, 1
.trax_main.117:
	j	.trax_main.119
	lw	$15, 48($sp)
.trax_main.118:
	xori	$f6, $f4, 1
.trax_main.118.d:
	move	$15, $f0
	movz	$15, $5, $f6
.trax_main.119:
	.loc	8 48 12	#@in 85
	div_s	$f22, $24, $f24
	.loc	8 48 12	#@in 86
	div_s	$f11, $9, $f24
	.loc	7 184 46	#@in 89
	addu	$f6, $f30, $f4
	.loc	7 187 57	#@in 89
	LOAD	$f10, $f6, 6
	.loc	7 186 57	#@in 89
	LOAD	$f5, $f6, 3
	.loc	7 184 14	#@in 89
	addu	$f7, $f30, $14
	.loc	7 184 30	#@in 89
	addu	$f23, $f30, $10
	.loc	7 187 17	#@in 89
	LOAD	$f13, $f7, 6
	.loc	7 186 37	#@in 89
	LOAD	$f17, $f23, 3
	.loc	7 187 37	#@in 89
	LOAD	$f18, $f23, 6
	.loc	7 186 17	#@in 89
	LOAD	$f4, $f7, 3
	.loc	7 197 52	#@in 89
	sub_s	$9, $f10, $15
	.loc	7 196 52	#@in 89
	sub_s	$14, $f5, $15
	.loc	7 197 16	#@in 89
	sub_s	$f14, $f13, $3
	.loc	7 196 34	#@in 89
	sub_s	$f10, $f17, $f3
	.loc	7 197 34	#@in 89
	sub_s	$f13, $f18, $f3
	.loc	7 200 21	#@in 89
	mul_s	$f18, $f22, $9
	.loc	7 199 43	#@in 89
	mul_s	$f17, $f11, $14
	.loc	7 200 43	#@in 89
	mul_s	$f19, $f11, $9
	.loc	7 196 16	#@in 89
	sub_s	$8, $f4, $3
	.loc	7 199 21	#@in 89
	mul_s	$10, $f22, $14
	.loc	7 200 16	#@in 89
	sub_s	$f4, $f14, $f18
	.loc	7 199 38	#@in 89
	sub_s	$24, $f10, $f17
	.loc	7 200 38	#@in 89
	sub_s	$f5, $f13, $f19
	.loc	7 199 16	#@in 89
	sub_s	$25, $8, $10
	.loc	7 143 15	#@in 90
	mul_s	$f13, $f4, $24
	.loc	7 143 23	#@in 90
	mul_s	$f10, $f5, $25
	.loc	7 143 15	#@in 90
	sub_s	$10, $f13, $f10
	.loc	7 144 23	#@in 90
	c_eq_s	$10, $zero
	bc1f	.trax_main.122
	mul_s	$f17, $17, $f4
.trax_main.121:
	mul_s	$f18, $17, $24
	mul_s	$f14, $17, $f5
	mul_s	$f19, $17, $25
	.loc	7 134 22	#@in 91
	sub_s	$8, $f17, $f4
	.loc	7 134 42	#@in 91
	sub_s	$26, $f18, $24
	.loc	7 134 22	#@in 92
	sub_s	$f21, $f14, $f5
	.loc	7 134 42	#@in 92
	sub_s	$f28, $f19, $25
	.loc	7 134 16	#@in 91
	sub_s	$10, $f17, $8
	.loc	7 134 36	#@in 91
	sub_s	$8, $f18, $26
	.loc	7 134 16	#@in 92
	sub_s	$f14, $f14, $f21
	.loc	7 134 36	#@in 92
	sub_s	$f28, $f19, $f28
	.loc	7 135 16	#@in 91
	sub_s	$f17, $f4, $10
	.loc	7 136 29	#@in 91
	mul_s	$26, $10, $8
	.loc	7 135 16	#@in 92
	sub_s	$f18, $f5, $f14
	.loc	7 136 29	#@in 92
	mul_s	$f21, $f14, $f28
	.loc	7 135 29	#@in 91
	sub_s	$f19, $24, $8
	.loc	7 136 25	#@in 91
	sub_s	$26, $f13, $26
	.loc	7 136 40	#@in 91
	mul_s	$8, $f17, $8
	.loc	7 135 29	#@in 92
	sub_s	$f13, $25, $f28
	.loc	7 136 25	#@in 92
	sub_s	$f10, $f10, $f21
	.loc	7 136 40	#@in 92
	mul_s	$f21, $f18, $f28
	.loc	7 136 24	#@in 91
	sub_s	$8, $26, $8
	.loc	7 136 51	#@in 91
	mul_s	$26, $10, $f19
	.loc	7 136 24	#@in 92
	sub_s	$10, $f10, $f21
	.loc	7 136 51	#@in 92
	mul_s	$f14, $f14, $f13
	.loc	7 136 12	#@in 91
	mul_s	$f10, $f17, $f19
	.loc	7 136 23	#@in 91
	sub_s	$8, $8, $26
	.loc	7 136 12	#@in 92
	mul_s	$f17, $f18, $f13
	.loc	7 136 23	#@in 92
	sub_s	$f18, $10, $f14
	.loc	7 136 12	#@in 91
	sub_s	$f19, $f10, $8
	.loc	7 136 12	#@in 92
	sub_s	$f17, $f17, $f18
	.loc	7 145 13	#@in 90
	sub_s	$10, $f19, $f17
.trax_main.122:
	.loc	7 185 57	#@in 89
	LOAD	$f14, $f6, 0
	.loc	7 185 17	#@in 89
	LOAD	$f17, $f7, 0
	.loc	7 185 37	#@in 89
	LOAD	$f13, $f23, 0
	.loc	7 195 52	#@in 89
	sub_s	$15, $f14, $15
	.loc	7 195 16	#@in 89
	sub_s	$f17, $f17, $3
	.loc	7 198 21	#@in 89
	mul_s	$f18, $f22, $15
	.loc	7 195 34	#@in 89
	sub_s	$f13, $f13, $f3
	.loc	7 198 43	#@in 89
	mul_s	$f14, $f11, $15
	.loc	7 198 16	#@in 89
	sub_s	$3, $f17, $f18
	.loc	7 198 38	#@in 89
	sub_s	$f6, $f13, $f14
	.loc	7 143 15	#@in 93
	mul_s	$f10, $3, $f5
	.loc	7 143 23	#@in 93
	mul_s	$f7, $f6, $f4
	.loc	7 143 15	#@in 93
	sub_s	$f3, $f10, $f7
	.loc	7 144 23	#@in 93
	c_eq_s	$f3, $zero
	bc1f	.trax_main.125
	mul_s	$f18, $17, $3
.trax_main.124:
	mul_s	$f17, $17, $f5
	mul_s	$f11, $17, $f6
	mul_s	$f13, $17, $f4
	.loc	7 134 22	#@in 94
	sub_s	$8, $f18, $3
	sub_s	$26, $f17, $f5
	.loc	7 134 22	#@in 95
	sub_s	$f14, $f11, $f6
	sub_s	$f19, $f13, $f4
	.loc	7 134 16	#@in 94
	sub_s	$f3, $f18, $8
	sub_s	$8, $f17, $26
	.loc	7 134 16	#@in 95
	sub_s	$f11, $f11, $f14
	sub_s	$f17, $f13, $f19
	.loc	7 135 16	#@in 94
	sub_s	$f13, $3, $f3
	.loc	7 136 29	#@in 94
	mul_s	$26, $f3, $8
	.loc	7 135 16	#@in 95
	sub_s	$f14, $f6, $f11
	.loc	7 136 29	#@in 95
	mul_s	$f18, $f11, $f17
	sub_s	$f5, $f5, $8
	.loc	7 136 25	#@in 94
	sub_s	$26, $f10, $26
	.loc	7 136 40	#@in 94
	mul_s	$8, $f13, $8
	sub_s	$f10, $f4, $f17
	.loc	7 136 25	#@in 95
	sub_s	$f18, $f7, $f18
	.loc	7 136 40	#@in 95
	mul_s	$f17, $f14, $f17
	.loc	7 136 24	#@in 94
	sub_s	$8, $26, $8
	.loc	7 136 51	#@in 94
	mul_s	$26, $f3, $f5
	.loc	7 136 24	#@in 95
	sub_s	$f17, $f18, $f17
	.loc	7 136 51	#@in 95
	mul_s	$f18, $f11, $f10
	.loc	7 136 12	#@in 94
	mul_s	$f3, $f13, $f5
	.loc	7 136 23	#@in 94
	sub_s	$8, $8, $26
	.loc	7 136 12	#@in 95
	mul_s	$f14, $f14, $f10
	.loc	7 136 23	#@in 95
	sub_s	$f17, $f17, $f18
	.loc	7 136 12	#@in 94
	sub_s	$f18, $f3, $8
	.loc	7 136 12	#@in 95
	sub_s	$f17, $f14, $f17
	.loc	7 145 13	#@in 93
	sub_s	$f3, $f18, $f17
.trax_main.125:
	.loc	7 143 15	#@in 96
	mul_s	$f10, $25, $f6
	.loc	7 143 23	#@in 96
	mul_s	$f5, $24, $3
	.loc	7 143 15	#@in 96
	sub_s	$f4, $f10, $f5
	.loc	7 144 23	#@in 96
	c_eq_s	$f4, $zero
	bc1f	.trax_main.128.d
	.loc	7 204 14	#@in 89
	c_olt_s	$10, $zero
.trax_main.127:
	mul_s	$f19, $17, $25
	mul_s	$f17, $17, $f6
	mul_s	$f7, $17, $24
	mul_s	$f11, $17, $3
	sub_s	$8, $f19, $25
	sub_s	$26, $f17, $f6
	sub_s	$f13, $f7, $24
	sub_s	$f14, $f11, $3
	sub_s	$f4, $f19, $8
	sub_s	$8, $f17, $26
	sub_s	$f7, $f7, $f13
	sub_s	$f13, $f11, $f14
	sub_s	$25, $25, $f4
	.loc	7 136 29	#@in 97
	mul_s	$26, $f4, $8
	sub_s	$f11, $24, $f7
	.loc	7 136 29	#@in 98
	mul_s	$f14, $f7, $f13
	sub_s	$24, $f6, $8
	.loc	7 136 25	#@in 97
	sub_s	$26, $f10, $26
	.loc	7 136 40	#@in 97
	mul_s	$8, $25, $8
	sub_s	$f10, $3, $f13
	.loc	7 136 25	#@in 98
	sub_s	$f14, $f5, $f14
	.loc	7 136 40	#@in 98
	mul_s	$f13, $f11, $f13
	.loc	7 136 24	#@in 97
	sub_s	$8, $26, $8
	.loc	7 136 51	#@in 97
	mul_s	$26, $f4, $24
	.loc	7 136 24	#@in 98
	sub_s	$f13, $f14, $f13
	.loc	7 136 51	#@in 98
	mul_s	$f14, $f7, $f10
	.loc	7 136 12	#@in 97
	mul_s	$24, $25, $24
	.loc	7 136 23	#@in 97
	sub_s	$8, $8, $26
	.loc	7 136 12	#@in 98
	mul_s	$f17, $f11, $f10
	.loc	7 136 23	#@in 98
	sub_s	$f18, $f13, $f14
	.loc	7 136 12	#@in 97
	sub_s	$f13, $24, $8
	.loc	7 136 12	#@in 98
	sub_s	$f17, $f17, $f18
	.loc	7 145 13	#@in 96
	sub_s	$f4, $f13, $f17
.trax_main.128:
	.loc	7 204 14	#@in 89
	c_olt_s	$10, $zero
.trax_main.128.d:
	bc1t	.trax_main.135.d
	.loc	7 204 52	#@in 89
	c_olt_s	$zero, $10
.trax_main.130:
	.loc	7 204 26	#@in 89
	c_olt_s	$f3, $zero
	bc1t	.trax_main.135.d
	.loc	7 204 52	#@in 89
	c_olt_s	$zero, $10
.trax_main.132:
	.loc	7 204 38	#@in 89
	c_olt_s	$f4, $zero
	bc1f	.trax_main.142.d
	.loc	7 206 17	#@in 89
	add_s	$8, $10, $f3
.trax_main.135:
	.loc	7 204 52	#@in 89
	c_olt_s	$zero, $10
.trax_main.135.d:
	bc1f	.trax_main.137.d
	.loc	7 204 64	#@in 89
	c_olt_s	$zero, $f3
.trax_main.136:
	lw	$f6, 28($sp)
	lw	$f10, 28($sp)
	move	$f11, $f8
	.loc	7 204 52	#@in 89
	j	.trax_main.155
	lw	$f13, 28($sp)
.trax_main.137:
	.loc	7 204 64	#@in 89
	c_olt_s	$zero, $f3
.trax_main.137.d:
	bc1f	.trax_main.139.d
	.loc	7 204 76	#@in 89
	c_olt_s	$zero, $f4
.trax_main.138:
	lw	$f6, 28($sp)
	lw	$f10, 28($sp)
	move	$f11, $f8
	.loc	7 204 64	#@in 89
	j	.trax_main.155
	lw	$f13, 28($sp)
.trax_main.139:
	.loc	7 204 76	#@in 89
	c_olt_s	$zero, $f4
.trax_main.139.d:
	bc1f	.trax_main.142.d
	.loc	7 206 17	#@in 89
	add_s	$8, $10, $f3
.trax_main.140:
	lw	$f6, 28($sp)
	lw	$f10, 28($sp)
	move	$f11, $f8
	.loc	7 204 76	#@in 89
	j	.trax_main.155
	lw	$f13, 28($sp)
.trax_main.142:
	.loc	7 206 17	#@in 89
	add_s	$8, $10, $f3
.trax_main.142.d:
	add_s	$f5, $8, $f4
	.loc	7 207 11	#@in 89
	and_m	$8, $f5, $f12
	.loc	7 207 24	#@in 89
	c_olt_s	$zero, $8
	bc1t	.trax_main.144.d
	FPINV	$8, $f24
.trax_main.143:
	lw	$f6, 28($sp)
	lw	$f10, 28($sp)
	move	$f11, $f8
	j	.trax_main.155
	lw	$f13, 28($sp)
.trax_main.144:
	FPINV	$8, $f24
.trax_main.144.d:
	mul_s	$24, $8, $15
	mul_s	$25, $8, $14
	mul_s	$24, $10, $24
	mul_s	$25, $f3, $25
	mul_s	$8, $8, $9
	add_s	$24, $24, $25
	mul_s	$8, $f4, $8
	.loc	7 211 16	#@in 89
	c_olt_s	$f5, $zero
	bc1f	.trax_main.147
	add_s	$24, $24, $8
.trax_main.145:
	.loc	7 211 29	#@in 89
	neg_s	$24, $24
.trax_main.147:
	.loc	7 212 16	#@in 89
	c_olt_s	$f5, $zero
	bc1f	.trax_main.150
	move	$25, $f5
.trax_main.149:
	.loc	7 212 29	#@in 89
	neg_s	$25, $f5
.trax_main.150:
	mul_s	$8, $zero, $25
	.loc	7 213 16	#@in 89
	c_olt_s	$8, $24
	bc1t	.trax_main.152.d
	mul_s	$8, $f8, $25
.trax_main.151:
	lw	$f6, 28($sp)
	lw	$f10, 28($sp)
	move	$f11, $f8
	j	.trax_main.155
	lw	$f13, 28($sp)
.trax_main.152:
	mul_s	$8, $f8, $25
.trax_main.152.d:
	.loc	7 213 35	#@in 89
	c_ole_s	$24, $8
	bc1t	.trax_main.154.d
	FPINV	$8, $f24
.trax_main.153:
	lw	$f6, 28($sp)
	lw	$f10, 28($sp)
	move	$f11, $f8
	j	.trax_main.155
	lw	$f13, 28($sp)
.trax_main.154:
	FPINV	$8, $f24
.trax_main.154.d:
	FPINV	$24, $f5
	mul_s	$15, $8, $15
	mul_s	$25, $8, $14
	mul_s	$14, $10, $15
	mul_s	$15, $f3, $25
	mul_s	$9, $8, $9
	add_s	$8, $14, $15
	mul_s	$9, $f4, $9
	.loc	7 232 12	#@in 89
	mul_s	$f6, $10, $24
	add_s	$8, $8, $9
	.loc	7 233 12	#@in 89
	mul_s	$f10, $f3, $24
	.loc	7 216 15	#@in 89
	mul_s	$f11, $8, $24
	.loc	7 234 12	#@in 89
	mul_s	$f13, $f4, $24
.trax_main.155:
	.loc	5 25 72	#@in 99
	mul_s	$f3, $1, $f6
	.loc	5 25 72	#@in 100
	mul_s	$f5, $2, $f10
	.loc	5 25 81	#@in 99
	mul_s	$10, $f1, $f6
	.loc	5 25 81	#@in 100
	mul_s	$24, $7, $f10
	.loc	3 81 31	#@in 31
	and_m	$8, $f3, $f12
	.loc	3 81 45	#@in 31
	and_m	$14, $f5, $f12
	.loc	5 25 72	#@in 101
	mul_s	$f11, $19, $f13
	.loc	3 82 31	#@in 31
	and_m	$1, $10, $f12
	.loc	3 82 45	#@in 31
	and_m	$26, $24, $f12
	.loc	5 25 81	#@in 101
	mul_s	$25, $6, $f13
	.loc	5 25 90	#@in 99
	mul_s	$9, $13, $f6
	.loc	5 25 90	#@in 100
	mul_s	$13, $4, $f10
	.loc	3 81 31	#@in 31
	add_s	$15, $8, $14
	.loc	3 82 31	#@in 31
	add_s	$8, $1, $26
	.loc	3 81 59	#@in 31
	and_m	$26, $f11, $f12
	.loc	3 82 59	#@in 31
	and_m	$1, $25, $f12
	.loc	3 83 31	#@in 31
	and_m	$2, $9, $f12
	.loc	3 83 45	#@in 31
	and_m	$3, $13, $f12
	.loc	5 25 90	#@in 101
	mul_s	$14, $f29, $f13
	.loc	3 81 31	#@in 31
	add_s	$15, $15, $26
	.loc	3 82 31	#@in 31
	add_s	$8, $8, $1
	.loc	3 83 31	#@in 31
	add_s	$1, $2, $3
	.loc	3 83 59	#@in 31
	and_m	$2, $14, $f12
	mul_s	$26, $f20, $15
	mul_s	$15, $f20, $8
	.loc	3 83 31	#@in 31
	add_s	$8, $1, $2
	.loc	3 84 15	#@in 31
	and_m	$1, $f26, $f12
	.loc	3 84 33	#@in 31
	and_m	$2, $f27, $f12
	.loc	3 84 15	#@in 31
	mul_s	$26, $1, $26
	.loc	3 84 33	#@in 31
	mul_s	$15, $2, $15
	mul_s	$8, $f20, $8
	.loc	3 84 51	#@in 31
	and_m	$1, $f31, $f12
	.loc	3 84 15	#@in 31
	add_s	$15, $26, $15
	.loc	3 84 51	#@in 31
	mul_s	$8, $1, $8
	add_s	$26, $f3, $f5
	.loc	3 84 15	#@in 31
	add_s	$15, $15, $8
	add_s	$26, $26, $f11
	.loc	3 85 33	#@in 31
	mul_s	$8, $15, $f26
	.loc	3 60 12	#@in 102
	c_olt_s	$zero, $8
	bc1f	.trax_main.161
	add_s	$f22, $26, $8
.trax_main.156:
	.loc	3 44 15	#@in 103
	and_m	$8, $f22, $f12
	.loc	3 45 13	#@in 103
	c_olt_s	$8, $fp
	bc1f	.trax_main.158.d
	.loc	3 47 13	#@in 103
	c_olt_s	$8, $23
.trax_main.157:
	.loc	3 46 16	#@in 103
	j	.trax_main.169
	add_s	$f22, $f22, $f2
.trax_main.158:
	.loc	3 47 13	#@in 103
	c_olt_s	$8, $23
.trax_main.158.d:
	bc1f	.trax_main.160.d
	mul_s	$8, $8, $21
.trax_main.159:
	mul_s	$8, $f22, $22
	.loc	3 49 21	#@in 103
	and_m	$26, $8, $f12
	mul_s	$26, $26, $21
	.loc	3 49 17	#@in 103
	add_s	$8, $8, $26
	.loc	3 49 16	#@in 103
	j	.trax_main.169
	mul_s	$f22, $8, $20
.trax_main.160:
	mul_s	$8, $8, $21
.trax_main.160.d:
	.loc	3 51 12	#@in 103
	j	.trax_main.169
	add_s	$f22, $f22, $8
.trax_main.161:
	.loc	3 60 45	#@in 102
	c_olt_s	$8, $zero
	bc1f	.trax_main.169
	.loc	3 54 70	#@in 104
	neg_s	$26, $f22
.trax_main.162:
	.loc	3 44 15	#@in 105
	and_m	$1, $26, $f12
	.loc	3 45 13	#@in 105
	c_olt_s	$1, $fp
	bc1t	.trax_main.167
	add_s	$f10, $26, $f2
.trax_main.164:
	.loc	3 47 13	#@in 105
	c_olt_s	$1, $23
	bc1f	.trax_main.166.d
	mul_s	$f1, $1, $21
.trax_main.165:
	mul_s	$26, $26, $22
	.loc	3 49 21	#@in 105
	and_m	$2, $26, $f12
	mul_s	$2, $2, $21
	.loc	3 49 17	#@in 105
	add_s	$1, $26, $2
	.loc	3 49 16	#@in 105
	j	.trax_main.167
	mul_s	$f10, $1, $20
.trax_main.166:
	mul_s	$f1, $1, $21
.trax_main.166.d:
	.loc	3 51 12	#@in 105
	add_s	$f10, $26, $f1
.trax_main.167:
	.loc	3 54 55	#@in 104
	neg_s	$f22, $f10
.trax_main.169:
	add_s	$26, $10, $24
	.loc	3 85 61	#@in 31
	mul_s	$24, $15, $f27
	add_s	$25, $26, $25
	.loc	3 60 12	#@in 106
	c_olt_s	$zero, $24
	bc1f	.trax_main.175
	add_s	$10, $25, $24
.trax_main.170:
	.loc	3 44 15	#@in 107
	and_m	$8, $10, $f12
	.loc	3 45 13	#@in 107
	c_olt_s	$8, $fp
	bc1f	.trax_main.172.d
	.loc	3 47 13	#@in 107
	c_olt_s	$8, $23
.trax_main.171:
	.loc	3 46 16	#@in 107
	j	.trax_main.183
	add_s	$10, $10, $f2
.trax_main.172:
	.loc	3 47 13	#@in 107
	c_olt_s	$8, $23
.trax_main.172.d:
	bc1f	.trax_main.174.d
	mul_s	$24, $8, $21
.trax_main.173:
	mul_s	$8, $10, $22
	.loc	3 49 21	#@in 107
	and_m	$10, $8, $f12
	mul_s	$10, $10, $21
	.loc	3 49 17	#@in 107
	add_s	$8, $8, $10
	.loc	3 49 16	#@in 107
	j	.trax_main.183
	mul_s	$10, $8, $20
.trax_main.174:
	mul_s	$24, $8, $21
.trax_main.174.d:
	.loc	3 51 12	#@in 107
	j	.trax_main.183
	add_s	$10, $10, $24
.trax_main.175:
	.loc	3 60 45	#@in 106
	c_olt_s	$24, $zero
	bc1f	.trax_main.183
	.loc	3 54 70	#@in 108
	neg_s	$1, $10
.trax_main.176:
	.loc	3 44 15	#@in 109
	and_m	$f3, $1, $f12
	.loc	3 45 13	#@in 109
	c_olt_s	$f3, $fp
	bc1t	.trax_main.181
	add_s	$24, $1, $f2
.trax_main.178:
	.loc	3 47 13	#@in 109
	c_olt_s	$f3, $23
	bc1f	.trax_main.180.d
	mul_s	$f13, $f3, $21
.trax_main.179:
	mul_s	$f3, $1, $22
	.loc	3 49 21	#@in 109
	and_m	$f5, $f3, $f12
	mul_s	$f5, $f5, $21
	.loc	3 49 17	#@in 109
	add_s	$f4, $f3, $f5
	.loc	3 49 16	#@in 109
	j	.trax_main.181
	mul_s	$24, $f4, $20
.trax_main.180:
	mul_s	$f13, $f3, $21
.trax_main.180.d:
	.loc	3 51 12	#@in 109
	add_s	$24, $1, $f13
.trax_main.181:
	.loc	3 54 55	#@in 108
	neg_s	$10, $24
.trax_main.183:
	add_s	$2, $9, $13
	.loc	3 85 89	#@in 31
	mul_s	$1, $15, $f31
	add_s	$3, $2, $14
	.loc	3 60 12	#@in 32
	c_olt_s	$zero, $1
	bc1f	.trax_main.189
	add_s	$6, $3, $1
.trax_main.184:
	.loc	3 44 15	#@in 33
	and_m	$13, $6, $f12
	.loc	3 45 13	#@in 33
	c_olt_s	$13, $fp
	bc1f	.trax_main.186.d
	.loc	3 47 13	#@in 33
	c_olt_s	$13, $23
.trax_main.185:
	add_s	$6, $6, $f2
	.loc	3 46 16	#@in 33
	j	.trax_main.197
	lw	$9, 44($sp)
.trax_main.186:
	.loc	3 47 13	#@in 33
	c_olt_s	$13, $23
.trax_main.186.d:
	bc1f	.trax_main.188
	mul_s	$8, $6, $22
.trax_main.187:
	.loc	3 49 21	#@in 33
	and_m	$13, $8, $f12
	mul_s	$13, $13, $21
	.loc	3 49 17	#@in 33
	add_s	$9, $8, $13
	mul_s	$6, $9, $20
	.loc	3 49 16	#@in 33
	j	.trax_main.197
	lw	$9, 44($sp)
.trax_main.188:
	mul_s	$1, $13, $21
	.loc	3 51 12	#@in 33
	add_s	$6, $6, $1
	j	.trax_main.197
	lw	$9, 44($sp)
.trax_main.189:
	.loc	3 60 45	#@in 32
	c_olt_s	$1, $zero
	bc1f	.trax_main.196
	.loc	3 54 70	#@in 110
	neg_s	$f3, $6
.trax_main.190:
	.loc	3 44 15	#@in 111
	and_m	$f13, $f3, $f12
	.loc	3 45 13	#@in 111
	c_olt_s	$f13, $fp
	bc1t	.trax_main.195
	add_s	$8, $f3, $f2
.trax_main.192:
	.loc	3 47 13	#@in 111
	c_olt_s	$f13, $23
	bc1f	.trax_main.194.d
	mul_s	$8, $f13, $21
.trax_main.193:
	mul_s	$f13, $f3, $22
	.loc	3 49 21	#@in 111
	and_m	$f17, $f13, $f12
	mul_s	$f17, $f17, $21
	.loc	3 49 17	#@in 111
	add_s	$f14, $f13, $f17
	.loc	3 49 16	#@in 111
	j	.trax_main.195
	mul_s	$8, $f14, $20
.trax_main.194:
	mul_s	$8, $f13, $21
.trax_main.194.d:
	.loc	3 51 12	#@in 111
	add_s	$8, $f3, $8
.trax_main.195:
	.loc	3 54 55	#@in 110
	neg_s	$6, $8
	.loc	3 60 45	#@in 32
	j	.trax_main.197
	lw	$9, 44($sp)
.trax_main.196:
	lw	$9, 44($sp)
.trax_main.197:
	.loc	5 23 76	#@in 113
	sub_s	$3, $9, $f22
	lw	$14, 40($sp)
	.loc	5 23 87	#@in 113
	sub_s	$4, $14, $10
	.loc	5 27 67	#@in 115
	mul_s	$f3, $3, $3
	.loc	5 27 79	#@in 115
	mul_s	$f4, $4, $4
	lw	$8, 36($sp)
	.loc	5 23 98	#@in 113
	sub_s	$2, $8, $6
	.loc	5 27 67	#@in 115
	add_s	$f3, $f3, $f4
	.loc	5 27 91	#@in 115
	mul_s	$f4, $2, $2
	.loc	5 27 67	#@in 115
	add_s	$f3, $f3, $f4
	FPINVSQRT	$7, $f3
	.loc	8 58 12	#@in 116
	FPSQRT	$f23, $f3
	.loc	5 25 72	#@in 117
	mul_s	$15, $3, $7
	.loc	5 25 81	#@in 117
	mul_s	$24, $4, $7
	.loc	5 27 67	#@in 118
	mul_s	$f4, $f26, $15
	.loc	5 27 79	#@in 118
	mul_s	$f6, $f27, $24
	.loc	5 25 90	#@in 117
	mul_s	$f1, $2, $7
	.loc	5 27 67	#@in 118
	add_s	$f3, $f4, $f6
	.loc	5 27 91	#@in 118
	mul_s	$f5, $f31, $f1
	.loc	5 27 67	#@in 118
	add_s	$f24, $f3, $f5
	.loc	4 85 16	#@in 3
	c_ole_s	$f24, $zero
	bc1f	.trax_main.199.d
	.loc	7 94 16	#@in 27
	and_m	$f6, $15, $f12
.trax_main.198:
	lw	$f7, 28($sp)
	.loc	4 85 16	#@in 3
	j	.trax_main.278
	lw	$f24, 28($sp)
.trax_main.199:
	.loc	7 94 16	#@in 27
	and_m	$f6, $15, $f12
.trax_main.199.d:
	.loc	7 94 37	#@in 27
	and_m	$f5, $24, $f12
	.loc	7 95 12	#@in 27
	c_ole_s	$f5, $f6
	bc1f	.trax_main.204
	.loc	7 94 58	#@in 27
	and_m	$f11, $f1, $f12
.trax_main.201:
	.loc	7 95 12	#@in 27
	c_ole_s	$f11, $f6
	bc1f	.trax_main.204.d
	and_m	$f13, $f1, $f12
.trax_main.202:
	j	.trax_main.205
	lw	$f26, 28($sp)
.trax_main.204:
	and_m	$f13, $f1, $f12
.trax_main.204.d:
	c_ole_s	$f13, $f5
	move	$f26, $18
	movt	$f26, $f2, $fcc0
.trax_main.205:
	.loc	7 96 12	#@in 27
	bne	$f26, $18, .trax_main.207
	nop
.trax_main.206:
	j	.trax_main.208
	lw	$1, 28($sp)
.trax_main.207:
	addiu	$1, $f26, 1
.trax_main.208:
	.loc	7 97 12	#@in 27
	bne	$1, $18, .trax_main.210
	nop
.trax_main.209:
	j	.trax_main.211
	lw	$13, 28($sp)
.trax_main.210:
	addiu	$13, $1, 1
.trax_main.211:
	.loc	7 89 59	#@in 119
	beqz	$f26, .trax_main.214
	move	$25, $15
.trax_main.213:
	xori	$8, $f26, 1
	move	$25, $f1
	movz	$25, $24, $8
.trax_main.214:
	c_olt_s	$25, $zero
	move	$4, $1
	movt	$4, $13, $fcc0
	.loc	7 89 59	#@in 120
	beqz	$4, .trax_main.217
	move	$3, $15
.trax_main.216:
	xori	$8, $4, 1
	move	$3, $f1
	movz	$3, $24, $8
.trax_main.217:
	c_olt_s	$25, $zero
	movt	$13, $1, $fcc0
	.loc	7 89 59	#@in 121
	bnez	$13, .trax_main.219.d
	xori	$8, $13, 1
.trax_main.218:
	j	.trax_main.220
	move	$f1, $15
.trax_main.219:
	xori	$8, $13, 1
.trax_main.219.d:
	movz	$f1, $24, $8
.trax_main.220:
	.loc	7 89 59	#@in 122
	beqz	$4, .trax_main.223
	move	$1, $f22
.trax_main.222:
	xori	$8, $4, 1
	move	$1, $6
	movz	$1, $10, $8
.trax_main.223:
	.loc	7 89 59	#@in 123
	beqz	$13, .trax_main.226
	move	$2, $f22
.trax_main.225:
	xori	$8, $13, 1
	move	$2, $6
	movz	$2, $10, $8
.trax_main.226:
	.loc	7 89 59	#@in 124
	beqz	$f26, .trax_main.229
	xori	$8, $f26, 1
.trax_main.228:
	movz	$6, $10, $8
	move	$f22, $6
.trax_main.229:
	.loc	8 48 12	#@in 125
	div_s	$6, $3, $25
	.loc	8 48 12	#@in 126
	div_s	$7, $f1, $25
	.loc	4 55 25	#@in 23
	blez	$12, .trax_main.231
	FPINV	$f1, $25
.trax_main.230:
	lw	$19, 32($sp)
	j	.trax_main.232
	lw	$f27, 28($sp)
.trax_main.231:
	lw	$8, 28($sp)
	j	.trax_main.277
	lw	$f7, 28($sp)
.trax_main.232:
	.loc	7 184 30	#@in 26
	addu	$3, $19, $13
	.loc	7 184 46	#@in 26
	addu	$15, $19, $f26
	.loc	7 184 14	#@in 26
	addu	$8, $19, $4
	.loc	7 187 37	#@in 26
	LOAD	$10, $3, 6
	.loc	7 185 37	#@in 26
	LOAD	$25, $3, 0
	.loc	7 186 57	#@in 26
	LOAD	$f5, $15, 3
	.loc	7 185 57	#@in 26
	LOAD	$24, $15, 0
	.loc	7 187 57	#@in 26
	LOAD	$15, $15, 6
	.loc	7 186 37	#@in 26
	LOAD	$f4, $3, 3
	.loc	7 186 17	#@in 26
	LOAD	$f3, $8, 3
	.loc	7 185 17	#@in 26
	LOAD	$3, $8, 0
	.loc	7 187 17	#@in 26
	LOAD	$f6, $8, 6
	.loc	7 191 48	#@in 26
	sub_s	$f7, $10, $25
	.loc	7 191 96	#@in 26
	sub_s	$f11, $f5, $24
	.loc	7 191 59	#@in 26
	sub_s	$f14, $15, $24
	.loc	7 191 85	#@in 26
	sub_s	$8, $f4, $25
	.loc	7 191 74	#@in 26
	sub_s	$f10, $f3, $3
	.loc	7 191 37	#@in 26
	sub_s	$f13, $f6, $3
	.loc	5 31 15	#@in 127
	mul_s	$f18, $f7, $f11
	.loc	5 31 27	#@in 127
	mul_s	$f19, $f14, $8
	.loc	5 31 38	#@in 127
	mul_s	$26, $f14, $f10
	.loc	5 31 50	#@in 127
	mul_s	$f14, $f13, $f11
	.loc	5 31 15	#@in 127
	sub_s	$f11, $f18, $f19
	.loc	5 31 38	#@in 127
	sub_s	$26, $26, $f14
	.loc	5 31 61	#@in 127
	mul_s	$f13, $f13, $8
	.loc	5 31 73	#@in 127
	mul_s	$f10, $f7, $f10
	.loc	5 27 67	#@in 128
	mul_s	$f7, $f11, $f11
	.loc	5 27 79	#@in 128
	mul_s	$f11, $26, $26
	.loc	5 31 61	#@in 127
	sub_s	$26, $f13, $f10
	.loc	5 27 67	#@in 128
	add_s	$f7, $f7, $f11
	.loc	5 27 91	#@in 128
	mul_s	$26, $26, $26
	.loc	5 27 67	#@in 128
	add_s	$26, $f7, $26
	.loc	7 192 29	#@in 26
	c_eq_s	$26, $zero
	bc1t	.trax_main.274
	.loc	7 197 52	#@in 26
	sub_s	$15, $15, $f22
.trax_main.234:
	.loc	7 196 52	#@in 26
	sub_s	$f28, $f5, $f22
	.loc	7 197 16	#@in 26
	sub_s	$f5, $f6, $1
	.loc	7 200 21	#@in 26
	mul_s	$f6, $6, $15
	.loc	7 196 34	#@in 26
	sub_s	$f4, $f4, $2
	.loc	7 199 43	#@in 26
	mul_s	$f7, $7, $f28
	.loc	7 197 34	#@in 26
	sub_s	$f10, $10, $2
	.loc	7 200 43	#@in 26
	mul_s	$26, $7, $15
	.loc	7 196 16	#@in 26
	sub_s	$f3, $f3, $1
	.loc	7 199 21	#@in 26
	mul_s	$f13, $6, $f28
	.loc	7 200 16	#@in 26
	sub_s	$10, $f5, $f6
	.loc	7 199 38	#@in 26
	sub_s	$f11, $f4, $f7
	.loc	7 200 38	#@in 26
	sub_s	$f31, $f10, $26
	.loc	7 199 16	#@in 26
	sub_s	$f29, $f3, $f13
	.loc	7 143 15	#@in 129
	mul_s	$f5, $10, $f11
	.loc	7 143 23	#@in 129
	mul_s	$f4, $f31, $f29
	.loc	7 143 15	#@in 129
	sub_s	$f3, $f5, $f4
	.loc	7 144 23	#@in 129
	c_eq_s	$f3, $zero
	bc1f	.trax_main.237
	nop
.trax_main.236:
	mul_s	$f3, $17, $10
	mul_s	$f6, $17, $f11
	mul_s	$8, $17, $f31
	mul_s	$f7, $17, $f29
	.loc	7 134 22	#@in 130
	sub_s	$f10, $f3, $10
	.loc	7 134 42	#@in 130
	sub_s	$f13, $f6, $f11
	.loc	7 134 22	#@in 131
	sub_s	$26, $8, $f31
	.loc	7 134 42	#@in 131
	sub_s	$f14, $f7, $f29
	.loc	7 134 16	#@in 130
	sub_s	$f3, $f3, $f10
	.loc	7 134 36	#@in 130
	sub_s	$f18, $f6, $f13
	.loc	7 134 16	#@in 131
	sub_s	$f6, $8, $26
	.loc	7 134 36	#@in 131
	sub_s	$f14, $f7, $f14
	.loc	7 135 16	#@in 130
	sub_s	$f7, $10, $f3
	.loc	7 136 29	#@in 130
	mul_s	$f19, $f3, $f18
	.loc	7 135 16	#@in 131
	sub_s	$f10, $f31, $f6
	.loc	7 136 29	#@in 131
	mul_s	$26, $f6, $f14
	.loc	7 135 29	#@in 130
	sub_s	$f13, $f11, $f18
	.loc	7 136 25	#@in 130
	sub_s	$f19, $f5, $f19
	.loc	7 136 40	#@in 130
	mul_s	$f18, $f7, $f18
	.loc	7 135 29	#@in 131
	sub_s	$f5, $f29, $f14
	.loc	7 136 25	#@in 131
	sub_s	$26, $f4, $26
	.loc	7 136 40	#@in 131
	mul_s	$8, $f10, $f14
	.loc	7 136 24	#@in 130
	sub_s	$f4, $f19, $f18
	.loc	7 136 51	#@in 130
	mul_s	$f14, $f3, $f13
	.loc	7 136 24	#@in 131
	sub_s	$26, $26, $8
	.loc	7 136 51	#@in 131
	mul_s	$f3, $f6, $f5
	.loc	7 136 12	#@in 130
	mul_s	$f6, $f7, $f13
	.loc	7 136 23	#@in 130
	sub_s	$f7, $f4, $f14
	.loc	7 136 12	#@in 131
	mul_s	$f4, $f10, $f5
	.loc	7 136 23	#@in 131
	sub_s	$f3, $26, $f3
	.loc	7 136 12	#@in 130
	sub_s	$26, $f6, $f7
	.loc	7 136 12	#@in 131
	sub_s	$f3, $f4, $f3
	.loc	7 145 13	#@in 129
	sub_s	$f3, $26, $f3
.trax_main.237:
	.loc	7 195 52	#@in 26
	sub_s	$24, $24, $f22
	.loc	7 195 16	#@in 26
	sub_s	$26, $3, $1
	.loc	7 198 21	#@in 26
	mul_s	$3, $6, $24
	.loc	7 195 34	#@in 26
	sub_s	$25, $25, $2
	.loc	7 198 43	#@in 26
	mul_s	$f5, $7, $24
	.loc	7 198 16	#@in 26
	sub_s	$f4, $26, $3
	.loc	7 198 38	#@in 26
	sub_s	$f5, $25, $f5
	.loc	7 143 15	#@in 132
	mul_s	$f6, $f4, $f31
	.loc	7 143 23	#@in 132
	mul_s	$3, $f5, $10
	.loc	7 143 15	#@in 132
	sub_s	$25, $f6, $3
	.loc	7 144 23	#@in 132
	c_eq_s	$25, $zero
	bc1f	.trax_main.240.d
	.loc	7 143 15	#@in 133
	mul_s	$f7, $f29, $f5
.trax_main.239:
	mul_s	$f7, $17, $f4
	mul_s	$f10, $17, $f31
	mul_s	$8, $17, $f5
	mul_s	$f13, $17, $10
	.loc	7 134 22	#@in 134
	sub_s	$f14, $f7, $f4
	sub_s	$f18, $f10, $f31
	.loc	7 134 22	#@in 135
	sub_s	$25, $8, $f5
	sub_s	$26, $f13, $10
	.loc	7 134 16	#@in 134
	sub_s	$f7, $f7, $f14
	sub_s	$f19, $f10, $f18
	.loc	7 134 16	#@in 135
	sub_s	$25, $8, $25
	sub_s	$f18, $f13, $26
	.loc	7 135 16	#@in 134
	sub_s	$f10, $f4, $f7
	.loc	7 136 29	#@in 134
	mul_s	$8, $f7, $f19
	.loc	7 135 16	#@in 135
	sub_s	$f13, $f5, $25
	.loc	7 136 29	#@in 135
	mul_s	$26, $25, $f18
	sub_s	$f14, $f31, $f19
	.loc	7 136 25	#@in 134
	sub_s	$8, $f6, $8
	.loc	7 136 40	#@in 134
	mul_s	$f19, $f10, $f19
	sub_s	$f6, $10, $f18
	.loc	7 136 25	#@in 135
	sub_s	$26, $3, $26
	.loc	7 136 40	#@in 135
	mul_s	$3, $f13, $f18
	.loc	7 136 24	#@in 134
	sub_s	$f18, $8, $f19
	.loc	7 136 51	#@in 134
	mul_s	$f7, $f7, $f14
	.loc	7 136 24	#@in 135
	sub_s	$26, $26, $3
	.loc	7 136 51	#@in 135
	mul_s	$3, $25, $f6
	.loc	7 136 12	#@in 134
	mul_s	$f10, $f10, $f14
	.loc	7 136 23	#@in 134
	sub_s	$f7, $f18, $f7
	.loc	7 136 12	#@in 135
	mul_s	$f6, $f13, $f6
	.loc	7 136 23	#@in 135
	sub_s	$3, $26, $3
	.loc	7 136 12	#@in 134
	sub_s	$26, $f10, $f7
	.loc	7 136 12	#@in 135
	sub_s	$3, $f6, $3
	.loc	7 145 13	#@in 132
	sub_s	$25, $26, $3
.trax_main.240:
	.loc	7 143 15	#@in 133
	mul_s	$f7, $f29, $f5
.trax_main.240.d:
	.loc	7 143 23	#@in 133
	mul_s	$f6, $f11, $f4
	.loc	7 143 15	#@in 133
	sub_s	$3, $f7, $f6
	.loc	7 144 23	#@in 133
	c_eq_s	$3, $zero
	bc1f	.trax_main.243.d
	.loc	7 204 14	#@in 26
	c_olt_s	$f3, $zero
.trax_main.242:
	mul_s	$f10, $17, $f29
	mul_s	$f13, $17, $f5
	mul_s	$f14, $17, $f11
	mul_s	$f18, $17, $f4
	sub_s	$f19, $f10, $f29
	sub_s	$8, $f13, $f5
	sub_s	$26, $f14, $f11
	sub_s	$f21, $f18, $f4
	sub_s	$3, $f10, $f19
	sub_s	$8, $f13, $8
	sub_s	$f10, $f14, $26
	sub_s	$f19, $f18, $f21
	sub_s	$f13, $f29, $3
	.loc	7 136 29	#@in 136
	mul_s	$26, $3, $8
	sub_s	$f14, $f11, $f10
	.loc	7 136 29	#@in 137
	mul_s	$f21, $f10, $f19
	sub_s	$f18, $f5, $8
	.loc	7 136 25	#@in 136
	sub_s	$26, $f7, $26
	.loc	7 136 40	#@in 136
	mul_s	$8, $f13, $8
	sub_s	$f7, $f4, $f19
	.loc	7 136 25	#@in 137
	sub_s	$f21, $f6, $f21
	.loc	7 136 40	#@in 137
	mul_s	$f17, $f14, $f19
	.loc	7 136 24	#@in 136
	sub_s	$f6, $26, $8
	.loc	7 136 51	#@in 136
	mul_s	$f19, $3, $f18
	.loc	7 136 24	#@in 137
	sub_s	$26, $f21, $f17
	.loc	7 136 51	#@in 137
	mul_s	$3, $f10, $f7
	.loc	7 136 12	#@in 136
	mul_s	$f10, $f13, $f18
	.loc	7 136 23	#@in 136
	sub_s	$f13, $f6, $f19
	.loc	7 136 12	#@in 137
	mul_s	$f6, $f14, $f7
	.loc	7 136 23	#@in 137
	sub_s	$3, $26, $3
	.loc	7 136 12	#@in 136
	sub_s	$f7, $f10, $f13
	.loc	7 136 12	#@in 137
	sub_s	$3, $f6, $3
	.loc	7 145 13	#@in 133
	sub_s	$3, $f7, $3
.trax_main.243:
	.loc	7 204 14	#@in 26
	c_olt_s	$f3, $zero
.trax_main.243.d:
	bc1t	.trax_main.250.d
	.loc	7 204 52	#@in 26
	c_olt_s	$zero, $f3
.trax_main.245:
	.loc	7 204 26	#@in 26
	c_olt_s	$25, $zero
	bc1t	.trax_main.250.d
	.loc	7 204 52	#@in 26
	c_olt_s	$zero, $f3
.trax_main.247:
	.loc	7 204 38	#@in 26
	c_olt_s	$3, $zero
	bc1f	.trax_main.257.d
	.loc	7 206 17	#@in 26
	add_s	$f10, $f3, $25
.trax_main.250:
	.loc	7 204 52	#@in 26
	c_olt_s	$zero, $f3
.trax_main.250.d:
	bc1t	.trax_main.274
	.loc	7 204 64	#@in 26
	c_olt_s	$zero, $25
.trax_main.252:
	bc1t	.trax_main.274
	.loc	7 204 76	#@in 26
	c_olt_s	$zero, $3
.trax_main.254:
	bc1t	.trax_main.274
	nop
.trax_main.257:
	.loc	7 206 17	#@in 26
	add_s	$f10, $f3, $25
.trax_main.257.d:
	add_s	$f6, $f10, $3
	.loc	7 207 11	#@in 26
	and_m	$f10, $f6, $f12
	.loc	7 207 24	#@in 26
	c_olt_s	$zero, $f10
	bc1f	.trax_main.274
	mul_s	$f13, $f1, $24
.trax_main.259:
	mul_s	$f14, $f1, $f28
	mul_s	$f13, $f3, $f13
	mul_s	$f14, $25, $f14
	mul_s	$f17, $f1, $15
	add_s	$f13, $f13, $f14
	mul_s	$f14, $3, $f17
	.loc	7 211 16	#@in 26
	c_olt_s	$f6, $zero
	bc1f	.trax_main.262
	add_s	$f7, $f13, $f14
.trax_main.260:
	.loc	7 211 29	#@in 26
	neg_s	$f7, $f7
.trax_main.262:
	.loc	7 212 16	#@in 26
	c_olt_s	$f6, $zero
	bc1f	.trax_main.265
	move	$8, $f6
.trax_main.264:
	.loc	7 212 29	#@in 26
	neg_s	$8, $f6
.trax_main.265:
	mul_s	$f18, $zero, $8
	.loc	7 213 16	#@in 26
	c_olt_s	$f18, $f7
	bc1f	.trax_main.274
	.loc	7 213 35	#@in 26
	mul_s	$f19, $f23, $8
.trax_main.267:
	c_ole_s	$f7, $f19
	bc1f	.trax_main.274
	mul_s	$24, $f1, $24
.trax_main.269:
	mul_s	$f28, $f1, $f28
	mul_s	$f7, $f1, $15
	.loc	7 219 32	#@in 26
	and_m	$f10, $24, $f12
	.loc	7 219 43	#@in 26
	and_m	$f13, $f28, $f12
	.loc	7 221 32	#@in 26
	and_m	$f5, $f5, $f12
	.loc	7 221 43	#@in 26
	and_m	$f11, $f11, $f12
	.loc	7 219 28	#@in 26
	FPMAX	$f10, $f10, $f13
	.loc	7 219 55	#@in 26
	and_m	$f13, $f7, $f12
	.loc	7 221 28	#@in 26
	FPMAX	$f5, $f5, $f11
	.loc	7 221 55	#@in 26
	and_m	$f11, $f31, $f12
	.loc	7 219 24	#@in 26
	FPMAX	$15, $f10, $f13
	.loc	7 220 32	#@in 26
	and_m	$f10, $f4, $f12
	.loc	7 220 43	#@in 26
	and_m	$f13, $f29, $f12
	.loc	7 221 24	#@in 26
	FPMAX	$f4, $f5, $f11
	.loc	7 220 28	#@in 26
	FPMAX	$f10, $f10, $f13
	.loc	7 220 55	#@in 26
	and_m	$f13, $10, $f12
	.loc	7 224 40	#@in 26
	add_s	$f11, $f4, $15
	.loc	7 220 24	#@in 26
	FPMAX	$f5, $f10, $f13
	mul_s	$f10, $16, $f5
	mul_s	$f11, $f25, $f11
	.loc	7 223 40	#@in 26
	add_s	$f13, $f5, $15
	FPINV	$10, $f6
	.loc	7 52 21	#@in 26
	mul_s	$f6, $f10, $f4
	.loc	7 225 65	#@in 26
	mul_s	$f5, $f11, $f5
	mul_s	$f10, $f25, $f13
	.loc	7 52 21	#@in 26
	add_s	$f5, $f6, $f5
	.loc	7 225 84	#@in 26
	mul_s	$f4, $f10, $f4
	.loc	7 226 31	#@in 26
	and_m	$8, $f3, $f12
	.loc	7 226 41	#@in 26
	and_m	$26, $25, $f12
	.loc	7 226 27	#@in 26
	FPMAX	$8, $8, $26
	.loc	7 226 52	#@in 26
	and_m	$26, $3, $f12
	.loc	7 52 21	#@in 26
	add_s	$f5, $f5, $f4
	.loc	7 226 23	#@in 26
	FPMAX	$f4, $8, $26
	mul_s	$8, $f9, $f4
	mul_s	$f6, $f16, $f5
	.loc	7 53 21	#@in 26
	mul_s	$f5, $8, $15
	.loc	7 227 64	#@in 26
	mul_s	$f6, $f6, $15
	mul_s	$f10, $f9, $15
	mul_s	$f3, $f3, $24
	mul_s	$f11, $25, $f28
	.loc	7 53 21	#@in 26
	add_s	$f5, $f5, $f6
	.loc	7 227 83	#@in 26
	mul_s	$f6, $f10, $f4
	add_s	$f3, $f3, $f11
	mul_s	$f4, $3, $f7
	.loc	7 53 21	#@in 26
	add_s	$f6, $f5, $f6
	add_s	$3, $f3, $f4
	mul_s	$f3, $f15, $f6
	.loc	7 227 102	#@in 26
	and_m	$f5, $10, $f12
	.loc	7 216 15	#@in 26
	mul_s	$f4, $3, $10
	.loc	7 227 25	#@in 26
	mul_s	$f5, $f3, $f5
	.loc	7 228 19	#@in 26
	c_olt_s	$f5, $f4
	bc1f	.trax_main.274
	.loc	6 10 17	#@in 23
	c_olt_s	$f4, $f8
.trax_main.271:
	bc1f	.trax_main.274
	move	$8, $f2
.trax_main.272:
	j	.trax_main.277
	lw	$f7, 28($sp)
.trax_main.274:
	addiu	$f27, $f27, 1
	.loc	4 55 25	#@in 23
	bne	$f27, $12, .trax_main.232
	addiu	$19, $19, 11
.trax_main.276:
	lw	$8, 28($sp)
	lw	$f7, 28($sp)
.trax_main.277:
	movn	$f24, $f7, $8
.trax_main.278:
	.loc	7 70 48	#@in 138
	LOAD	$f10, $f30, 10
	lw	$f6, 16($sp)
	mul_s	$f4, $f6, $f24
	lw	$3, 24($sp)
	mul	$f10, $f10, $3
	lw	$25, 20($sp)
	.loc	3 28 68	#@in 20
	addu	$f3, $25, $f10
	.loc	5 53 57	#@in 139
	LOAD	$f5, $f3, 4
	.loc	5 53 73	#@in 139
	LOAD	$f10, $f3, 5
	.loc	5 53 89	#@in 139
	LOAD	$f3, $f3, 6
	lw	$10, 12($sp)
	add_s	$f11, $10, $f4
	.loc	5 25 72	#@in 140
	mul_s	$13, $f5, $f11
	.loc	5 25 81	#@in 140
	mul_s	$15, $f10, $f11
	.loc	5 25 90	#@in 140
	mul_s	$24, $f3, $f11
.trax_main.279:
	FPMIN	$f5, $13, $27
	lw	$13, 8($sp)
	mul	$f4, $11, $13
	FPMAX	$f3, $f5, $zero
	lw	$f5, 4($sp)
	.loc	5 58 13	#@in 141
	addu	$6, $f5, $f4
	FPMIN	$f4, $15, $27
	.loc	5 59 5	#@in 141
	STORE	$6, $f3, 0
	FPMAX	$f10, $f4, $zero
	FPMIN	$f4, $24, $27
	.loc	5 60 5	#@in 141
	STORE	$6, $f10, 1
	FPMAX	$f10, $f4, $zero
	.loc	5 61 5	#@in 141
	STORE	$6, $f10, 2
	.loc	1 14 59
	ATOMIC_INC	$11, $zero
	lw	$f21, 0($sp)
	.loc	1 14 40
	slt	$f10, $11, $f21
	beqz	$f10, .trax_main.282
	nop
.trax_main.280:
	lw	$26, 116($sp)
	sw	$f21, 0($sp)
	sw	$f5, 4($sp)
	sw	$13, 8($sp)
	sw	$10, 12($sp)
	sw	$f6, 16($sp)
	sw	$25, 20($sp)
	sw	$3, 24($sp)
	sw	$f7, 28($sp)
	sw	$14, 40($sp)
	j	.trax_main.3
	sw	$9, 44($sp)
.trax_main.282:
	jr	$ra
	addiu	$sp, $sp, 888
.TRaX_INIT:
