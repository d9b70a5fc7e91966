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
	LOAD	$f10, $zero, 10
	.loc	3 10 17	#@in 4
	LOADIMM	$f19, 2139095040
	.loc	3 10 17	#@in 7
	LOADIMM	$8, 1
	.loc	5 44 12	#@in 8
	c_ole_s	$zero, $f19
	.loc	7 53 57	#@in 10
	LOAD	$9, $f10, 0
	sw	$9, 104($sp)
	.loc	7 53 73	#@in 10
	LOAD	$10, $f10, 1
	.loc	7 53 89	#@in 10
	LOAD	$11, $f10, 2
	.loc	7 53 57	#@in 11
	LOAD	$f1, $f10, 12
	sw	$f1, 160($sp)
	.loc	7 53 73	#@in 11
	LOAD	$25, $f10, 13
	sw	$25, 140($sp)
	.loc	7 53 89	#@in 11
	LOAD	$13, $f10, 14
	sw	$13, 128($sp)
	.loc	7 53 57	#@in 12
	LOAD	$f12, $f10, 15
	sw	$f12, 164($sp)
	.loc	7 53 73	#@in 12
	LOAD	$2, $f10, 16
	sw	$2, 144($sp)
	.loc	7 53 89	#@in 12
	LOAD	$14, $f10, 17
	sw	$14, 132($sp)
	.loc	7 53 57	#@in 13
	LOAD	$f7, $f10, 18
	sw	$f7, 148($sp)
	.loc	7 53 73	#@in 13
	LOAD	$3, $f10, 19
	sw	$3, 136($sp)
	.loc	7 53 89	#@in 13
	LOAD	$15, $f10, 20
	sw	$15, 124($sp)
	.loc	2 15 20
	ATOMIC_INC	$f11, $zero
	sw	$f11, 0($sp)
	LOAD	$21, $zero, 1
	LOAD	$12, $zero, 4
	lw	$f18, 104($sp)
	.loc	5 31 16	#@in 14
	sub_s	$9, $f18, $f18
	.loc	5 31 38	#@in 14
	sub_s	$13, $10, $10
	LOAD	$1, $zero, 2
	sw	$1, 168($sp)
	LOAD	$f12, $zero, 5
	sw	$f12, 152($sp)
	add_s	$13, $9, $13
	.loc	5 31 60	#@in 14
	sub_s	$14, $11, $11
	LOAD	$26, $zero, 8
	LOAD	$f6, $zero, 11
	sw	$f6, 108($sp)
	LOAD	$20, $zero, 12
	sw	$20, 76($sp)
	LOAD	$4, $zero, 9
	sw	$4, 36($sp)
	LOAD	$f12, $zero, 7
	sw	$f12, 20($sp)
	.loc	2 15 40
	mul	$24, $21, $12
	sw	$24, 12($sp)
	sw	$21, 172($sp)
	add_s	$5, $13, $14
	sw	$5, 120($sp)
	LOADIMM	$16, 1065353216
	sw	$16, 16($sp)
	LOADIMM	$17, 3
	sw	$17, 24($sp)
	LOADIMM	$6, 1045220557
	sw	$6, 28($sp)
	LOADIMM	$12, 1061997773
	sw	$12, 32($sp)
	LOADIMM	$12, 25
	sw	$12, 40($sp)
	LOADIMM	$f18, 0
	sw	$f18, 44($sp)
	LOADIMM	$f4, 1065353219
	.loc	8 227 102	#@in 17
	LOADIMM	$f8, 2147483647
	LOADIMM	$f15, 1077936128
	sw	$f15, 48($sp)
	LOADIMM	$f13, 876609538
	LOADIMM	$9, 1073741824
	sw	$9, 52($sp)
	LOADIMM	$f14, 882900995
	LOADIMM	$f29, 872415233
	sw	$f29, 56($sp)
	LOADIMM	$f16, 1166018560
	LOADIMM	$f24, 11
	sw	$f24, 60($sp)
	LOADIMM	$f22, 5
	sw	$f22, 64($sp)
	LOADIMM	$27, 4
	sw	$27, 68($sp)
	.loc	8 97 12	#@in 18
	LOADIMM	$f9, 2
	sw	$f9, 72($sp)
	LOADIMM	$f31, 528482304
	sw	$f31, 80($sp)
	LOADIMM	$f17, 864026625
	sw	$f17, 84($sp)
	LOADIMM	$18, 1602224128
	sw	$18, 88($sp)
	.loc	2 15 40
	slt	$2, $f11, $24
	.loc	9 47 13	#@in 21
	LOADIMM	$19, 226492416
	sw	$19, 92($sp)
	.loc	9 45 13	#@in 21
	LOADIMM	$f3, 16777216
	sw	$f3, 96($sp)
	LOADIMM	$f11, 887095302
	sw	$f11, 100($sp)
	LOADIMM	$22, 1056964608
	sw	$22, 156($sp)
	move	$25, $8
	.loc	5 44 12	#@in 8
	movf	$25, $zero, $fcc0
	sw	$25, 116($sp)
	.loc	3 27 13	#@in 22
	negu	$23, $8
	.loc	2 15 40
	beqz	$2, .trax_main.338
	sw	$23, 112($sp)
.trax_main.1:
	lw	$f11, 0($sp)
	lw	$21, 172($sp)
.trax_main.3:
	.loc	2 16 17
	div	$zero, $f11, $21
	sw	$21, 172($sp)
	mfhi	$f2
	.loc	3 53 17	#@in 24
	cvt_s_w	$f2, $f2
	.loc	2 16 33
	mflo	$3
	lw	$22, 156($sp)
	add_s	$f3, $f2, $22
	.loc	3 54 17	#@in 24
	cvt_s_w	$3, $3
	lw	$9, 52($sp)
	mul_s	$f3, $f3, $9
	add_s	$4, $3, $22
	lw	$1, 168($sp)
	mul_s	$f5, $f3, $1
	mul_s	$4, $4, $9
	lw	$16, 16($sp)
	sub_s	$12, $f5, $16
	lw	$f12, 152($sp)
	.loc	3 54 16	#@in 24
	mul_s	$5, $4, $f12
	lw	$f12, 164($sp)
	.loc	7 25 72	#@in 25
	mul_s	$f6, $f12, $12
	sub_s	$14, $5, $16
	lw	$2, 144($sp)
	.loc	7 25 81	#@in 25
	mul_s	$3, $2, $12
	lw	$f1, 160($sp)
	.loc	7 22 76	#@in 26
	add_s	$6, $f1, $f6
	lw	$f7, 148($sp)
	.loc	7 25 72	#@in 27
	mul_s	$f0, $f7, $14
	lw	$25, 140($sp)
	.loc	7 22 87	#@in 26
	add_s	$2, $25, $3
	lw	$3, 136($sp)
	.loc	7 25 81	#@in 27
	mul_s	$4, $3, $14
	lw	$25, 132($sp)
	.loc	7 25 90	#@in 25
	mul_s	$27, $25, $12
	.loc	7 22 76	#@in 28
	add_s	$12, $6, $f0
	.loc	7 22 87	#@in 28
	add_s	$13, $2, $4
	lw	$25, 128($sp)
	.loc	7 22 98	#@in 26
	add_s	$24, $25, $27
	lw	$15, 124($sp)
	.loc	7 25 90	#@in 27
	mul_s	$27, $15, $14
	.loc	7 27 67	#@in 30
	mul_s	$7, $12, $12
	.loc	7 27 79	#@in 30
	mul_s	$f1, $13, $13
	.loc	7 22 98	#@in 28
	add_s	$14, $24, $27
	.loc	7 27 67	#@in 30
	add_s	$27, $7, $f1
	.loc	7 27 91	#@in 30
	mul_s	$2, $14, $14
	.loc	7 27 67	#@in 30
	add_s	$1, $27, $2
	FPINVSQRT	$15, $1
	.loc	7 25 72	#@in 31
	mul_s	$f21, $12, $15
	.loc	7 25 81	#@in 31
	mul_s	$f23, $13, $15
	.loc	8 94 16	#@in 32
	and_m	$f26, $f21, $f8
	.loc	8 94 37	#@in 32
	and_m	$f25, $f23, $f8
	.loc	8 95 12	#@in 33
	c_ole_s	$f25, $f26
	bc1f	.trax_main.8
	.loc	7 25 90	#@in 31
	mul_s	$6, $14, $15
.trax_main.5:
	.loc	8 94 58	#@in 32
	and_m	$6, $6, $f8
	.loc	8 95 12	#@in 33
	c_ole_s	$6, $f26
	bc1f	.trax_main.8
	lw	$f0, 44($sp)
.trax_main.6:
	j	.trax_main.9
	lw	$f9, 72($sp)
.trax_main.8:
	mul_s	$f1, $14, $15
	and_m	$f1, $f1, $f8
	c_ole_s	$f1, $f25
	lw	$f9, 72($sp)
	move	$f0, $f9
	movt	$f0, $8, $fcc0
.trax_main.9:
	.loc	8 96 12	#@in 33
	bne	$f0, $f9, .trax_main.11.d
	addiu	$12, $f0, 1
.trax_main.10:
	lw	$12, 44($sp)
	j	.trax_main.12
	lw	$f9, 72($sp)
.trax_main.11:
	addiu	$12, $f0, 1
.trax_main.11.d:
	lw	$f9, 72($sp)
.trax_main.12:
	lw	$f9, 72($sp)
	.loc	8 97 12	#@in 33
	beq	$12, $f9, .trax_main.15
	lw	$f10, 44($sp)
.trax_main.14:
	addiu	$f10, $12, 1
.trax_main.15:
	.loc	8 89 59	#@in 34
	beqz	$f0, .trax_main.20
	move	$24, $f21
.trax_main.17:
	.loc	8 89 75	#@in 34
	beq	$f0, $8, .trax_main.20
	move	$24, $f23
.trax_main.19:
	mul_s	$24, $14, $15
.trax_main.20:
	c_olt_s	$24, $zero
	move	$23, $12
	movt	$23, $f10, $fcc0
	.loc	8 89 59	#@in 35
	beqz	$23, .trax_main.25
	move	$27, $f21
.trax_main.22:
	.loc	8 89 75	#@in 35
	beq	$23, $8, .trax_main.25
	move	$27, $f23
.trax_main.24:
	mul_s	$27, $14, $15
.trax_main.25:
	c_olt_s	$24, $zero
	movt	$f10, $12, $fcc0
	.loc	8 89 59	#@in 36
	beqz	$f10, .trax_main.30
	move	$f2, $f21
.trax_main.27:
	.loc	8 89 75	#@in 36
	beq	$f10, $8, .trax_main.30
	move	$f2, $f23
.trax_main.29:
	mul_s	$f2, $14, $15
.trax_main.30:
	.loc	8 89 59	#@in 37
	beqz	$23, .trax_main.33
	lw	$f12, 104($sp)
.trax_main.32:
	xori	$9, $23, 1
	move	$f12, $11
	movz	$f12, $10, $9
.trax_main.33:
	.loc	8 89 59	#@in 38
	beqz	$f10, .trax_main.36
	lw	$12, 104($sp)
.trax_main.35:
	xori	$9, $f10, 1
	move	$12, $11
	movz	$12, $10, $9
.trax_main.36:
	.loc	8 89 59	#@in 39
	beqz	$f0, .trax_main.39
	lw	$13, 104($sp)
.trax_main.38:
	xori	$9, $f0, 1
	move	$13, $11
	movz	$13, $10, $9
.trax_main.39:
	.loc	5 31 82	#@in 14
	sub_s	$25, $f21, $f21
	.loc	5 31 104	#@in 14
	sub_s	$9, $f23, $f23
	lw	$5, 120($sp)
	add_s	$25, $5, $25
	mul_s	$f27, $14, $15
	add_s	$9, $25, $9
	.loc	5 31 126	#@in 14
	sub_s	$14, $f27, $f27
	add_s	$9, $9, $14
	.loc	5 32 12	#@in 14
	c_eq_s	$9, $zero
	bc1t	.trax_main.41
	lw	$9, 44($sp)
.trax_main.40:
	lw	$25, 116($sp)
	j	.trax_main.42
	lw	$f18, 44($sp)
.trax_main.41:
	.loc	5 32 25	#@in 14
	add_s	$9, $f26, $f25
	and_m	$14, $f27, $f8
	add_s	$9, $9, $14
	c_olt_s	$zero, $9
	move	$9, $8
	movf	$9, $zero, $fcc0
	lw	$25, 116($sp)
	lw	$f18, 44($sp)
.trax_main.42:
	move	$14, $25
	movz	$14, $f18, $9
	sw	$f18, 44($sp)
	.loc	6 32 10	#@in 4
	bnez	$14, .trax_main.44
	sw	$25, 116($sp)
.trax_main.43:
	lw	$f11, 108($sp)
	move	$f30, $f19
	lw	$at, 112($sp)
	j	.trax_main.114
	sw	$at, 4($sp)
.trax_main.44:
	FPINV	$14, $f21
	FPINV	$15, $f23
	FPINV	$25, $f27
	c_olt_s	$14, $zero
	lw	$f18, 44($sp)
	lw	$17, 24($sp)
	move	$1, $f18
	movt	$1, $17, $fcc0
	c_olt_s	$15, $zero
	move	$2, $f18
	movt	$2, $17, $fcc0
	subu	$3, $17, $1
	c_olt_s	$25, $zero
	.loc	5 71 59	#@in 41
	addu	$6, $26, $3
	lw	$f6, 68($sp)
	subu	$4, $f6, $2
	move	$5, $f18
	movt	$5, $17, $fcc0
	LOAD	$6, $6, 0
	.loc	5 72 63	#@in 41
	addu	$7, $26, $4
	lw	$f22, 64($sp)
	subu	$f1, $f22, $5
	.loc	5 71 17	#@in 41
	addu	$f3, $26, $1
	.loc	5 72 63	#@in 41
	LOAD	$7, $7, 0
	.loc	5 73 63	#@in 41
	addu	$f5, $26, $f1
	.loc	5 71 17	#@in 41
	LOAD	$f6, $f3, 0
	addu	$f3, $26, $2
	.loc	5 73 63	#@in 41
	LOAD	$f7, $f5, 0
	.loc	5 72 17	#@in 41
	LOAD	$f5, $f3, 1
	addu	$f3, $26, $5
	.loc	5 73 17	#@in 41
	LOAD	$f3, $f3, 2
	lw	$f11, 104($sp)
	.loc	5 71 59	#@in 41
	sub_s	$9, $6, $f11
	.loc	5 72 63	#@in 41
	sub_s	$f11, $7, $10
	lw	$f15, 104($sp)
	.loc	5 71 17	#@in 41
	sub_s	$7, $f6, $f15
	.loc	5 73 63	#@in 41
	sub_s	$f6, $f7, $11
	.loc	5 71 58	#@in 41
	mul_s	$f9, $9, $14
	.loc	5 72 17	#@in 41
	sub_s	$6, $f5, $10
	.loc	5 72 62	#@in 41
	mul_s	$f7, $f11, $15
	.loc	5 73 17	#@in 41
	sub_s	$f3, $f3, $11
	.loc	5 71 16	#@in 41
	mul_s	$7, $7, $14
	.loc	5 73 62	#@in 41
	mul_s	$f5, $f6, $25
	mul_s	$f6, $f9, $f4
	.loc	5 72 16	#@in 41
	mul_s	$6, $6, $15
	mul_s	$f7, $f7, $f4
	.loc	5 73 16	#@in 41
	mul_s	$f3, $f3, $25
	FPMAX	$f9, $7, $zero
	mul_s	$7, $f5, $f4
	FPMIN	$f6, $f6, $f19
	.loc	5 75 20	#@in 41
	FPMAX	$f5, $6, $f9
	.loc	5 76 20	#@in 41
	FPMIN	$f6, $f7, $f6
	.loc	5 75 12	#@in 41
	FPMAX	$6, $f3, $f5
	.loc	5 76 12	#@in 41
	FPMIN	$7, $7, $f6
	.loc	5 87 12	#@in 40
	c_ole_s	$6, $7
	bc1t	.trax_main.46.d
	.loc	3 10 17	#@in 4
	c_ole_s	$f19, $6
.trax_main.45:
	lw	$f11, 108($sp)
	move	$f30, $f19
	lw	$at, 112($sp)
	.loc	5 87 12	#@in 40
	j	.trax_main.114
	sw	$at, 4($sp)
.trax_main.46:
	.loc	3 10 17	#@in 4
	c_ole_s	$f19, $6
.trax_main.46.d:
	bc1f	.trax_main.48
	lw	$f11, 108($sp)
.trax_main.47:
	move	$f30, $f19
	lw	$at, 112($sp)
	j	.trax_main.114
	sw	$at, 4($sp)
.trax_main.48:
	.loc	10 48 12	#@in 42
	div_s	$6, $27, $24
	.loc	10 48 12	#@in 43
	div_s	$f2, $f2, $24
	FPINV	$f5, $24
	.loc	6 27 26	#@in 4
	addiu	$fp, $sp, 176
	addiu	$f28, $sp, 432
	lw	$f3, 44($sp)
	lw	$f7, 44($sp)
	move	$f30, $f19
	lw	$at, 112($sp)
	sw	$at, 4($sp)
.trax_main.49:
	sll	$7, $f3, 3
.trax_main.49.d:
	.loc	6 35 20	#@in 4
	addu	$f3, $26, $7
	.loc	6 36 21	#@in 4
	LOAD	$7, $f3, 6
	.loc	6 38 21	#@in 4
	bgez	$7, .trax_main.63
	.loc	6 37 21	#@in 4
	LOAD	$24, $f3, 7
.trax_main.50:
	sll	$f11, $24, 3
	.loc	6 39 42	#@in 4
	addu	$f6, $26, $f11
	.loc	5 71 59	#@in 45
	addu	$f9, $f6, $3
	LOAD	$27, $f9, 0
	.loc	5 72 63	#@in 45
	addu	$f15, $f6, $4
	.loc	5 71 17	#@in 45
	addu	$7, $f6, $1
	.loc	5 72 63	#@in 45
	LOAD	$f17, $f15, 0
	.loc	5 73 63	#@in 45
	addu	$18, $f6, $f1
	.loc	5 71 17	#@in 45
	LOAD	$f11, $7, 0
	addu	$17, $f6, $2
	.loc	5 73 63	#@in 45
	LOAD	$16, $18, 0
	.loc	5 71 59	#@in 47
	LOAD	$21, $f9, 8
	.loc	5 72 17	#@in 45
	LOAD	$f9, $17, 1
	addu	$19, $f6, $5
	.loc	5 72 63	#@in 47
	LOAD	$f18, $f15, 8
	.loc	5 73 17	#@in 45
	LOAD	$f15, $19, 2
	.loc	5 71 17	#@in 47
	LOAD	$f3, $7, 8
	.loc	5 73 63	#@in 47
	LOAD	$f6, $18, 8
	lw	$9, 104($sp)
	.loc	5 71 59	#@in 45
	sub_s	$18, $27, $9
	.loc	5 72 17	#@in 47
	LOAD	$7, $17, 9
	.loc	5 72 63	#@in 45
	sub_s	$f17, $f17, $10
	.loc	5 73 17	#@in 47
	LOAD	$27, $19, 10
	.loc	5 71 17	#@in 45
	sub_s	$f11, $f11, $9
	.loc	5 73 63	#@in 45
	sub_s	$16, $16, $11
	.loc	5 71 58	#@in 45
	mul_s	$18, $18, $14
	sub_s	$f29, $21, $9
	.loc	5 72 17	#@in 45
	sub_s	$19, $f9, $10
	.loc	5 72 62	#@in 45
	mul_s	$20, $f17, $15
	sub_s	$f17, $f18, $10
	.loc	5 73 17	#@in 45
	sub_s	$21, $f15, $11
	.loc	5 71 16	#@in 45
	mul_s	$17, $f11, $14
	.loc	5 73 62	#@in 45
	mul_s	$16, $16, $25
	mul_s	$18, $18, $f4
	sub_s	$f9, $f3, $9
	sub_s	$f11, $f6, $11
	mul_s	$f18, $f29, $14
	.loc	5 72 16	#@in 45
	mul_s	$f3, $19, $15
	mul_s	$f15, $20, $f4
	sub_s	$f6, $7, $10
	mul_s	$f17, $f17, $15
	.loc	5 73 16	#@in 45
	mul_s	$7, $21, $25
	FPMAX	$f22, $17, $zero
	mul_s	$16, $16, $f4
	.loc	5 76 28	#@in 45
	FPMIN	$18, $18, $f30
	sub_s	$17, $27, $11
	mul_s	$f9, $f9, $14
	mul_s	$f11, $f11, $25
	mul_s	$f18, $f18, $f4
	.loc	5 75 20	#@in 45
	FPMAX	$9, $f3, $f22
	.loc	5 76 20	#@in 45
	FPMIN	$19, $f15, $18
	mul_s	$f15, $f6, $15
	mul_s	$f3, $f17, $f4
	.loc	5 75 12	#@in 45
	FPMAX	$27, $7, $9
	.loc	5 76 12	#@in 45
	FPMIN	$9, $16, $19
	mul_s	$f17, $17, $25
	FPMAX	$7, $f9, $zero
	mul_s	$f6, $f11, $f4
	FPMIN	$f9, $f18, $f30
	c_ole_s	$27, $9
	FPMAX	$9, $f15, $7
	FPMIN	$f9, $f3, $f9
	movf	$27, $f19, $fcc0
	FPMAX	$7, $f17, $9
	FPMIN	$f6, $f6, $f9
	c_ole_s	$7, $f6
	movf	$7, $f19, $fcc0
	.loc	3 10 17	#@in 4
	c_olt_s	$27, $f19
	bc1f	.trax_main.60
	c_olt_s	$7, $f19
.trax_main.51:
	bc1f	.trax_main.49
	move	$f3, $24
.trax_main.53:
	.loc	6 43 28	#@in 4
	c_ole_s	$27, $7
	bc1t	.trax_main.56
	move	$f3, $24
.trax_main.55:
	addiu	$f3, $24, 1
.trax_main.56:
	.loc	6 44 34	#@in 4
	c_ole_s	$27, $7
	bc1f	.trax_main.59.d
	sll	$f6, $f7, 2
.trax_main.58:
	addiu	$24, $24, 1
.trax_main.59:
	sll	$f6, $f7, 2
.trax_main.59.d:
	.loc	6 44 17	#@in 4
	addu	$f9, $fp, $f6
	c_ole_s	$27, $7
	sw	$24, 0($f9)
	movt	$27, $7, $fcc0
	.loc	6 45 17	#@in 4
	addu	$f9, $f28, $f6
	sw	$27, 0($f9)
	.loc	6 47 17	#@in 4
	j	.trax_main.49
	addiu	$f7, $f7, 1
.trax_main.60:
	.loc	3 10 17	#@in 4
	c_olt_s	$7, $f19
	bc1f	.trax_main.109
	addiu	$f3, $24, 1
.trax_main.62:
	.loc	6 55 17	#@in 4
	j	.trax_main.49.d
	sll	$7, $f3, 3
.trax_main.63:
	lw	$20, 60($sp)
	mul	$9, $7, $20
	addu	$9, $24, $9
	.loc	8 262 25	#@in 48
	blez	$7, .trax_main.109
	addiu	$21, $9, -11
.trax_main.66:
	.loc	8 184 46	#@in 50
	addu	$27, $24, $f0
	.loc	8 186 57	#@in 50
	LOAD	$f9, $27, 3
	.loc	8 187 57	#@in 50
	LOAD	$f11, $27, 6
	.loc	8 184 14	#@in 50
	addu	$f3, $24, $23
	.loc	8 184 30	#@in 50
	addu	$f6, $24, $f10
	.loc	8 186 17	#@in 50
	LOAD	$7, $f3, 3
	.loc	8 186 37	#@in 50
	LOAD	$f15, $f6, 3
	.loc	8 187 17	#@in 50
	LOAD	$9, $f3, 6
	.loc	8 187 37	#@in 50
	LOAD	$f17, $f6, 6
	.loc	8 197 52	#@in 50
	sub_s	$22, $f11, $13
	.loc	8 196 52	#@in 50
	sub_s	$f22, $f9, $13
	.loc	8 197 16	#@in 50
	sub_s	$f9, $9, $f12
	.loc	8 200 21	#@in 50
	mul_s	$f11, $6, $22
	.loc	8 196 34	#@in 50
	sub_s	$f15, $f15, $12
	.loc	8 199 43	#@in 50
	mul_s	$f29, $f2, $f22
	.loc	8 197 34	#@in 50
	sub_s	$f17, $f17, $12
	.loc	8 200 43	#@in 50
	mul_s	$f24, $f2, $22
	.loc	8 196 16	#@in 50
	sub_s	$f31, $7, $f12
	.loc	8 199 21	#@in 50
	mul_s	$9, $6, $f22
	.loc	8 200 16	#@in 50
	sub_s	$f18, $f9, $f11
	.loc	8 199 38	#@in 50
	sub_s	$7, $f15, $f29
	.loc	8 200 38	#@in 50
	sub_s	$16, $f17, $f24
	.loc	8 199 16	#@in 50
	sub_s	$f11, $f31, $9
	.loc	8 185 17	#@in 50
	LOAD	$f9, $f3, 0
	.loc	8 185 37	#@in 50
	LOAD	$f3, $f6, 0
	.loc	8 185 57	#@in 50
	LOAD	$f6, $27, 0
	.loc	8 143 15	#@in 51
	mul_s	$f24, $f18, $7
	.loc	8 143 23	#@in 51
	mul_s	$f15, $16, $f11
	.loc	8 143 15	#@in 51
	sub_s	$27, $f24, $f15
	.loc	8 144 23	#@in 51
	c_eq_s	$27, $zero
	bc1f	.trax_main.69
	nop
.trax_main.68:
	mul_s	$27, $f16, $f18
	mul_s	$f17, $f16, $7
	mul_s	$f29, $f16, $16
	mul_s	$17, $f16, $f11
	.loc	8 134 22	#@in 52
	sub_s	$9, $27, $f18
	.loc	8 134 42	#@in 52
	sub_s	$18, $f17, $7
	.loc	8 134 22	#@in 53
	sub_s	$f31, $f29, $16
	.loc	8 134 42	#@in 53
	sub_s	$20, $17, $f11
	.loc	8 134 16	#@in 52
	sub_s	$27, $27, $9
	.loc	8 134 36	#@in 52
	sub_s	$19, $f17, $18
	.loc	8 134 16	#@in 53
	sub_s	$f31, $f29, $f31
	.loc	8 134 36	#@in 53
	sub_s	$18, $17, $20
	.loc	8 135 16	#@in 52
	sub_s	$f17, $f18, $27
	.loc	8 136 29	#@in 52
	mul_s	$20, $27, $19
	.loc	8 135 16	#@in 53
	sub_s	$f29, $16, $f31
	.loc	8 136 29	#@in 53
	mul_s	$9, $f31, $18
	.loc	8 135 29	#@in 52
	sub_s	$17, $7, $19
	.loc	8 136 25	#@in 52
	sub_s	$20, $f24, $20
	.loc	8 136 40	#@in 52
	mul_s	$f24, $f17, $19
	.loc	8 135 29	#@in 53
	sub_s	$19, $f11, $18
	.loc	8 136 25	#@in 53
	sub_s	$9, $f15, $9
	.loc	8 136 40	#@in 53
	mul_s	$18, $f29, $18
	.loc	8 136 24	#@in 52
	sub_s	$f15, $20, $f24
	.loc	8 136 51	#@in 52
	mul_s	$27, $27, $17
	.loc	8 136 24	#@in 53
	sub_s	$9, $9, $18
	.loc	8 136 51	#@in 53
	mul_s	$f31, $f31, $19
	.loc	8 136 12	#@in 52
	mul_s	$f17, $f17, $17
	.loc	8 136 23	#@in 52
	sub_s	$27, $f15, $27
	.loc	8 136 12	#@in 53
	mul_s	$f15, $f29, $19
	.loc	8 136 23	#@in 53
	sub_s	$9, $9, $f31
	.loc	8 136 12	#@in 52
	sub_s	$27, $f17, $27
	.loc	8 136 12	#@in 53
	sub_s	$9, $f15, $9
	.loc	8 145 13	#@in 51
	sub_s	$27, $27, $9
.trax_main.69:
	.loc	8 195 52	#@in 50
	sub_s	$f6, $f6, $13
	.loc	8 195 16	#@in 50
	sub_s	$9, $f9, $f12
	.loc	8 198 21	#@in 50
	mul_s	$f9, $6, $f6
	.loc	8 195 34	#@in 50
	sub_s	$f3, $f3, $12
	.loc	8 198 43	#@in 50
	mul_s	$f15, $f2, $f6
	.loc	8 198 16	#@in 50
	sub_s	$f31, $9, $f9
	.loc	8 198 38	#@in 50
	sub_s	$17, $f3, $f15
	.loc	8 143 15	#@in 54
	mul_s	$f15, $f31, $16
	.loc	8 143 23	#@in 54
	mul_s	$f9, $17, $f18
	.loc	8 143 15	#@in 54
	sub_s	$f3, $f15, $f9
	.loc	8 144 23	#@in 54
	c_eq_s	$f3, $zero
	bc1f	.trax_main.72
	nop
.trax_main.71:
	mul_s	$f3, $f16, $f31
	mul_s	$f17, $f16, $16
	mul_s	$f24, $f16, $17
	mul_s	$f29, $f16, $f18
	.loc	8 134 22	#@in 55
	sub_s	$9, $f3, $f31
	sub_s	$18, $f17, $16
	.loc	8 134 22	#@in 56
	sub_s	$19, $f24, $17
	sub_s	$f20, $f29, $f18
	.loc	8 134 16	#@in 55
	sub_s	$f3, $f3, $9
	sub_s	$18, $f17, $18
	.loc	8 134 16	#@in 56
	sub_s	$20, $f24, $19
	sub_s	$f29, $f29, $f20
	.loc	8 135 16	#@in 55
	sub_s	$f17, $f31, $f3
	.loc	8 136 29	#@in 55
	mul_s	$9, $f3, $18
	.loc	8 135 16	#@in 56
	sub_s	$f24, $17, $20
	.loc	8 136 29	#@in 56
	mul_s	$19, $20, $f29
	sub_s	$16, $16, $18
	.loc	8 136 25	#@in 55
	sub_s	$9, $f15, $9
	.loc	8 136 40	#@in 55
	mul_s	$18, $f17, $18
	sub_s	$f15, $f18, $f29
	.loc	8 136 25	#@in 56
	sub_s	$f18, $f9, $19
	.loc	8 136 40	#@in 56
	mul_s	$f29, $f24, $f29
	.loc	8 136 24	#@in 55
	sub_s	$f9, $9, $18
	.loc	8 136 51	#@in 55
	mul_s	$f3, $f3, $16
	.loc	8 136 24	#@in 56
	sub_s	$9, $f18, $f29
	.loc	8 136 51	#@in 56
	mul_s	$f18, $20, $f15
	.loc	8 136 12	#@in 55
	mul_s	$f17, $f17, $16
	.loc	8 136 23	#@in 55
	sub_s	$f3, $f9, $f3
	.loc	8 136 12	#@in 56
	mul_s	$f9, $f24, $f15
	.loc	8 136 23	#@in 56
	sub_s	$9, $9, $f18
	.loc	8 136 12	#@in 55
	sub_s	$f3, $f17, $f3
	.loc	8 136 12	#@in 56
	sub_s	$9, $f9, $9
	.loc	8 145 13	#@in 54
	sub_s	$f3, $f3, $9
.trax_main.72:
	.loc	8 143 15	#@in 57
	mul_s	$f9, $f11, $17
	.loc	8 143 23	#@in 57
	mul_s	$f15, $7, $f31
	.loc	8 143 15	#@in 57
	sub_s	$f18, $f9, $f15
	.loc	8 144 23	#@in 57
	c_eq_s	$f18, $zero
	bc1f	.trax_main.75.d
	.loc	8 204 14	#@in 50
	c_olt_s	$27, $zero
.trax_main.74:
	mul_s	$f17, $f16, $f11
	mul_s	$16, $f16, $17
	mul_s	$f24, $f16, $7
	mul_s	$f29, $f16, $f31
	sub_s	$f18, $f17, $f11
	sub_s	$9, $16, $17
	sub_s	$18, $f24, $7
	sub_s	$20, $f29, $f31
	sub_s	$f18, $f17, $f18
	sub_s	$16, $16, $9
	sub_s	$19, $f24, $18
	sub_s	$f24, $f29, $20
	sub_s	$f11, $f11, $f18
	.loc	8 136 29	#@in 58
	mul_s	$9, $f18, $16
	sub_s	$7, $7, $19
	.loc	8 136 29	#@in 59
	mul_s	$f29, $19, $f24
	sub_s	$f17, $17, $16
	.loc	8 136 25	#@in 58
	sub_s	$9, $f9, $9
	.loc	8 136 40	#@in 58
	mul_s	$16, $f11, $16
	sub_s	$f9, $f31, $f24
	.loc	8 136 25	#@in 59
	sub_s	$f29, $f15, $f29
	.loc	8 136 40	#@in 59
	mul_s	$f31, $7, $f24
	.loc	8 136 24	#@in 58
	sub_s	$f15, $9, $16
	.loc	8 136 51	#@in 58
	mul_s	$f18, $f18, $f17
	.loc	8 136 24	#@in 59
	sub_s	$9, $f29, $f31
	.loc	8 136 51	#@in 59
	mul_s	$f29, $19, $f9
	.loc	8 136 12	#@in 58
	mul_s	$f11, $f11, $f17
	.loc	8 136 23	#@in 58
	sub_s	$f15, $f15, $f18
	.loc	8 136 12	#@in 59
	mul_s	$7, $7, $f9
	.loc	8 136 23	#@in 59
	sub_s	$9, $9, $f29
	.loc	8 136 12	#@in 58
	sub_s	$f9, $f11, $f15
	.loc	8 136 12	#@in 59
	sub_s	$9, $7, $9
	.loc	8 145 13	#@in 57
	sub_s	$f18, $f9, $9
.trax_main.75:
	.loc	8 204 14	#@in 50
	c_olt_s	$27, $zero
.trax_main.75.d:
	bc1t	.trax_main.82.d
	.loc	8 204 52	#@in 50
	c_olt_s	$zero, $27
.trax_main.77:
	.loc	8 204 26	#@in 50
	c_olt_s	$f3, $zero
	bc1t	.trax_main.82.d
	.loc	8 204 52	#@in 50
	c_olt_s	$zero, $27
.trax_main.79:
	.loc	8 204 38	#@in 50
	c_olt_s	$f18, $zero
	bc1f	.trax_main.89.d
	.loc	8 206 17	#@in 50
	add_s	$7, $27, $f3
.trax_main.82:
	.loc	8 204 52	#@in 50
	c_olt_s	$zero, $27
.trax_main.82.d:
	bc1f	.trax_main.84
	lw	$9, 44($sp)
.trax_main.83:
	lw	$27, 44($sp)
	lw	$7, 44($sp)
	j	.trax_main.102
	move	$f6, $f19
.trax_main.84:
	.loc	8 204 64	#@in 50
	c_olt_s	$zero, $f3
	bc1f	.trax_main.86
	lw	$9, 44($sp)
.trax_main.85:
	lw	$27, 44($sp)
	lw	$7, 44($sp)
	j	.trax_main.102
	move	$f6, $f19
.trax_main.86:
	.loc	8 204 76	#@in 50
	c_olt_s	$zero, $f18
	bc1f	.trax_main.89
	lw	$9, 44($sp)
.trax_main.87:
	lw	$27, 44($sp)
	lw	$7, 44($sp)
	j	.trax_main.102
	move	$f6, $f19
.trax_main.89:
	.loc	8 206 17	#@in 50
	add_s	$7, $27, $f3
.trax_main.89.d:
	add_s	$7, $7, $f18
	.loc	8 207 11	#@in 50
	and_m	$f9, $7, $f8
	.loc	8 207 24	#@in 50
	c_olt_s	$zero, $f9
	bc1t	.trax_main.91.d
	mul_s	$f9, $f5, $f6
.trax_main.90:
	lw	$9, 44($sp)
	lw	$27, 44($sp)
	lw	$7, 44($sp)
	j	.trax_main.102
	move	$f6, $f19
.trax_main.91:
	mul_s	$f9, $f5, $f6
.trax_main.91.d:
	mul_s	$f11, $f5, $f22
	mul_s	$f9, $27, $f9
	mul_s	$f11, $f3, $f11
	mul_s	$f15, $f5, $22
	add_s	$f9, $f9, $f11
	mul_s	$f11, $f18, $f15
	.loc	8 211 16	#@in 50
	c_olt_s	$7, $zero
	bc1f	.trax_main.94
	add_s	$f9, $f9, $f11
.trax_main.92:
	.loc	8 211 29	#@in 50
	neg_s	$f9, $f9
.trax_main.94:
	.loc	8 212 16	#@in 50
	c_olt_s	$7, $zero
	bc1f	.trax_main.97
	move	$f15, $7
.trax_main.96:
	.loc	8 212 29	#@in 50
	neg_s	$f15, $7
.trax_main.97:
	mul_s	$f11, $zero, $f15
	.loc	8 213 16	#@in 50
	c_olt_s	$f11, $f9
	bc1t	.trax_main.99.d
	.loc	8 213 35	#@in 50
	mul_s	$f11, $f30, $f15
.trax_main.98:
	lw	$9, 44($sp)
	lw	$27, 44($sp)
	lw	$7, 44($sp)
	.loc	8 213 16	#@in 50
	j	.trax_main.102
	move	$f6, $f19
.trax_main.99:
	.loc	8 213 35	#@in 50
	mul_s	$f11, $f30, $f15
.trax_main.99.d:
	c_ole_s	$f9, $f11
	bc1t	.trax_main.101.d
	FPINV	$7, $7
.trax_main.100:
	lw	$9, 44($sp)
	lw	$27, 44($sp)
	lw	$7, 44($sp)
	j	.trax_main.102
	move	$f6, $f19
.trax_main.101:
	FPINV	$7, $7
.trax_main.101.d:
	mul_s	$f6, $f5, $f6
	mul_s	$f9, $f5, $f22
	mul_s	$f6, $27, $f6
	mul_s	$f9, $f3, $f9
	mul_s	$f11, $f5, $22
	add_s	$f6, $f6, $f9
	mul_s	$f9, $f18, $f11
	add_s	$f6, $f6, $f9
	.loc	8 216 15	#@in 50
	mul_s	$f6, $f6, $7
	.loc	8 232 12	#@in 50
	mul_s	$9, $27, $7
	.loc	8 233 12	#@in 50
	mul_s	$27, $f3, $7
	.loc	8 234 12	#@in 50
	mul_s	$7, $f18, $7
.trax_main.102:
	.loc	8 265 17	#@in 48
	c_olt_s	$f6, $f30
	bc1f	.trax_main.105
	nop
.trax_main.104:
	move	$f30, $f6
	sw	$24, 4($sp)
.trax_main.105:
	.loc	8 262 25	#@in 48
	bne	$24, $21, .trax_main.66
	addiu	$24, $24, 11
.trax_main.109:
	.loc	6 63 23	#@in 4
	beqz	$f7, .trax_main.114
	lw	$f11, 108($sp)
.trax_main.111:
	sll	$7, $f7, 2
	addu	$f3, $f28, $7
	.loc	6 66 17	#@in 4
	lw	$f3, -4($f3)
	.loc	6 66 31	#@in 4
	c_olt_s	$f3, $f30
	bc1f	.trax_main.109
	addiu	$f7, $f7, -1
.trax_main.112:
	addu	$f3, $fp, $7
	.loc	6 69 9	#@in 4
	j	.trax_main.49
	.loc	6 69 16	#@in 4
	lw	$f3, -4($f3)
.trax_main.114:
	.loc	7 53 57	#@in 61
	LOAD	$24, $f11, 0
	sw	$f11, 108($sp)
	.loc	7 53 73	#@in 61
	LOAD	$2, $f11, 1
	lw	$f20, 4($sp)
	.loc	2 20 22
	bgez	$f20, .trax_main.116
	.loc	7 53 89	#@in 61
	LOAD	$1, $f11, 2
.trax_main.115:
	lw	$12, 32($sp)
	lw	$27, 48($sp)
	lw	$4, 36($sp)
	lw	$6, 28($sp)
	lw	$7, 56($sp)
	lw	$f0, 40($sp)
	lw	$f17, 84($sp)
	.loc	2 20 22
	j	.trax_main.335
	lw	$16, 16($sp)
.trax_main.116:
	.loc	7 53 57	#@in 64
	LOAD	$25, $f20, 0
	.loc	7 53 73	#@in 64
	LOAD	$15, $f20, 1
	.loc	7 53 89	#@in 64
	LOAD	$12, $f20, 2
	.loc	7 53 57	#@in 65
	LOAD	$3, $f20, 3
	.loc	7 53 73	#@in 65
	LOAD	$2, $f20, 4
	.loc	7 53 89	#@in 65
	LOAD	$13, $f20, 5
	.loc	7 53 57	#@in 66
	LOAD	$1, $f20, 6
	.loc	7 53 73	#@in 66
	LOAD	$14, $f20, 7
	.loc	7 53 89	#@in 66
	LOAD	$f12, $f20, 8
	.loc	7 23 87	#@in 67
	sub_s	$f6, $2, $15
	.loc	7 23 98	#@in 67
	sub_s	$f18, $13, $12
	.loc	7 23 87	#@in 68
	sub_s	$f15, $14, $15
	.loc	7 23 98	#@in 68
	sub_s	$27, $f12, $12
	.loc	7 23 76	#@in 68
	sub_s	$f17, $1, $25
	.loc	7 23 76	#@in 67
	sub_s	$24, $3, $25
	.loc	7 31 15	#@in 69
	mul_s	$9, $f6, $27
	.loc	7 31 27	#@in 69
	mul_s	$4, $f18, $f15
	.loc	7 31 38	#@in 69
	mul_s	$5, $f18, $f17
	.loc	7 31 50	#@in 69
	mul_s	$27, $24, $27
	.loc	7 31 15	#@in 69
	sub_s	$f10, $9, $4
	.loc	7 31 38	#@in 69
	sub_s	$f11, $5, $27
	.loc	7 31 61	#@in 69
	mul_s	$f18, $24, $f15
	.loc	7 31 73	#@in 69
	mul_s	$24, $f6, $f17
	.loc	7 27 67	#@in 71
	mul_s	$9, $f10, $f10
	.loc	7 27 79	#@in 71
	mul_s	$27, $f11, $f11
	.loc	7 31 61	#@in 69
	sub_s	$f15, $f18, $24
	.loc	7 27 67	#@in 71
	add_s	$9, $9, $27
	.loc	7 27 91	#@in 71
	mul_s	$24, $f15, $f15
	.loc	7 27 67	#@in 71
	add_s	$9, $9, $24
	FPINVSQRT	$f17, $9
	.loc	7 25 72	#@in 72
	mul_s	$f30, $f10, $f17
	.loc	7 25 81	#@in 72
	mul_s	$f10, $f11, $f17
	.loc	7 27 67	#@in 74
	mul_s	$9, $f30, $f21
	.loc	7 27 79	#@in 74
	mul_s	$24, $f10, $f23
	.loc	7 25 90	#@in 72
	mul_s	$f0, $f15, $f17
	.loc	7 27 67	#@in 74
	add_s	$9, $9, $24
	.loc	7 27 91	#@in 74
	mul_s	$24, $f0, $f27
	.loc	7 27 67	#@in 74
	add_s	$9, $9, $24
	.loc	9 35 81	#@in 73
	c_olt_s	$zero, $9
	bc1f	.trax_main.119.d
	.loc	8 95 12	#@in 75
	c_ole_s	$f25, $f26
.trax_main.118:
	.loc	7 26 61	#@in 76
	neg_s	$f30, $f30
	.loc	7 26 67	#@in 76
	neg_s	$f10, $f10
	.loc	7 26 73	#@in 76
	neg_s	$f0, $f0
.trax_main.119:
	.loc	8 95 12	#@in 75
	c_ole_s	$f25, $f26
.trax_main.119.d:
	bc1f	.trax_main.124
	and_m	$9, $f27, $f8
.trax_main.121:
	c_ole_s	$9, $f26
	bc1f	.trax_main.124
	lw	$f3, 44($sp)
.trax_main.122:
	j	.trax_main.125
	lw	$f9, 72($sp)
.trax_main.124:
	and_m	$9, $f27, $f8
	c_ole_s	$9, $f25
	lw	$f9, 72($sp)
	move	$f3, $f9
	movt	$f3, $8, $fcc0
.trax_main.125:
	lw	$f9, 72($sp)
	.loc	8 96 12	#@in 75
	bne	$f3, $f9, .trax_main.127.d
	addiu	$f6, $f3, 1
.trax_main.126:
	lw	$f6, 44($sp)
	j	.trax_main.128
	lw	$f9, 72($sp)
.trax_main.127:
	addiu	$f6, $f3, 1
.trax_main.127.d:
	lw	$f9, 72($sp)
.trax_main.128:
	lw	$f9, 72($sp)
	.loc	8 97 12	#@in 75
	beq	$f6, $f9, .trax_main.131
	lw	$f11, 44($sp)
.trax_main.130:
	addiu	$f11, $f6, 1
.trax_main.131:
	.loc	8 89 59	#@in 77
	beqz	$f3, .trax_main.134
	move	$24, $f21
.trax_main.133:
	xori	$9, $f3, 1
	move	$24, $f27
	movz	$24, $f23, $9
.trax_main.134:
	c_olt_s	$24, $zero
	move	$27, $f6
	movt	$27, $f11, $fcc0
	.loc	8 89 59	#@in 78
	beqz	$27, .trax_main.137
	move	$4, $f21
.trax_main.136:
	xori	$9, $27, 1
	move	$4, $f27
	movz	$4, $f23, $9
.trax_main.137:
	c_olt_s	$24, $zero
	movt	$f11, $f6, $fcc0
	.loc	8 89 59	#@in 79
	bnez	$f11, .trax_main.139.d
	xori	$9, $f11, 1
.trax_main.138:
	j	.trax_main.140
	move	$f27, $f21
.trax_main.139:
	xori	$9, $f11, 1
.trax_main.139.d:
	movz	$f27, $f23, $9
.trax_main.140:
	.loc	8 89 59	#@in 80
	beqz	$27, .trax_main.143
	lw	$f1, 104($sp)
.trax_main.142:
	xori	$9, $27, 1
	move	$f1, $11
	movz	$f1, $10, $9
.trax_main.143:
	.loc	8 89 59	#@in 81
	beqz	$f11, .trax_main.146
	lw	$f2, 104($sp)
.trax_main.145:
	xori	$5, $f11, 1
	move	$f2, $11
	movz	$f2, $10, $5
.trax_main.146:
	.loc	8 89 59	#@in 82
	beqz	$f3, .trax_main.149
	lw	$6, 104($sp)
.trax_main.148:
	xori	$5, $f3, 1
	move	$6, $11
	movz	$6, $10, $5
.trax_main.149:
	.loc	10 48 12	#@in 83
	div_s	$f7, $4, $24
	.loc	10 48 12	#@in 84
	div_s	$f5, $f27, $24
	.loc	8 184 46	#@in 87
	addu	$f15, $f20, $f3
	.loc	8 186 57	#@in 87
	LOAD	$5, $f15, 3
	.loc	8 187 57	#@in 87
	LOAD	$4, $f15, 6
	.loc	8 184 14	#@in 87
	addu	$27, $f20, $27
	.loc	8 184 30	#@in 87
	addu	$f18, $f20, $f11
	.loc	8 186 17	#@in 87
	LOAD	$7, $27, 3
	.loc	8 186 37	#@in 87
	LOAD	$f6, $f18, 3
	.loc	8 187 17	#@in 87
	LOAD	$f3, $27, 6
	.loc	8 187 37	#@in 87
	LOAD	$9, $f18, 6
	.loc	8 197 52	#@in 87
	sub_s	$4, $4, $6
	.loc	8 196 52	#@in 87
	sub_s	$5, $5, $6
	.loc	8 197 16	#@in 87
	sub_s	$f3, $f3, $f1
	.loc	8 196 34	#@in 87
	sub_s	$f6, $f6, $f2
	.loc	8 197 34	#@in 87
	sub_s	$f9, $9, $f2
	.loc	8 200 21	#@in 87
	mul_s	$f11, $f7, $4
	.loc	8 199 43	#@in 87
	mul_s	$f17, $f5, $5
	.loc	8 200 43	#@in 87
	mul_s	$9, $f5, $4
	.loc	8 196 16	#@in 87
	sub_s	$7, $7, $f1
	.loc	8 199 21	#@in 87
	mul_s	$16, $f7, $5
	.loc	8 200 16	#@in 87
	sub_s	$f3, $f3, $f11
	.loc	8 199 38	#@in 87
	sub_s	$f11, $f6, $f17
	.loc	8 200 38	#@in 87
	sub_s	$f6, $f9, $9
	.loc	8 199 16	#@in 87
	sub_s	$7, $7, $16
	.loc	8 185 17	#@in 87
	LOAD	$f9, $27, 0
	.loc	8 185 57	#@in 87
	LOAD	$16, $f15, 0
	.loc	8 143 15	#@in 88
	mul_s	$17, $f3, $f11
	.loc	8 143 23	#@in 88
	mul_s	$f15, $f6, $7
	.loc	8 143 15	#@in 88
	sub_s	$27, $17, $f15
	.loc	8 144 23	#@in 88
	c_eq_s	$27, $zero
	bc1f	.trax_main.152
	.loc	8 185 37	#@in 87
	LOAD	$f18, $f18, 0
.trax_main.151:
	.loc	8 133 16	#@in 89
	mul_s	$f17, $f16, $f3
	.loc	8 133 34	#@in 89
	mul_s	$18, $f16, $f11
	.loc	8 133 16	#@in 90
	mul_s	$19, $f16, $f6
	.loc	8 133 34	#@in 90
	mul_s	$20, $f16, $7
	.loc	8 134 22	#@in 89
	sub_s	$9, $f17, $f3
	.loc	8 134 42	#@in 89
	sub_s	$21, $18, $f11
	.loc	8 134 22	#@in 90
	sub_s	$23, $19, $f6
	.loc	8 134 42	#@in 90
	sub_s	$fp, $20, $7
	.loc	8 134 16	#@in 89
	sub_s	$27, $f17, $9
	.loc	8 134 36	#@in 89
	sub_s	$22, $18, $21
	.loc	8 134 16	#@in 90
	sub_s	$18, $19, $23
	.loc	8 134 36	#@in 90
	sub_s	$21, $20, $fp
	.loc	8 135 16	#@in 89
	sub_s	$f17, $f3, $27
	.loc	8 136 29	#@in 89
	mul_s	$9, $27, $22
	.loc	8 135 16	#@in 90
	sub_s	$19, $f6, $18
	.loc	8 136 29	#@in 90
	mul_s	$23, $18, $21
	.loc	8 135 29	#@in 89
	sub_s	$20, $f11, $22
	.loc	8 136 25	#@in 89
	sub_s	$9, $17, $9
	.loc	8 136 40	#@in 89
	mul_s	$22, $f17, $22
	.loc	8 135 29	#@in 90
	sub_s	$17, $7, $21
	.loc	8 136 25	#@in 90
	sub_s	$23, $f15, $23
	.loc	8 136 40	#@in 90
	mul_s	$21, $19, $21
	.loc	8 136 24	#@in 89
	sub_s	$f15, $9, $22
	.loc	8 136 51	#@in 89
	mul_s	$9, $27, $20
	.loc	8 136 24	#@in 90
	sub_s	$27, $23, $21
	.loc	8 136 51	#@in 90
	mul_s	$18, $18, $17
	.loc	8 136 12	#@in 89
	mul_s	$f17, $f17, $20
	.loc	8 136 23	#@in 89
	sub_s	$f15, $f15, $9
	.loc	8 136 12	#@in 90
	mul_s	$9, $19, $17
	.loc	8 136 23	#@in 90
	sub_s	$27, $27, $18
	.loc	8 136 12	#@in 89
	sub_s	$f15, $f17, $f15
	.loc	8 136 12	#@in 90
	sub_s	$f17, $9, $27
	.loc	8 145 13	#@in 88
	sub_s	$27, $f15, $f17
.trax_main.152:
	.loc	8 195 52	#@in 87
	sub_s	$6, $16, $6
	.loc	8 195 16	#@in 87
	sub_s	$f1, $f9, $f1
	.loc	8 198 21	#@in 87
	mul_s	$f7, $f7, $6
	.loc	8 195 34	#@in 87
	sub_s	$f2, $f18, $f2
	.loc	8 198 43	#@in 87
	mul_s	$f5, $f5, $6
	.loc	8 198 16	#@in 87
	sub_s	$f1, $f1, $f7
	.loc	8 198 38	#@in 87
	sub_s	$f18, $f2, $f5
	.loc	8 143 15	#@in 91
	mul_s	$f7, $f1, $f6
	.loc	8 143 23	#@in 91
	mul_s	$f2, $f18, $f3
	.loc	8 143 15	#@in 91
	sub_s	$f5, $f7, $f2
	.loc	8 144 23	#@in 91
	c_eq_s	$f5, $zero
	bc1f	.trax_main.155
	nop
.trax_main.154:
	.loc	8 133 16	#@in 92
	mul_s	$f5, $f16, $f1
	mul_s	$f9, $f16, $f6
	.loc	8 133 16	#@in 93
	mul_s	$f15, $f16, $f18
	mul_s	$f17, $f16, $f3
	.loc	8 134 22	#@in 92
	sub_s	$9, $f5, $f1
	sub_s	$16, $f9, $f6
	.loc	8 134 22	#@in 93
	sub_s	$18, $f15, $f18
	sub_s	$19, $f17, $f3
	.loc	8 134 16	#@in 92
	sub_s	$f5, $f5, $9
	sub_s	$17, $f9, $16
	.loc	8 134 16	#@in 93
	sub_s	$f9, $f15, $18
	sub_s	$16, $f17, $19
	.loc	8 135 16	#@in 92
	sub_s	$f15, $f1, $f5
	.loc	8 136 29	#@in 92
	mul_s	$18, $f5, $17
	.loc	8 135 16	#@in 93
	sub_s	$f17, $f18, $f9
	.loc	8 136 29	#@in 93
	mul_s	$9, $f9, $16
	sub_s	$f6, $f6, $17
	.loc	8 136 25	#@in 92
	sub_s	$f7, $f7, $18
	.loc	8 136 40	#@in 92
	mul_s	$17, $f15, $17
	sub_s	$f3, $f3, $16
	.loc	8 136 25	#@in 93
	sub_s	$f2, $f2, $9
	.loc	8 136 40	#@in 93
	mul_s	$16, $f17, $16
	.loc	8 136 24	#@in 92
	sub_s	$f7, $f7, $17
	.loc	8 136 51	#@in 92
	mul_s	$9, $f5, $f6
	.loc	8 136 24	#@in 93
	sub_s	$f2, $f2, $16
	.loc	8 136 51	#@in 93
	mul_s	$f5, $f9, $f3
	.loc	8 136 12	#@in 92
	mul_s	$f9, $f15, $f6
	.loc	8 136 23	#@in 92
	sub_s	$f15, $f7, $9
	.loc	8 136 12	#@in 93
	mul_s	$f3, $f17, $f3
	.loc	8 136 23	#@in 93
	sub_s	$f2, $f2, $f5
	.loc	8 136 12	#@in 92
	sub_s	$f5, $f9, $f15
	.loc	8 136 12	#@in 93
	sub_s	$f2, $f3, $f2
	.loc	8 145 13	#@in 91
	sub_s	$f5, $f5, $f2
.trax_main.155:
	.loc	8 143 15	#@in 94
	mul_s	$f6, $7, $f18
	.loc	8 143 23	#@in 94
	mul_s	$f3, $f11, $f1
	.loc	8 143 15	#@in 94
	sub_s	$f2, $f6, $f3
	.loc	8 144 23	#@in 94
	c_eq_s	$f2, $zero
	bc1f	.trax_main.158.d
	.loc	8 204 14	#@in 87
	c_olt_s	$27, $zero
.trax_main.157:
	mul_s	$f2, $f16, $7
	mul_s	$f7, $f16, $f18
	mul_s	$f9, $f16, $f11
	mul_s	$f15, $f16, $f1
	sub_s	$f17, $f2, $7
	sub_s	$9, $f7, $f18
	sub_s	$16, $f9, $f11
	sub_s	$17, $f15, $f1
	sub_s	$f2, $f2, $f17
	sub_s	$f17, $f7, $9
	sub_s	$f7, $f9, $16
	sub_s	$f15, $f15, $17
	sub_s	$f9, $7, $f2
	.loc	8 136 29	#@in 95
	mul_s	$16, $f2, $f17
	sub_s	$7, $f11, $f7
	.loc	8 136 29	#@in 96
	mul_s	$9, $f7, $f15
	sub_s	$f11, $f18, $f17
	.loc	8 136 25	#@in 95
	sub_s	$f6, $f6, $16
	.loc	8 136 40	#@in 95
	mul_s	$f17, $f9, $f17
	sub_s	$f1, $f1, $f15
	.loc	8 136 25	#@in 96
	sub_s	$f3, $f3, $9
	.loc	8 136 40	#@in 96
	mul_s	$f18, $7, $f15
	.loc	8 136 24	#@in 95
	sub_s	$f6, $f6, $f17
	.loc	8 136 51	#@in 95
	mul_s	$f15, $f2, $f11
	.loc	8 136 24	#@in 96
	sub_s	$f2, $f3, $f18
	.loc	8 136 51	#@in 96
	mul_s	$f3, $f7, $f1
	.loc	8 136 12	#@in 95
	mul_s	$f9, $f9, $f11
	.loc	8 136 23	#@in 95
	sub_s	$f11, $f6, $f15
	.loc	8 136 12	#@in 96
	mul_s	$7, $7, $f1
	.loc	8 136 23	#@in 96
	sub_s	$f1, $f2, $f3
	.loc	8 136 12	#@in 95
	sub_s	$f2, $f9, $f11
	.loc	8 136 12	#@in 96
	sub_s	$7, $7, $f1
	.loc	8 145 13	#@in 94
	sub_s	$f2, $f2, $7
.trax_main.158:
	.loc	8 204 14	#@in 87
	c_olt_s	$27, $zero
.trax_main.158.d:
	bc1t	.trax_main.165.d
	.loc	8 204 52	#@in 87
	c_olt_s	$zero, $27
.trax_main.160:
	.loc	8 204 26	#@in 87
	c_olt_s	$f5, $zero
	bc1t	.trax_main.165.d
	.loc	8 204 52	#@in 87
	c_olt_s	$zero, $27
.trax_main.162:
	.loc	8 204 38	#@in 87
	c_olt_s	$f2, $zero
	bc1f	.trax_main.172.d
	.loc	8 206 17	#@in 87
	add_s	$f9, $27, $f5
.trax_main.165:
	.loc	8 204 52	#@in 87
	c_olt_s	$zero, $27
.trax_main.165.d:
	bc1f	.trax_main.167
	lw	$f11, 44($sp)
.trax_main.166:
	lw	$f15, 44($sp)
	move	$f17, $f19
	j	.trax_main.185
	lw	$f18, 44($sp)
.trax_main.167:
	.loc	8 204 64	#@in 87
	c_olt_s	$zero, $f5
	bc1f	.trax_main.169
	lw	$f11, 44($sp)
.trax_main.168:
	lw	$f15, 44($sp)
	move	$f17, $f19
	j	.trax_main.185
	lw	$f18, 44($sp)
.trax_main.169:
	.loc	8 204 76	#@in 87
	c_olt_s	$zero, $f2
	bc1f	.trax_main.172
	lw	$f11, 44($sp)
.trax_main.170:
	lw	$f15, 44($sp)
	move	$f17, $f19
	j	.trax_main.185
	lw	$f18, 44($sp)
.trax_main.172:
	.loc	8 206 17	#@in 87
	add_s	$f9, $27, $f5
.trax_main.172.d:
	add_s	$7, $f9, $f2
	.loc	8 207 11	#@in 87
	and_m	$f9, $7, $f8
	.loc	8 207 24	#@in 87
	c_olt_s	$zero, $f9
	bc1t	.trax_main.174.d
	FPINV	$f7, $24
.trax_main.173:
	lw	$f11, 44($sp)
	lw	$f15, 44($sp)
	move	$f17, $f19
	j	.trax_main.185
	lw	$f18, 44($sp)
.trax_main.174:
	FPINV	$f7, $24
.trax_main.174.d:
	mul_s	$f15, $f7, $6
	mul_s	$f17, $f7, $5
	mul_s	$f11, $27, $f15
	mul_s	$f15, $f5, $f17
	mul_s	$f17, $f7, $4
	add_s	$f11, $f11, $f15
	mul_s	$f15, $f2, $f17
	.loc	8 211 16	#@in 87
	c_olt_s	$7, $zero
	bc1f	.trax_main.177
	add_s	$f1, $f11, $f15
.trax_main.175:
	.loc	8 211 29	#@in 87
	neg_s	$f1, $f1
.trax_main.177:
	.loc	8 212 16	#@in 87
	c_olt_s	$7, $zero
	bc1f	.trax_main.180
	move	$f3, $7
.trax_main.179:
	.loc	8 212 29	#@in 87
	neg_s	$f3, $7
.trax_main.180:
	mul_s	$f17, $zero, $f3
	.loc	8 213 16	#@in 87
	c_olt_s	$f17, $f1
	bc1t	.trax_main.182.d
	mul_s	$9, $f19, $f3
.trax_main.181:
	lw	$f11, 44($sp)
	lw	$f15, 44($sp)
	move	$f17, $f19
	j	.trax_main.185
	lw	$f18, 44($sp)
.trax_main.182:
	mul_s	$9, $f19, $f3
.trax_main.182.d:
	.loc	8 213 35	#@in 87
	c_ole_s	$f1, $9
	bc1t	.trax_main.184.d
	FPINV	$f15, $24
.trax_main.183:
	lw	$f11, 44($sp)
	lw	$f15, 44($sp)
	move	$f17, $f19
	j	.trax_main.185
	lw	$f18, 44($sp)
.trax_main.184:
	FPINV	$f15, $24
.trax_main.184.d:
	FPINV	$f9, $7
	mul_s	$9, $f15, $6
	mul_s	$24, $f15, $5
	mul_s	$9, $27, $9
	mul_s	$24, $f5, $24
	mul_s	$4, $f15, $4
	add_s	$f18, $9, $24
	mul_s	$9, $f2, $4
	.loc	8 232 12	#@in 87
	mul_s	$f11, $27, $f9
	add_s	$9, $f18, $9
	.loc	8 233 12	#@in 87
	mul_s	$f15, $f5, $f9
	.loc	8 216 15	#@in 87
	mul_s	$f17, $9, $f9
	.loc	8 234 12	#@in 87
	mul_s	$f18, $f2, $f9
.trax_main.185:
	.loc	7 25 72	#@in 97
	mul_s	$25, $25, $f11
	.loc	7 25 72	#@in 98
	mul_s	$27, $3, $f15
	.loc	7 25 81	#@in 97
	mul_s	$15, $15, $f11
	.loc	7 25 81	#@in 98
	mul_s	$24, $2, $f15
	.loc	9 81 31	#@in 19
	and_m	$2, $25, $f8
	.loc	9 81 45	#@in 19
	and_m	$3, $27, $f8
	.loc	7 25 72	#@in 99
	mul_s	$1, $1, $f18
	.loc	9 82 31	#@in 19
	and_m	$f17, $15, $f8
	.loc	9 82 45	#@in 19
	and_m	$9, $24, $f8
	.loc	7 25 81	#@in 99
	mul_s	$14, $14, $f18
	.loc	7 25 90	#@in 97
	mul_s	$f1, $12, $f11
	.loc	7 25 90	#@in 98
	mul_s	$f2, $13, $f15
	.loc	9 81 31	#@in 19
	add_s	$12, $2, $3
	.loc	9 82 31	#@in 19
	add_s	$f15, $f17, $9
	.loc	9 81 59	#@in 19
	and_m	$9, $1, $f8
	.loc	9 82 59	#@in 19
	and_m	$13, $14, $f8
	.loc	9 83 31	#@in 19
	and_m	$f9, $f1, $f8
	.loc	9 83 45	#@in 19
	and_m	$f11, $f2, $f8
	.loc	7 25 90	#@in 99
	mul_s	$f7, $f12, $f18
	.loc	9 81 31	#@in 19
	add_s	$9, $12, $9
	.loc	9 82 31	#@in 19
	add_s	$12, $f15, $13
	.loc	9 83 31	#@in 19
	add_s	$f11, $f9, $f11
	.loc	9 83 59	#@in 19
	and_m	$f15, $f7, $f8
	lw	$f24, 100($sp)
	mul_s	$9, $f24, $9
	mul_s	$12, $f24, $12
	.loc	9 83 31	#@in 19
	add_s	$f15, $f11, $f15
	.loc	9 84 15	#@in 19
	and_m	$13, $f30, $f8
	.loc	9 84 33	#@in 19
	and_m	$2, $f10, $f8
	.loc	9 84 15	#@in 19
	mul_s	$9, $13, $9
	.loc	9 84 33	#@in 19
	mul_s	$12, $2, $12
	mul_s	$f17, $f24, $f15
	.loc	9 84 51	#@in 19
	and_m	$13, $f0, $f8
	.loc	9 84 15	#@in 19
	add_s	$f18, $9, $12
	.loc	9 84 51	#@in 19
	mul_s	$9, $13, $f17
	add_s	$f15, $25, $27
	.loc	9 84 15	#@in 19
	add_s	$12, $f18, $9
	add_s	$f17, $f15, $1
	.loc	9 85 33	#@in 19
	mul_s	$f15, $12, $f30
	.loc	9 60 12	#@in 100
	c_olt_s	$zero, $f15
	bc1f	.trax_main.191
	add_s	$f21, $f17, $f15
.trax_main.186:
	.loc	9 44 15	#@in 101
	and_m	$f6, $f21, $f8
	lw	$f31, 96($sp)
	.loc	9 45 13	#@in 101
	c_olt_s	$f6, $f31
	bc1f	.trax_main.188
	lw	$f17, 84($sp)
.trax_main.187:
	sw	$f31, 96($sp)
	.loc	9 46 16	#@in 101
	j	.trax_main.199
	add_s	$f21, $f21, $8
.trax_main.188:
	lw	$f24, 92($sp)
	.loc	9 47 13	#@in 101
	c_olt_s	$f6, $f24
	bc1f	.trax_main.190
	sw	$f31, 96($sp)
.trax_main.189:
	lw	$19, 88($sp)
	sw	$f24, 92($sp)
	mul_s	$f6, $f21, $19
	.loc	9 49 21	#@in 101
	and_m	$f9, $f6, $f8
	lw	$f17, 84($sp)
	mul_s	$f9, $f9, $f17
	.loc	9 49 17	#@in 101
	add_s	$f9, $f6, $f9
	lw	$9, 80($sp)
	.loc	9 49 16	#@in 101
	j	.trax_main.199
	mul_s	$f21, $f9, $9
.trax_main.190:
	lw	$f17, 84($sp)
	sw	$f24, 92($sp)
	mul_s	$f18, $f6, $f17
	.loc	9 51 12	#@in 101
	j	.trax_main.199
	add_s	$f21, $f21, $f18
.trax_main.191:
	.loc	9 60 45	#@in 100
	c_olt_s	$f15, $zero
	bc1f	.trax_main.199
	lw	$f17, 84($sp)
.trax_main.192:
	.loc	9 54 70	#@in 102
	neg_s	$9, $f21
	.loc	9 44 15	#@in 103
	and_m	$13, $9, $f8
	lw	$f31, 96($sp)
	.loc	9 45 13	#@in 103
	c_olt_s	$13, $f31
	bc1t	.trax_main.197
	add_s	$f15, $9, $8
.trax_main.194:
	lw	$f24, 92($sp)
	.loc	9 47 13	#@in 103
	c_olt_s	$13, $f24
	bc1f	.trax_main.196
	lw	$19, 88($sp)
.trax_main.195:
	mul_s	$9, $9, $19
	.loc	9 49 21	#@in 103
	and_m	$13, $9, $f8
	mul_s	$13, $13, $f17
	.loc	9 49 17	#@in 103
	add_s	$9, $9, $13
	lw	$13, 80($sp)
	.loc	9 49 16	#@in 103
	j	.trax_main.197
	mul_s	$f15, $9, $13
.trax_main.196:
	mul_s	$13, $13, $f17
	.loc	9 51 12	#@in 103
	add_s	$f15, $9, $13
.trax_main.197:
	.loc	9 54 55	#@in 102
	neg_s	$f21, $f15
.trax_main.199:
	add_s	$13, $15, $24
	.loc	9 85 61	#@in 19
	mul_s	$9, $12, $f10
	add_s	$13, $13, $14
	.loc	9 60 12	#@in 104
	c_olt_s	$zero, $9
	bc1f	.trax_main.205
	add_s	$f27, $13, $9
.trax_main.200:
	.loc	9 44 15	#@in 105
	and_m	$f18, $f27, $f8
	lw	$f31, 96($sp)
	.loc	9 45 13	#@in 105
	c_olt_s	$f18, $f31
	bc1f	.trax_main.202.d
	lw	$f24, 92($sp)
.trax_main.201:
	.loc	9 46 16	#@in 105
	j	.trax_main.213
	add_s	$f27, $f27, $8
.trax_main.202:
	lw	$f24, 92($sp)
.trax_main.202.d:
	.loc	9 47 13	#@in 105
	c_olt_s	$f18, $f24
	bc1f	.trax_main.204
	lw	$19, 88($sp)
.trax_main.203:
	mul_s	$f18, $f27, $19
	.loc	9 49 21	#@in 105
	and_m	$9, $f18, $f8
	mul_s	$9, $9, $f17
	.loc	9 49 17	#@in 105
	add_s	$9, $f18, $9
	lw	$7, 80($sp)
	.loc	9 49 16	#@in 105
	j	.trax_main.213
	mul_s	$f27, $9, $7
.trax_main.204:
	mul_s	$9, $f18, $f17
	.loc	9 51 12	#@in 105
	j	.trax_main.213
	add_s	$f27, $f27, $9
.trax_main.205:
	.loc	9 60 45	#@in 104
	c_olt_s	$9, $zero
	bc1f	.trax_main.213
	.loc	9 54 70	#@in 106
	neg_s	$9, $f27
.trax_main.206:
	.loc	9 44 15	#@in 107
	and_m	$13, $9, $f8
	lw	$f31, 96($sp)
	.loc	9 45 13	#@in 107
	c_olt_s	$13, $f31
	bc1t	.trax_main.211
	add_s	$27, $9, $8
.trax_main.208:
	lw	$f24, 92($sp)
	.loc	9 47 13	#@in 107
	c_olt_s	$13, $f24
	bc1f	.trax_main.210
	lw	$19, 88($sp)
.trax_main.209:
	mul_s	$9, $9, $19
	.loc	9 49 21	#@in 107
	and_m	$13, $9, $f8
	mul_s	$13, $13, $f17
	.loc	9 49 17	#@in 107
	add_s	$13, $9, $13
	lw	$9, 80($sp)
	.loc	9 49 16	#@in 107
	j	.trax_main.211
	mul_s	$27, $13, $9
.trax_main.210:
	mul_s	$27, $13, $f17
	.loc	9 51 12	#@in 107
	add_s	$27, $9, $27
.trax_main.211:
	.loc	9 54 55	#@in 106
	neg_s	$f27, $27
.trax_main.213:
	add_s	$13, $f1, $f2
	.loc	9 85 89	#@in 19
	mul_s	$9, $12, $f0
	add_s	$12, $13, $f7
	.loc	9 60 12	#@in 20
	c_olt_s	$zero, $9
	bc1f	.trax_main.219
	add_s	$f23, $12, $9
.trax_main.214:
	.loc	9 44 15	#@in 21
	and_m	$9, $f23, $f8
	lw	$f31, 96($sp)
	.loc	9 45 13	#@in 21
	c_olt_s	$9, $f31
	bc1f	.trax_main.216
	lw	$f3, 76($sp)
.trax_main.215:
	.loc	9 46 16	#@in 21
	j	.trax_main.227
	add_s	$f23, $f23, $8
.trax_main.216:
	lw	$f24, 92($sp)
	.loc	9 47 13	#@in 21
	c_olt_s	$9, $f24
	bc1f	.trax_main.218
	lw	$19, 88($sp)
.trax_main.217:
	mul_s	$9, $f23, $19
	.loc	9 49 21	#@in 21
	and_m	$12, $9, $f8
	mul_s	$12, $12, $f17
	.loc	9 49 17	#@in 21
	add_s	$9, $9, $12
	lw	$12, 80($sp)
	mul_s	$f23, $9, $12
	.loc	9 49 16	#@in 21
	j	.trax_main.227
	lw	$f3, 76($sp)
.trax_main.218:
	mul_s	$9, $9, $f17
	.loc	9 51 12	#@in 21
	add_s	$f23, $f23, $9
	j	.trax_main.227
	lw	$f3, 76($sp)
.trax_main.219:
	.loc	9 60 45	#@in 20
	c_olt_s	$9, $zero
	bc1f	.trax_main.226
	.loc	9 54 70	#@in 108
	neg_s	$9, $f23
.trax_main.220:
	.loc	9 44 15	#@in 109
	and_m	$27, $9, $f8
	lw	$f31, 96($sp)
	.loc	9 45 13	#@in 109
	c_olt_s	$27, $f31
	bc1t	.trax_main.225
	add_s	$12, $9, $8
.trax_main.222:
	lw	$f24, 92($sp)
	.loc	9 47 13	#@in 109
	c_olt_s	$27, $f24
	bc1f	.trax_main.224
	lw	$19, 88($sp)
.trax_main.223:
	mul_s	$27, $9, $19
	.loc	9 49 21	#@in 109
	and_m	$2, $27, $f8
	mul_s	$2, $2, $f17
	.loc	9 49 17	#@in 109
	add_s	$1, $27, $2
	lw	$9, 80($sp)
	.loc	9 49 16	#@in 109
	j	.trax_main.225
	mul_s	$12, $1, $9
.trax_main.224:
	mul_s	$f1, $27, $f17
	.loc	9 51 12	#@in 109
	add_s	$12, $9, $f1
.trax_main.225:
	.loc	9 54 55	#@in 108
	neg_s	$f23, $12
	.loc	9 60 45	#@in 20
	j	.trax_main.227
	lw	$f3, 76($sp)
.trax_main.226:
	lw	$f3, 76($sp)
.trax_main.227:
	.loc	7 53 57	#@in 111
	LOAD	$12, $f3, 0
	sw	$f3, 76($sp)
	.loc	7 53 73	#@in 111
	LOAD	$13, $f3, 1
	.loc	7 53 89	#@in 111
	LOAD	$9, $f3, 2
	.loc	7 23 76	#@in 113
	sub_s	$12, $12, $f21
	.loc	7 23 87	#@in 113
	sub_s	$13, $13, $f27
	.loc	7 27 67	#@in 115
	mul_s	$15, $12, $12
	.loc	7 27 79	#@in 115
	mul_s	$24, $13, $13
	.loc	7 23 98	#@in 113
	sub_s	$14, $9, $f23
	.loc	7 27 67	#@in 115
	add_s	$15, $15, $24
	.loc	7 27 91	#@in 115
	mul_s	$24, $14, $14
	.loc	7 27 67	#@in 115
	add_s	$24, $15, $24
	FPINVSQRT	$15, $24
	.loc	10 58 12	#@in 116
	FPSQRT	$f25, $24
	.loc	7 25 72	#@in 117
	mul_s	$f5, $12, $15
	.loc	7 25 81	#@in 117
	mul_s	$f3, $13, $15
	.loc	7 27 67	#@in 118
	mul_s	$12, $f30, $f5
	.loc	7 27 79	#@in 118
	mul_s	$24, $f10, $f3
	.loc	7 25 90	#@in 117
	mul_s	$f2, $14, $15
	.loc	7 27 67	#@in 118
	add_s	$12, $12, $24
	.loc	7 27 91	#@in 118
	mul_s	$13, $f0, $f2
	.loc	7 27 67	#@in 118
	add_s	$9, $12, $13
	.loc	4 85 16	#@in 5
	c_ole_s	$9, $zero
	bc1f	.trax_main.229
	lw	$27, 48($sp)
.trax_main.228:
	lw	$9, 44($sp)
	j	.trax_main.334
	lw	$7, 56($sp)
.trax_main.229:
	.loc	8 94 16	#@in 119
	and_m	$12, $f5, $f8
	.loc	8 94 37	#@in 119
	and_m	$13, $f3, $f8
	.loc	8 95 12	#@in 18
	c_ole_s	$13, $12
	bc1f	.trax_main.234
	sw	$9, 8($sp)
.trax_main.231:
	.loc	8 94 58	#@in 119
	and_m	$27, $f2, $f8
	.loc	8 95 12	#@in 18
	c_ole_s	$27, $12
	bc1f	.trax_main.234
	lw	$f9, 72($sp)
.trax_main.232:
	j	.trax_main.235
	lw	$f28, 44($sp)
.trax_main.234:
	and_m	$3, $f2, $f8
	c_ole_s	$3, $13
	lw	$f9, 72($sp)
	move	$f28, $f9
	movt	$f28, $8, $fcc0
.trax_main.235:
	lw	$f9, 72($sp)
	.loc	8 96 12	#@in 18
	bne	$f28, $f9, .trax_main.237.d
	addiu	$14, $f28, 1
.trax_main.236:
	lw	$14, 44($sp)
	j	.trax_main.238
	lw	$f9, 72($sp)
.trax_main.237:
	addiu	$14, $f28, 1
.trax_main.237.d:
	lw	$f9, 72($sp)
.trax_main.238:
	lw	$f9, 72($sp)
	.loc	8 97 12	#@in 18
	beq	$14, $f9, .trax_main.241
	lw	$f30, 44($sp)
.trax_main.240:
	addiu	$f30, $14, 1
.trax_main.241:
	.loc	8 89 59	#@in 120
	beqz	$f28, .trax_main.244
	move	$24, $f5
.trax_main.243:
	xori	$f6, $f28, 1
	move	$24, $f2
	movz	$24, $f3, $f6
.trax_main.244:
	c_olt_s	$24, $zero
	move	$fp, $14
	movt	$fp, $f30, $fcc0
	.loc	8 89 59	#@in 121
	beqz	$fp, .trax_main.247
	move	$27, $f5
.trax_main.246:
	xori	$f9, $fp, 1
	move	$27, $f2
	movz	$27, $f3, $f9
.trax_main.247:
	c_olt_s	$24, $zero
	movt	$f30, $14, $fcc0
	.loc	8 89 59	#@in 122
	beqz	$f30, .trax_main.250
	move	$2, $f5
.trax_main.249:
	xori	$f15, $f30, 1
	move	$2, $f2
	movz	$2, $f3, $f15
.trax_main.250:
	.loc	8 89 59	#@in 123
	beqz	$fp, .trax_main.253
	move	$23, $f21
.trax_main.252:
	xori	$f18, $fp, 1
	move	$23, $f23
	movz	$23, $f27, $f18
.trax_main.253:
	.loc	8 89 59	#@in 124
	beqz	$f30, .trax_main.256
	move	$f0, $f21
.trax_main.255:
	xori	$9, $f30, 1
	move	$f0, $f23
	movz	$f0, $f27, $9
.trax_main.256:
	.loc	8 89 59	#@in 125
	beqz	$f28, .trax_main.259
	move	$f10, $f21
.trax_main.258:
	xori	$9, $f28, 1
	move	$f10, $f23
	movz	$f10, $f27, $9
.trax_main.259:
	.loc	5 31 16	#@in 127
	sub_s	$9, $f21, $f21
	.loc	5 31 38	#@in 127
	sub_s	$15, $f27, $f27
	.loc	5 31 60	#@in 127
	sub_s	$14, $f23, $f23
	add_s	$15, $9, $15
	.loc	5 31 82	#@in 127
	sub_s	$9, $f5, $f5
	add_s	$15, $15, $14
	.loc	5 31 104	#@in 127
	sub_s	$14, $f3, $f3
	add_s	$9, $15, $9
	.loc	5 31 126	#@in 127
	sub_s	$15, $f2, $f2
	add_s	$9, $9, $14
	add_s	$9, $9, $15
	.loc	5 32 12	#@in 127
	c_eq_s	$9, $zero
	bc1f	.trax_main.262
	lw	$9, 44($sp)
.trax_main.261:
	.loc	5 32 25	#@in 127
	add_s	$9, $12, $13
	and_m	$12, $f2, $f8
	add_s	$9, $9, $12
	c_olt_s	$zero, $9
	move	$9, $8
	movf	$9, $zero, $fcc0
.trax_main.262:
	.loc	5 44 12	#@in 126
	beqz	$9, .trax_main.265
	lw	$9, 44($sp)
.trax_main.264:
	c_ole_s	$zero, $f25
	move	$9, $8
	movf	$9, $zero, $fcc0
.trax_main.265:
	.loc	6 84 10	#@in 7
	bnez	$9, .trax_main.267
	lw	$9, 8($sp)
.trax_main.266:
	lw	$12, 44($sp)
	lw	$27, 48($sp)
	lw	$7, 56($sp)
	j	.trax_main.333
	lw	$f18, 44($sp)
.trax_main.267:
	FPINV	$f1, $f5
	FPINV	$f5, $f3
	FPINV	$f12, $f2
	c_olt_s	$f1, $zero
	lw	$f18, 44($sp)
	lw	$17, 24($sp)
	move	$f2, $f18
	movt	$f2, $17, $fcc0
	c_olt_s	$f5, $zero
	move	$12, $f18
	movt	$12, $17, $fcc0
	subu	$13, $17, $f2
	c_olt_s	$f12, $zero
	.loc	5 71 59	#@in 129
	addu	$9, $26, $13
	lw	$f6, 68($sp)
	subu	$14, $f6, $12
	move	$15, $f18
	movt	$15, $17, $fcc0
	LOAD	$f18, $9, 0
	.loc	5 72 63	#@in 129
	addu	$9, $26, $14
	lw	$22, 64($sp)
	subu	$25, $22, $15
	.loc	5 71 17	#@in 129
	addu	$3, $26, $f2
	.loc	5 72 63	#@in 129
	LOAD	$1, $9, 0
	.loc	5 73 63	#@in 129
	addu	$9, $26, $25
	.loc	5 71 17	#@in 129
	LOAD	$5, $3, 0
	addu	$3, $26, $12
	.loc	5 73 63	#@in 129
	LOAD	$6, $9, 0
	.loc	5 72 17	#@in 129
	LOAD	$4, $3, 1
	addu	$3, $26, $15
	.loc	5 73 17	#@in 129
	LOAD	$3, $3, 2
	.loc	5 71 59	#@in 129
	sub_s	$7, $f18, $f21
	.loc	5 72 63	#@in 129
	sub_s	$9, $1, $f27
	.loc	5 71 17	#@in 129
	sub_s	$5, $5, $f21
	.loc	5 73 63	#@in 129
	sub_s	$6, $6, $f23
	.loc	5 71 58	#@in 129
	mul_s	$f3, $7, $f1
	.loc	5 72 17	#@in 129
	sub_s	$4, $4, $f27
	.loc	5 72 62	#@in 129
	mul_s	$7, $9, $f5
	.loc	5 73 17	#@in 129
	sub_s	$1, $3, $f23
	.loc	5 71 16	#@in 129
	mul_s	$3, $5, $f1
	.loc	5 73 62	#@in 129
	mul_s	$5, $6, $f12
	mul_s	$6, $f3, $f4
	.loc	5 72 16	#@in 129
	mul_s	$4, $4, $f5
	mul_s	$7, $7, $f4
	.loc	5 73 16	#@in 129
	mul_s	$1, $1, $f12
	FPMAX	$3, $3, $zero
	mul_s	$9, $5, $f4
	.loc	5 76 28	#@in 129
	FPMIN	$5, $6, $f25
	.loc	5 75 20	#@in 129
	FPMAX	$3, $4, $3
	.loc	5 76 20	#@in 129
	FPMIN	$4, $7, $5
	.loc	5 75 12	#@in 129
	FPMAX	$1, $1, $3
	.loc	5 76 12	#@in 129
	FPMIN	$9, $9, $4
	.loc	5 87 12	#@in 128
	c_ole_s	$1, $9
	bc1t	.trax_main.269.d
	.loc	3 10 17	#@in 7
	c_ole_s	$f19, $1
.trax_main.268:
	lw	$9, 8($sp)
	lw	$12, 44($sp)
	lw	$27, 48($sp)
	lw	$7, 56($sp)
	.loc	5 87 12	#@in 128
	j	.trax_main.333
	lw	$f18, 44($sp)
.trax_main.269:
	.loc	3 10 17	#@in 7
	c_ole_s	$f19, $1
.trax_main.269.d:
	bc1f	.trax_main.271
	lw	$9, 8($sp)
.trax_main.270:
	lw	$12, 44($sp)
	lw	$27, 48($sp)
	lw	$7, 56($sp)
	j	.trax_main.333
	lw	$f18, 44($sp)
.trax_main.271:
	.loc	10 48 12	#@in 130
	div_s	$1, $27, $24
	.loc	10 48 12	#@in 131
	div_s	$2, $2, $24
	FPINV	$3, $24
	.loc	6 80 26	#@in 7
	addiu	$4, $sp, 688
	lw	$5, 44($sp)
	lw	$6, 44($sp)
.trax_main.272:
	sll	$24, $6, 3
.trax_main.272.d:
	.loc	6 87 20	#@in 7
	addu	$24, $26, $24
	.loc	6 88 21	#@in 7
	LOAD	$27, $24, 6
	.loc	6 90 21	#@in 7
	bgez	$27, .trax_main.282
	.loc	6 89 21	#@in 7
	LOAD	$6, $24, 7
.trax_main.273:
	sll	$7, $6, 3
	.loc	6 91 41	#@in 7
	addu	$27, $26, $7
	.loc	5 71 59	#@in 133
	addu	$f6, $27, $13
	LOAD	$24, $f6, 0
	.loc	5 72 63	#@in 133
	addu	$f3, $27, $14
	.loc	5 71 17	#@in 133
	addu	$7, $27, $f2
	.loc	5 72 63	#@in 133
	LOAD	$f11, $f3, 0
	.loc	5 73 63	#@in 133
	addu	$18, $27, $25
	.loc	5 71 17	#@in 133
	LOAD	$f9, $7, 0
	addu	$17, $27, $12
	.loc	5 73 63	#@in 133
	LOAD	$16, $18, 0
	.loc	5 71 59	#@in 135
	LOAD	$f18, $f6, 8
	.loc	5 72 17	#@in 133
	LOAD	$f7, $17, 1
	addu	$19, $27, $15
	.loc	5 72 63	#@in 135
	LOAD	$f15, $f3, 8
	.loc	5 73 17	#@in 133
	LOAD	$f6, $19, 2
	.loc	5 71 17	#@in 135
	LOAD	$7, $7, 8
	.loc	5 73 63	#@in 135
	LOAD	$f3, $18, 8
	.loc	5 71 59	#@in 133
	sub_s	$18, $24, $f21
	.loc	5 72 17	#@in 135
	LOAD	$27, $17, 9
	.loc	5 72 63	#@in 133
	sub_s	$f11, $f11, $f27
	.loc	5 73 17	#@in 135
	LOAD	$24, $19, 10
	.loc	5 71 17	#@in 133
	sub_s	$17, $f9, $f21
	.loc	5 73 63	#@in 133
	sub_s	$16, $16, $f23
	.loc	5 71 58	#@in 133
	mul_s	$20, $18, $f1
	sub_s	$19, $f18, $f21
	.loc	5 72 17	#@in 133
	sub_s	$f7, $f7, $f27
	.loc	5 72 62	#@in 133
	mul_s	$18, $f11, $f5
	sub_s	$f11, $f15, $f27
	.loc	5 73 17	#@in 133
	sub_s	$f9, $f6, $f23
	.loc	5 71 16	#@in 133
	mul_s	$f18, $17, $f1
	.loc	5 73 62	#@in 133
	mul_s	$16, $16, $f12
	mul_s	$17, $20, $f4
	sub_s	$f6, $7, $f21
	sub_s	$f3, $f3, $f23
	mul_s	$f15, $19, $f1
	.loc	5 72 16	#@in 133
	mul_s	$f7, $f7, $f5
	mul_s	$7, $18, $f4
	sub_s	$27, $27, $f27
	mul_s	$f11, $f11, $f5
	.loc	5 73 16	#@in 133
	mul_s	$f9, $f9, $f12
	FPMAX	$18, $f18, $zero
	mul_s	$f18, $16, $f4
	.loc	5 76 28	#@in 133
	FPMIN	$17, $17, $f25
	sub_s	$16, $24, $f23
	mul_s	$f6, $f6, $f1
	mul_s	$f3, $f3, $f12
	mul_s	$f15, $f15, $f4
	.loc	5 75 20	#@in 133
	FPMAX	$9, $f7, $18
	.loc	5 76 20	#@in 133
	FPMIN	$f7, $7, $17
	mul_s	$7, $27, $f5
	mul_s	$27, $f11, $f4
	.loc	5 75 12	#@in 133
	FPMAX	$24, $f9, $9
	.loc	5 76 12	#@in 133
	FPMIN	$f9, $f18, $f7
	mul_s	$f7, $16, $f12
	FPMAX	$f6, $f6, $zero
	mul_s	$f3, $f3, $f4
	FPMIN	$f11, $f15, $f25
	c_ole_s	$24, $f9
	FPMAX	$f6, $7, $f6
	FPMIN	$27, $27, $f11
	movf	$24, $f19, $fcc0
	FPMAX	$f7, $f7, $f6
	FPMIN	$27, $f3, $27
	c_ole_s	$f7, $27
	movf	$f7, $f19, $fcc0
	.loc	6 93 17	#@in 7
	c_olt_s	$24, $f19
	bc1f	.trax_main.277
	.loc	6 93 23	#@in 7
	c_olt_s	$f7, $f19
.trax_main.274:
	bc1f	.trax_main.272.d
	sll	$24, $6, 3
.trax_main.276:
	sll	$f15, $5, 2
	addiu	$f11, $6, 1
	.loc	6 94 17	#@in 7
	addu	$f15, $4, $f15
	sw	$f11, 0($f15)
	.loc	6 95 17	#@in 7
	j	.trax_main.272
	addiu	$5, $5, 1
.trax_main.277:
	.loc	6 98 23	#@in 7
	c_olt_s	$f7, $f19
	bc1t	.trax_main.279.d
	.loc	6 99 24	#@in 7
	c_olt_s	$24, $f19
.trax_main.278:
	lw	$27, 48($sp)
	.loc	6 98 23	#@in 7
	j	.trax_main.330
	lw	$7, 56($sp)
.trax_main.279:
	.loc	6 99 24	#@in 7
	c_olt_s	$24, $f19
.trax_main.279.d:
	bc1t	.trax_main.272.d
	sll	$24, $6, 3
.trax_main.281:
	j	.trax_main.272
	addiu	$6, $6, 1
.trax_main.282:
	lw	$9, 60($sp)
	mul	$f6, $27, $9
	addu	$f6, $6, $f6
	.loc	6 103 33	#@in 7
	bgtz	$27, .trax_main.285
	addiu	$24, $f6, -11
.trax_main.284:
	lw	$27, 48($sp)
	j	.trax_main.330
	lw	$7, 56($sp)
.trax_main.285:
	.loc	8 184 14	#@in 17
	addu	$f9, $6, $fp
	.loc	8 184 30	#@in 17
	addu	$f15, $6, $f30
	.loc	8 184 46	#@in 17
	addu	$16, $6, $f28
	.loc	8 185 17	#@in 17
	LOAD	$f6, $f9, 0
	.loc	8 185 37	#@in 17
	LOAD	$f3, $f15, 0
	.loc	8 185 57	#@in 17
	LOAD	$f18, $16, 0
	.loc	8 186 17	#@in 17
	LOAD	$27, $f9, 3
	.loc	8 186 37	#@in 17
	LOAD	$7, $f15, 3
	.loc	8 186 57	#@in 17
	LOAD	$f7, $16, 3
	.loc	8 187 17	#@in 17
	LOAD	$f11, $f9, 6
	.loc	8 187 37	#@in 17
	LOAD	$f9, $f15, 6
	.loc	8 187 57	#@in 17
	LOAD	$f15, $16, 6
	.loc	8 191 96	#@in 17
	sub_s	$18, $f7, $f18
	.loc	8 191 85	#@in 17
	sub_s	$16, $7, $f3
	.loc	8 191 48	#@in 17
	sub_s	$17, $f9, $f3
	.loc	8 191 59	#@in 17
	sub_s	$9, $f15, $f18
	.loc	8 191 74	#@in 17
	sub_s	$19, $27, $f6
	.loc	8 191 37	#@in 17
	sub_s	$20, $f11, $f6
	.loc	7 31 15	#@in 136
	mul_s	$21, $17, $18
	.loc	7 31 27	#@in 136
	mul_s	$22, $9, $16
	.loc	7 31 38	#@in 136
	mul_s	$f22, $9, $19
	.loc	7 31 50	#@in 136
	mul_s	$18, $20, $18
	.loc	7 31 15	#@in 136
	sub_s	$9, $21, $22
	.loc	7 31 38	#@in 136
	sub_s	$18, $f22, $18
	.loc	7 31 61	#@in 136
	mul_s	$16, $20, $16
	.loc	7 31 73	#@in 136
	mul_s	$17, $17, $19
	.loc	7 27 67	#@in 137
	mul_s	$9, $9, $9
	.loc	7 27 79	#@in 137
	mul_s	$18, $18, $18
	.loc	7 31 61	#@in 136
	sub_s	$16, $16, $17
	.loc	7 27 67	#@in 137
	add_s	$9, $9, $18
	.loc	7 27 91	#@in 137
	mul_s	$16, $16, $16
	.loc	7 27 67	#@in 137
	add_s	$9, $9, $16
	.loc	8 192 29	#@in 17
	c_eq_s	$9, $zero
	bc1f	.trax_main.287.d
	.loc	8 197 52	#@in 17
	sub_s	$f22, $f15, $f10
.trax_main.286:
	lw	$27, 48($sp)
	.loc	8 192 29	#@in 17
	j	.trax_main.327
	lw	$7, 56($sp)
.trax_main.287:
	.loc	8 197 52	#@in 17
	sub_s	$f22, $f15, $f10
.trax_main.287.d:
	.loc	8 196 52	#@in 17
	sub_s	$f7, $f7, $f10
	.loc	8 197 16	#@in 17
	sub_s	$f11, $f11, $23
	.loc	8 200 21	#@in 17
	mul_s	$f15, $1, $f22
	.loc	8 196 34	#@in 17
	sub_s	$7, $7, $f0
	.loc	8 199 43	#@in 17
	mul_s	$16, $2, $f7
	.loc	8 197 34	#@in 17
	sub_s	$f9, $f9, $f0
	.loc	8 200 43	#@in 17
	mul_s	$9, $2, $f22
	.loc	8 196 16	#@in 17
	sub_s	$17, $27, $23
	.loc	8 199 21	#@in 17
	mul_s	$18, $1, $f7
	.loc	8 200 16	#@in 17
	sub_s	$21, $f11, $f15
	.loc	8 199 38	#@in 17
	sub_s	$7, $7, $16
	.loc	8 200 38	#@in 17
	sub_s	$27, $f9, $9
	.loc	8 199 16	#@in 17
	sub_s	$22, $17, $18
	.loc	8 143 15	#@in 138
	mul_s	$f15, $21, $7
	.loc	8 143 23	#@in 138
	mul_s	$f9, $27, $22
	.loc	8 143 15	#@in 138
	sub_s	$f11, $f15, $f9
	.loc	8 144 23	#@in 138
	c_eq_s	$f11, $zero
	bc1f	.trax_main.290.d
	.loc	8 195 52	#@in 17
	sub_s	$16, $f18, $f10
.trax_main.289:
	.loc	8 133 16	#@in 139
	mul_s	$f11, $f16, $21
	.loc	8 133 34	#@in 139
	mul_s	$16, $f16, $7
	.loc	8 133 16	#@in 140
	mul_s	$17, $f16, $27
	.loc	8 133 34	#@in 140
	mul_s	$18, $f16, $22
	.loc	8 134 22	#@in 139
	sub_s	$9, $f11, $21
	.loc	8 134 42	#@in 139
	sub_s	$20, $16, $7
	.loc	8 134 22	#@in 140
	sub_s	$19, $17, $27
	.loc	8 134 42	#@in 140
	sub_s	$f26, $18, $22
	.loc	8 134 16	#@in 139
	sub_s	$f11, $f11, $9
	.loc	8 134 36	#@in 139
	sub_s	$f24, $16, $20
	.loc	8 134 16	#@in 140
	sub_s	$16, $17, $19
	.loc	8 134 36	#@in 140
	sub_s	$19, $18, $f26
	.loc	8 135 16	#@in 139
	sub_s	$f29, $21, $f11
	.loc	8 136 29	#@in 139
	mul_s	$9, $f11, $f24
	.loc	8 135 16	#@in 140
	sub_s	$17, $27, $16
	.loc	8 136 29	#@in 140
	mul_s	$20, $16, $19
	.loc	8 135 29	#@in 139
	sub_s	$18, $7, $f24
	.loc	8 136 25	#@in 139
	sub_s	$9, $f15, $9
	.loc	8 136 40	#@in 139
	mul_s	$f24, $f29, $f24
	.loc	8 135 29	#@in 140
	sub_s	$f15, $22, $19
	.loc	8 136 25	#@in 140
	sub_s	$f9, $f9, $20
	.loc	8 136 40	#@in 140
	mul_s	$19, $17, $19
	.loc	8 136 24	#@in 139
	sub_s	$9, $9, $f24
	.loc	8 136 51	#@in 139
	mul_s	$f11, $f11, $18
	.loc	8 136 24	#@in 140
	sub_s	$f9, $f9, $19
	.loc	8 136 51	#@in 140
	mul_s	$16, $16, $f15
	.loc	8 136 12	#@in 139
	mul_s	$f24, $f29, $18
	.loc	8 136 23	#@in 139
	sub_s	$9, $9, $f11
	.loc	8 136 12	#@in 140
	mul_s	$f11, $17, $f15
	.loc	8 136 23	#@in 140
	sub_s	$f9, $f9, $16
	.loc	8 136 12	#@in 139
	sub_s	$9, $f24, $9
	.loc	8 136 12	#@in 140
	sub_s	$f9, $f11, $f9
	.loc	8 145 13	#@in 138
	sub_s	$f11, $9, $f9
.trax_main.290:
	.loc	8 195 52	#@in 17
	sub_s	$16, $f18, $f10
.trax_main.290.d:
	.loc	8 195 16	#@in 17
	sub_s	$f18, $f6, $23
	.loc	8 198 21	#@in 17
	mul_s	$9, $1, $16
	.loc	8 195 34	#@in 17
	sub_s	$f15, $f3, $f0
	.loc	8 198 43	#@in 17
	mul_s	$f3, $2, $16
	.loc	8 198 16	#@in 17
	sub_s	$f6, $f18, $9
	.loc	8 198 38	#@in 17
	sub_s	$f3, $f15, $f3
	.loc	8 143 15	#@in 141
	mul_s	$f15, $f6, $27
	.loc	8 143 23	#@in 141
	mul_s	$f9, $f3, $21
	.loc	8 143 15	#@in 141
	sub_s	$f18, $f15, $f9
	.loc	8 144 23	#@in 141
	c_eq_s	$f18, $zero
	bc1f	.trax_main.293
	nop
.trax_main.292:
	.loc	8 133 16	#@in 142
	mul_s	$f18, $f16, $f6
	mul_s	$17, $f16, $27
	.loc	8 133 16	#@in 143
	mul_s	$18, $f16, $f3
	mul_s	$19, $f16, $21
	.loc	8 134 22	#@in 142
	sub_s	$9, $f18, $f6
	sub_s	$f24, $17, $27
	.loc	8 134 22	#@in 143
	sub_s	$20, $18, $f3
	sub_s	$f26, $19, $21
	.loc	8 134 16	#@in 142
	sub_s	$f18, $f18, $9
	sub_s	$f31, $17, $f24
	.loc	8 134 16	#@in 143
	sub_s	$17, $18, $20
	sub_s	$f24, $19, $f26
	.loc	8 135 16	#@in 142
	sub_s	$f29, $f6, $f18
	.loc	8 136 29	#@in 142
	mul_s	$9, $f18, $f31
	.loc	8 135 16	#@in 143
	sub_s	$18, $f3, $17
	.loc	8 136 29	#@in 143
	mul_s	$20, $17, $f24
	sub_s	$19, $27, $f31
	.loc	8 136 25	#@in 142
	sub_s	$9, $f15, $9
	.loc	8 136 40	#@in 142
	mul_s	$f26, $f29, $f31
	sub_s	$f15, $21, $f24
	.loc	8 136 25	#@in 143
	sub_s	$20, $f9, $20
	.loc	8 136 40	#@in 143
	mul_s	$f24, $18, $f24
	.loc	8 136 24	#@in 142
	sub_s	$9, $9, $f26
	.loc	8 136 51	#@in 142
	mul_s	$f9, $f18, $19
	.loc	8 136 24	#@in 143
	sub_s	$f18, $20, $f24
	.loc	8 136 51	#@in 143
	mul_s	$17, $17, $f15
	.loc	8 136 12	#@in 142
	mul_s	$f24, $f29, $19
	.loc	8 136 23	#@in 142
	sub_s	$9, $9, $f9
	.loc	8 136 12	#@in 143
	mul_s	$f9, $18, $f15
	.loc	8 136 23	#@in 143
	sub_s	$f15, $f18, $17
	.loc	8 136 12	#@in 142
	sub_s	$9, $f24, $9
	.loc	8 136 12	#@in 143
	sub_s	$f9, $f9, $f15
	.loc	8 145 13	#@in 141
	sub_s	$f18, $9, $f9
.trax_main.293:
	.loc	8 143 15	#@in 144
	mul_s	$f15, $22, $f3
	.loc	8 143 23	#@in 144
	mul_s	$f9, $7, $f6
	.loc	8 143 15	#@in 144
	sub_s	$17, $f15, $f9
	.loc	8 144 23	#@in 144
	c_eq_s	$17, $zero
	bc1f	.trax_main.296.d
	.loc	8 204 14	#@in 17
	c_olt_s	$f11, $zero
.trax_main.295:
	mul_s	$20, $f16, $22
	mul_s	$19, $f16, $f3
	mul_s	$18, $f16, $7
	mul_s	$f24, $f16, $f6
	sub_s	$9, $20, $22
	sub_s	$f26, $19, $f3
	sub_s	$f29, $18, $7
	sub_s	$f31, $f24, $f6
	sub_s	$17, $20, $9
	sub_s	$20, $19, $f26
	sub_s	$f29, $18, $f29
	sub_s	$f31, $f24, $f31
	sub_s	$18, $22, $17
	.loc	8 136 29	#@in 145
	mul_s	$9, $17, $20
	sub_s	$19, $7, $f29
	.loc	8 136 29	#@in 146
	mul_s	$f26, $f29, $f31
	sub_s	$f24, $f3, $20
	.loc	8 136 25	#@in 145
	sub_s	$9, $f15, $9
	.loc	8 136 40	#@in 145
	mul_s	$20, $18, $20
	sub_s	$f15, $f6, $f31
	.loc	8 136 25	#@in 146
	sub_s	$f9, $f9, $f26
	.loc	8 136 40	#@in 146
	mul_s	$f26, $19, $f31
	.loc	8 136 24	#@in 145
	sub_s	$9, $9, $20
	.loc	8 136 51	#@in 145
	mul_s	$f31, $17, $f24
	.loc	8 136 24	#@in 146
	sub_s	$f9, $f9, $f26
	.loc	8 136 51	#@in 146
	mul_s	$17, $f29, $f15
	.loc	8 136 12	#@in 145
	mul_s	$f29, $18, $f24
	.loc	8 136 23	#@in 145
	sub_s	$9, $9, $f31
	.loc	8 136 12	#@in 146
	mul_s	$f15, $19, $f15
	.loc	8 136 23	#@in 146
	sub_s	$f9, $f9, $17
	.loc	8 136 12	#@in 145
	sub_s	$9, $f29, $9
	.loc	8 136 12	#@in 146
	sub_s	$f9, $f15, $f9
	.loc	8 145 13	#@in 144
	sub_s	$17, $9, $f9
.trax_main.296:
	.loc	8 204 14	#@in 17
	c_olt_s	$f11, $zero
.trax_main.296.d:
	bc1t	.trax_main.303.d
	.loc	8 204 52	#@in 17
	c_olt_s	$zero, $f11
.trax_main.298:
	.loc	8 204 26	#@in 17
	c_olt_s	$f18, $zero
	bc1t	.trax_main.303.d
	.loc	8 204 52	#@in 17
	c_olt_s	$zero, $f11
.trax_main.300:
	.loc	8 204 38	#@in 17
	c_olt_s	$17, $zero
	bc1f	.trax_main.310.d
	.loc	8 206 17	#@in 17
	add_s	$9, $f11, $f18
.trax_main.303:
	.loc	8 204 52	#@in 17
	c_olt_s	$zero, $f11
.trax_main.303.d:
	bc1f	.trax_main.305.d
	.loc	8 204 64	#@in 17
	c_olt_s	$zero, $f18
.trax_main.304:
	lw	$27, 48($sp)
	.loc	8 204 52	#@in 17
	j	.trax_main.327
	lw	$7, 56($sp)
.trax_main.305:
	.loc	8 204 64	#@in 17
	c_olt_s	$zero, $f18
.trax_main.305.d:
	bc1f	.trax_main.307.d
	.loc	8 204 76	#@in 17
	c_olt_s	$zero, $17
.trax_main.306:
	lw	$27, 48($sp)
	.loc	8 204 64	#@in 17
	j	.trax_main.327
	lw	$7, 56($sp)
.trax_main.307:
	.loc	8 204 76	#@in 17
	c_olt_s	$zero, $17
.trax_main.307.d:
	bc1f	.trax_main.310.d
	.loc	8 206 17	#@in 17
	add_s	$9, $f11, $f18
.trax_main.308:
	lw	$27, 48($sp)
	.loc	8 204 76	#@in 17
	j	.trax_main.327
	lw	$7, 56($sp)
.trax_main.310:
	.loc	8 206 17	#@in 17
	add_s	$9, $f11, $f18
.trax_main.310.d:
	add_s	$f9, $9, $17
	.loc	8 207 11	#@in 17
	and_m	$9, $f9, $f8
	.loc	8 207 24	#@in 17
	c_olt_s	$zero, $9
	bc1t	.trax_main.312.d
	mul_s	$9, $3, $16
.trax_main.311:
	lw	$27, 48($sp)
	j	.trax_main.327
	lw	$7, 56($sp)
.trax_main.312:
	mul_s	$9, $3, $16
.trax_main.312.d:
	mul_s	$f15, $3, $f7
	mul_s	$9, $f11, $9
	mul_s	$f15, $f18, $f15
	mul_s	$f31, $3, $f22
	add_s	$9, $9, $f15
	mul_s	$f15, $17, $f31
	.loc	8 211 16	#@in 17
	c_olt_s	$f9, $zero
	bc1f	.trax_main.315
	add_s	$f15, $9, $f15
.trax_main.313:
	.loc	8 211 29	#@in 17
	neg_s	$f15, $f15
.trax_main.315:
	.loc	8 212 16	#@in 17
	c_olt_s	$f9, $zero
	bc1f	.trax_main.318
	move	$9, $f9
.trax_main.317:
	.loc	8 212 29	#@in 17
	neg_s	$9, $f9
.trax_main.318:
	mul_s	$18, $zero, $9
	.loc	8 213 16	#@in 17
	c_olt_s	$18, $f15
	bc1t	.trax_main.320.d
	.loc	8 213 35	#@in 17
	mul_s	$9, $f25, $9
.trax_main.319:
	lw	$27, 48($sp)
	.loc	8 213 16	#@in 17
	j	.trax_main.327
	lw	$7, 56($sp)
.trax_main.320:
	.loc	8 213 35	#@in 17
	mul_s	$9, $f25, $9
.trax_main.320.d:
	c_ole_s	$f15, $9
	bc1t	.trax_main.322.d
	mul_s	$16, $3, $16
.trax_main.321:
	lw	$27, 48($sp)
	j	.trax_main.327
	lw	$7, 56($sp)
.trax_main.322:
	mul_s	$16, $3, $16
.trax_main.322.d:
	mul_s	$f15, $3, $f7
	mul_s	$f7, $3, $f22
	.loc	8 219 32	#@in 17
	and_m	$9, $16, $f8
	.loc	8 219 43	#@in 17
	and_m	$f29, $f15, $f8
	.loc	8 221 32	#@in 17
	and_m	$f3, $f3, $f8
	.loc	8 221 43	#@in 17
	and_m	$20, $7, $f8
	.loc	8 219 28	#@in 17
	FPMAX	$7, $9, $f29
	.loc	8 219 55	#@in 17
	and_m	$f31, $f7, $f8
	.loc	8 221 28	#@in 17
	FPMAX	$9, $f3, $20
	.loc	8 221 55	#@in 17
	and_m	$f3, $27, $f8
	.loc	8 219 24	#@in 17
	FPMAX	$27, $7, $f31
	.loc	8 220 32	#@in 17
	and_m	$7, $f6, $f8
	.loc	8 220 43	#@in 17
	and_m	$f6, $22, $f8
	.loc	8 221 24	#@in 17
	FPMAX	$f3, $9, $f3
	.loc	8 220 28	#@in 17
	FPMAX	$9, $7, $f6
	.loc	8 220 55	#@in 17
	and_m	$7, $21, $f8
	.loc	8 224 40	#@in 17
	add_s	$f22, $f3, $27
	.loc	8 220 24	#@in 17
	FPMAX	$f6, $9, $7
	lw	$7, 56($sp)
	mul_s	$9, $7, $f6
	mul_s	$f22, $f14, $f22
	.loc	8 223 40	#@in 17
	add_s	$f24, $f6, $27
	FPINV	$f9, $f9
	.loc	8 52 21	#@in 17
	mul_s	$9, $9, $f3
	.loc	8 225 65	#@in 17
	mul_s	$f6, $f22, $f6
	mul_s	$f22, $f14, $f24
	.loc	8 52 21	#@in 17
	add_s	$f6, $9, $f6
	.loc	8 225 84	#@in 17
	mul_s	$9, $f22, $f3
	.loc	8 226 31	#@in 17
	and_m	$f3, $f11, $f8
	.loc	8 226 41	#@in 17
	and_m	$18, $f18, $f8
	.loc	8 226 27	#@in 17
	FPMAX	$f3, $f3, $18
	.loc	8 226 52	#@in 17
	and_m	$18, $17, $f8
	.loc	8 52 21	#@in 17
	add_s	$9, $f6, $9
	.loc	8 226 23	#@in 17
	FPMAX	$f3, $f3, $18
	mul_s	$f6, $f13, $f3
	lw	$f24, 52($sp)
	mul_s	$f26, $f24, $9
	.loc	8 53 21	#@in 17
	mul_s	$9, $f6, $27
	.loc	8 227 64	#@in 17
	mul_s	$f6, $f26, $27
	mul_s	$f22, $f13, $27
	mul_s	$27, $f11, $16
	mul_s	$f11, $f18, $f15
	.loc	8 53 21	#@in 17
	add_s	$9, $9, $f6
	.loc	8 227 83	#@in 17
	mul_s	$f3, $f22, $f3
	add_s	$27, $27, $f11
	mul_s	$f6, $17, $f7
	.loc	8 53 21	#@in 17
	add_s	$f3, $9, $f3
	add_s	$9, $27, $f6
	lw	$27, 48($sp)
	mul_s	$f3, $27, $f3
	.loc	8 227 102	#@in 17
	and_m	$f6, $f9, $f8
	.loc	8 216 15	#@in 17
	mul_s	$9, $9, $f9
	.loc	8 227 25	#@in 17
	mul_s	$f3, $f3, $f6
	.loc	8 228 19	#@in 17
	c_olt_s	$f3, $9
	bc1f	.trax_main.327
	.loc	3 10 17	#@in 7
	c_olt_s	$9, $f19
.trax_main.324:
	bc1f	.trax_main.327
	lw	$9, 8($sp)
.trax_main.325:
	move	$12, $8
	j	.trax_main.333
	lw	$f18, 44($sp)
.trax_main.327:
	.loc	6 103 33	#@in 7
	beq	$6, $24, .trax_main.330
	addiu	$9, $6, 11
.trax_main.328:
	move	$6, $9
	sw	$27, 48($sp)
	j	.trax_main.285
	sw	$7, 56($sp)
.trax_main.330:
	.loc	6 108 19	#@in 7
	bnez	$5, .trax_main.332
	lw	$9, 8($sp)
.trax_main.331:
	lw	$12, 44($sp)
	j	.trax_main.333
	lw	$f18, 44($sp)
.trax_main.332:
	sll	$6, $5, 2
	addu	$6, $4, $6
	.loc	6 110 16	#@in 7
	lw	$6, -4($6)
	.loc	6 110 22	#@in 7
	addiu	$5, $5, -1
	sw	$27, 48($sp)
	.loc	6 110 9	#@in 7
	j	.trax_main.272
	sw	$7, 56($sp)
.trax_main.333:
	lw	$f18, 44($sp)
	movn	$9, $f18, $12
.trax_main.334:
	.loc	8 70 48	#@in 147
	LOAD	$14, $f20, 10
	lw	$12, 32($sp)
	mul_s	$13, $12, $9
	lw	$f0, 40($sp)
	mul	$9, $14, $f0
	lw	$4, 36($sp)
	.loc	9 28 68	#@in 148
	addu	$15, $4, $9
	.loc	7 53 57	#@in 149
	LOAD	$9, $15, 4
	.loc	7 53 73	#@in 149
	LOAD	$14, $15, 5
	.loc	7 53 89	#@in 149
	LOAD	$15, $15, 6
	lw	$6, 28($sp)
	add_s	$13, $6, $13
	.loc	7 25 72	#@in 150
	mul_s	$24, $9, $13
	.loc	7 25 81	#@in 150
	mul_s	$2, $14, $13
	.loc	7 25 90	#@in 150
	mul_s	$1, $15, $13
	lw	$16, 16($sp)
.trax_main.335:
	lw	$16, 16($sp)
	FPMIN	$9, $24, $16
	lw	$f11, 0($sp)
	lw	$17, 24($sp)
	mul	$13, $f11, $17
	FPMAX	$9, $9, $zero
	lw	$f10, 20($sp)
	.loc	7 58 13	#@in 151
	addu	$13, $f10, $13
	FPMIN	$14, $2, $16
	.loc	7 59 5	#@in 151
	STORE	$13, $9, 0
	FPMAX	$9, $14, $zero
	FPMIN	$14, $1, $16
	.loc	7 60 5	#@in 151
	STORE	$13, $9, 1
	FPMAX	$9, $14, $zero
	.loc	7 61 5	#@in 151
	STORE	$13, $9, 2
	.loc	2 15 59
	ATOMIC_INC	$f11, $zero
	lw	$24, 12($sp)
	.loc	2 15 40
	slt	$9, $f11, $24
	beqz	$9, .trax_main.338
	sw	$f11, 0($sp)
.trax_main.336:
	lw	$f11, 0($sp)
	lw	$21, 172($sp)
	sw	$24, 12($sp)
	sw	$f10, 20($sp)
	sw	$6, 28($sp)
	sw	$12, 32($sp)
	sw	$4, 36($sp)
	sw	$f0, 40($sp)
	sw	$27, 48($sp)
	sw	$7, 56($sp)
	j	.trax_main.3
	sw	$f17, 84($sp)
.trax_main.338:
	jr	$ra
	addiu	$sp, $sp, 944
.TRaX_INIT:
