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
	.file	1 "kernels/textbook/pathtracer.c"
	#@inline	1 scene_init 1 450 5 0
	#@inline	2 vec_load 1 104 5 1
	#@inline	3 vec_load 1 105 5 1
	#@inline	4 vec_load 1 106 5 1
	#@inline	5 vec_load 1 107 5 1
	#@inline	6 vec_load 1 108 5 1
	#@inline	7 vec_load 1 109 5 1
	#@inline	8 write_color 1 474 9 0
	#@inline	9 clamp01 1 442 12 8
	#@inline	10 trace_path 1 466 13 0
	#@inline	11 cosine_sample 1 433 9 10
	#@inline	12 occluded 1 421 18 10
	#@inline	13 intersect_triangle 1 311 21 12
	#@inline	14 trace 1 396 9 10
	#@inline	15 camera_ray 1 465 13 0
	#@inline	16 rng_seed 1 462 13 0
	#@inline	17 rng_next 1 463 18 0
	#@inline	18 rng_next 1 464 18 0
	#@inline	19 vec_normalize 1 123 5 15
	#@inline	20 vec_dot 1 79 23 19
	#@inline	21 vec_scale 1 80 5 19
	#@inline	22 intersect_box 1 228 10 14
	#@inline	23 intersect_box 1 236 28 14
	#@inline	24 intersect_box 1 237 29 14
	#@inline	25 intersect_triangle 1 263 21 14
	#@inline	26 vec_load 1 132 5 25
	#@inline	27 vec_load 1 134 5 25
	#@inline	28 vec_load 1 133 5 25
	#@inline	29 vec_sub 1 136 5 25
	#@inline	30 vec_cross 1 137 5 25
	#@inline	31 vec_sub 1 135 5 25
	#@inline	32 vec_dot 1 138 11 25
	#@inline	33 vec_sub 1 142 5 25
	#@inline	34 vec_dot 1 143 9 25
	#@inline	35 vec_cross 1 146 5 25
	#@inline	36 vec_dot 1 147 9 25
	#@inline	37 vec_dot 1 150 9 25
	#@inline	38 triangle_normal 1 403 9 10
	#@inline	39 vec_load 1 348 5 38
	#@inline	40 vec_load 1 349 5 38
	#@inline	41 vec_load 1 350 5 38
	#@inline	42 vec_sub 1 351 5 38
	#@inline	43 vec_sub 1 352 5 38
	#@inline	44 vec_cross 1 353 5 38
	#@inline	45 vec_normalize 1 354 5 38
	#@inline	46 vec_dot 1 79 23 45
	#@inline	47 vec_scale 1 80 5 45
	#@inline	48 vec_dot 1 404 13 10
	#@inline	49 vec_sub 1 412 9 10
	#@inline	50 vec_dot 1 413 22 10
	#@inline	51 vec_load 1 409 9 10
	#@inline	52 vec_scale 1 414 9 10
	#@inline	53 vec_dot 1 415 15 10
	#@inline	54 intersect_box 1 300 14 12
	#@inline	55 vec_load 1 132 5 13
	#@inline	56 vec_load 1 134 5 13
	#@inline	57 vec_load 1 133 5 13
	#@inline	58 vec_sub 1 136 5 13
	#@inline	59 vec_cross 1 137 5 13
	#@inline	60 vec_sub 1 135 5 13
	#@inline	61 vec_dot 1 138 11 13
	#@inline	62 vec_sub 1 142 5 13
	#@inline	63 vec_dot 1 143 9 13
	#@inline	64 vec_cross 1 146 5 13
	#@inline	65 vec_dot 1 147 9 13
	#@inline	66 vec_dot 1 150 9 13
	#@inline	67 rng_next 1 363 20 11
	#@inline	68 rng_next 1 364 20 11
	#@inline	69 vec_cross 1 375 5 11
	#@inline	70 vec_normalize 1 376 5 11
	#@inline	71 vec_dot 1 79 23 70
	#@inline	72 vec_scale 1 80 5 70
	#@inline	73 vec_cross 1 377 5 11
	#@inline	74 vec_normalize 1 381 5 11
	#@inline	75 vec_dot 1 79 23 74
	#@inline	76 vec_scale 1 80 5 74
	#@inline	77 clamp01 1 440 12 8
	#@inline	78 clamp01 1 441 12 8
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -944
	LOAD	$9, $zero, 10
	LOAD	$8, $zero, 12
	LOAD	$f19, $zero, 11
	LOADIMM	$5, 1065353216
	.loc	1 46 12	#@in 2
	LOAD	$f0, $9, 0
	sw	$f0, 84($sp)
	.loc	1 47 12	#@in 2
	LOAD	$f2, $9, 1
	sw	$f2, 88($sp)
	.loc	1 48 12	#@in 2
	LOAD	$f7, $9, 2
	sw	$f7, 92($sp)
	.loc	1 46 12	#@in 3
	LOAD	$10, $9, 12
	sw	$10, 132($sp)
	.loc	1 47 12	#@in 3
	LOAD	$10, $9, 13
	sw	$10, 112($sp)
	.loc	1 48 12	#@in 3
	LOAD	$11, $9, 14
	sw	$11, 100($sp)
	.loc	1 46 12	#@in 4
	LOAD	$12, $9, 15
	sw	$12, 136($sp)
	.loc	1 47 12	#@in 4
	LOAD	$13, $9, 16
	sw	$13, 116($sp)
	.loc	1 48 12	#@in 4
	LOAD	$14, $9, 17
	sw	$14, 104($sp)
	.loc	1 46 12	#@in 5
	LOAD	$15, $9, 18
	sw	$15, 120($sp)
	.loc	1 47 12	#@in 5
	LOAD	$24, $9, 19
	sw	$24, 108($sp)
	.loc	1 48 12	#@in 5
	LOAD	$21, $9, 20
	sw	$21, 96($sp)
	.loc	1 46 12	#@in 6
	LOAD	$26, $8, 0
	sw	$26, 68($sp)
	.loc	1 47 12	#@in 6
	LOAD	$27, $8, 1
	sw	$27, 64($sp)
	.loc	1 48 12	#@in 6
	LOAD	$1, $8, 2
	sw	$1, 60($sp)
	.loc	1 46 12	#@in 7
	LOAD	$2, $f19, 0
	sw	$2, 48($sp)
	.loc	1 47 12	#@in 7
	LOAD	$3, $f19, 1
	sw	$3, 44($sp)
	.loc	1 48 12	#@in 7
	LOAD	$f6, $f19, 2
	sw	$f6, 40($sp)
	.loc	1 451 16
	ATOMIC_INC	$25, $zero
	sw	$25, 0($sp)
	LOAD	$7, $zero, 1
	sw	$7, 168($sp)
	LOAD	$8, $zero, 4
	LOAD	$9, $zero, 17
	sw	$9, 156($sp)
	LOAD	$18, $zero, 16
	sw	$18, 52($sp)
	LOAD	$f4, $zero, 2
	sw	$f4, 140($sp)
	LOAD	$9, $zero, 5
	sw	$9, 124($sp)
	LOAD	$f5, $zero, 8
	LOAD	$f11, $zero, 9
	move	$f20, $f11
	LOAD	$f10, $zero, 7
	sw	$f10, 28($sp)
	.loc	1 451 36
	mul	$4, $7, $8
	sw	$4, 20($sp)
	.loc	1 85 13	#@in 9
	LOADIMM	$f9, 0
	LOADIMM	$23, 3
	sw	$23, 32($sp)
	LOADIMM	$17, 1056964608
	sw	$17, 56($sp)
	.loc	1 371 9	#@in 11
	LOADIMM	$f12, 2147483647
	LOADIMM	$f14, 1008981770
	LOADIMM	$f15, 1073741824
	LOADIMM	$f18, 864026624
	.loc	1 12 15	#@in 13
	LOADIMM	$f16, 953267991
	.loc	1 139 15	#@in 13
	LOADIMM	$f17, 841731191
	LOADIMM	$f19, 11
	.loc	1 296 17	#@in 12
	LOADIMM	$16, 1
	LOADIMM	$19, 25
	sw	$19, 72($sp)
	LOADIMM	$18, -1082130432
	.loc	1 451 36
	slt	$6, $25, $4
	.loc	1 228 10	#@in 14
	LOADIMM	$f1, 1900671690
	lw	$8, 156($sp)
	sw	$f1, 76($sp)
	.loc	1 471 27
	cvt_s_w	$22, $8
	sw	$22, 24($sp)
	LOADIMM	$20, -2073254261
	sw	$20, 148($sp)
	LOADIMM	$f13, 2146121005
	sw	$f13, 152($sp)
	LOADIMM	$fp, 6271
	sw	$fp, 160($sp)
	LOADIMM	$f8, 9781
	.loc	1 451 36
	beqz	$6, .trax_main.127
	sw	$f8, 164($sp)
.trax_main.1:
	lw	$25, 0($sp)
	lw	$7, 168($sp)
.trax_main.3:
	.loc	1 452 17
	div	$zero, $25, $7
	lw	$25, 0($sp)
	lw	$f8, 164($sp)
	mul	$f1, $25, $f8
	lw	$8, 156($sp)
	lw	$fp, 160($sp)
	sw	$f1, 4($sp)
	mul	$f3, $8, $fp
	addu	$f3, $f1, $f3
	.loc	1 224 14	#@in 14
	negu	$f7, $16
	sw	$f7, 80($sp)
	addiu	$f25, $f3, -6271
	sw	$f25, 36($sp)
	.loc	1 452 17
	mfhi	$f10
	.loc	1 453 17
	mflo	$f11
	.loc	1 117 17	#@in 15
	cvt_s_w	$f13, $f10
	sw	$f13, 144($sp)
	.loc	1 118 17	#@in 15
	cvt_s_w	$f25, $f11
	.loc	1 457 25
	blez	$8, .trax_main.5
	sw	$f25, 128($sp)
.trax_main.4:
	lw	$f1, 4($sp)
	sw	$f9, 8($sp)
	sw	$f9, 12($sp)
	j	.trax_main.6
	sw	$f9, 16($sp)
.trax_main.5:
	lw	$8, 52($sp)
	lw	$14, 56($sp)
	move	$25, $f9
	move	$f11, $f20
	lw	$22, 24($sp)
	move	$f24, $f9
	j	.trax_main.115
	move	$f27, $f9
.trax_main.6:
	addiu	$f10, $f1, 1
	srl_m	$f11, $f10, 16
	.loc	1 326 5	#@in 16
	xor_m	$f10, $f10, $f11
	lw	$f25, 152($sp)
	mul	$f8, $f10, $f25
	srl_m	$f10, $f8, 15
	.loc	1 328 5	#@in 16
	xor_m	$f8, $f8, $f10
	lw	$20, 148($sp)
	mul	$f7, $f8, $20
	srl_m	$f10, $f7, 16
	.loc	1 330 5	#@in 16
	xor_m	$f8, $f7, $f10
	ori	$f7, $f8, 1
	sll	$f10, $f7, 13
	.loc	1 338 5	#@in 17
	xor_m	$f7, $f7, $f10
	srl_m	$f10, $f7, 17
	.loc	1 339 5	#@in 17
	xor_m	$f7, $f7, $f10
	sll	$f10, $f7, 5
	.loc	1 340 5	#@in 17
	xor_m	$f3, $f7, $f10
	sll	$f10, $f3, 13
	.loc	1 338 5	#@in 18
	xor_m	$f8, $f3, $f10
	srl_m	$f10, $f8, 17
	.loc	1 339 5	#@in 18
	xor_m	$f8, $f8, $f10
	sll	$f10, $f8, 5
	srl_m	$f11, $f3, 8
	.loc	1 340 5	#@in 18
	xor_m	$f28, $f8, $f10
	.loc	1 342 12	#@in 17
	cvt_s_w	$f10, $f11
	mul_s	$f10, $f10, $f18
	srl_m	$f1, $f28, 8
	.loc	1 342 12	#@in 18
	cvt_s_w	$f1, $f1
	lw	$f13, 144($sp)
	.loc	1 117 17	#@in 15
	add_s	$f10, $f13, $f10
	mul_s	$f2, $f1, $f18
	mul_s	$f10, $f10, $f15
	lw	$f25, 128($sp)
	.loc	1 118 17	#@in 15
	add_s	$f2, $f25, $f2
	lw	$f4, 140($sp)
	mul_s	$f11, $f10, $f4
	mul_s	$f2, $f2, $f15
	sub_s	$24, $f11, $5
	lw	$9, 124($sp)
	.loc	1 118 16	#@in 15
	mul_s	$f3, $f2, $9
	lw	$12, 136($sp)
	.loc	1 120 28	#@in 15
	mul_s	$f13, $24, $12
	sub_s	$15, $f3, $5
	lw	$13, 116($sp)
	.loc	1 121 28	#@in 15
	mul_s	$f1, $24, $13
	lw	$9, 132($sp)
	.loc	1 120 16	#@in 15
	add_s	$f4, $9, $f13
	lw	$1, 120($sp)
	.loc	1 120 46	#@in 15
	mul_s	$f6, $15, $1
	lw	$10, 112($sp)
	.loc	1 121 16	#@in 15
	add_s	$f0, $10, $f1
	lw	$6, 108($sp)
	.loc	1 121 46	#@in 15
	mul_s	$f2, $15, $6
	lw	$14, 104($sp)
	.loc	1 122 28	#@in 15
	mul_s	$6, $24, $14
	.loc	1 120 16	#@in 15
	add_s	$24, $f4, $f6
	.loc	1 121 16	#@in 15
	add_s	$25, $f0, $f2
	lw	$11, 100($sp)
	.loc	1 122 16	#@in 15
	add_s	$3, $11, $6
	lw	$21, 96($sp)
	.loc	1 122 46	#@in 15
	mul_s	$6, $15, $21
	.loc	1 67 12	#@in 20
	mul_s	$f6, $24, $24
	.loc	1 67 26	#@in 20
	mul_s	$f7, $25, $25
	.loc	1 122 16	#@in 15
	add_s	$27, $3, $6
	.loc	1 67 12	#@in 20
	add_s	$6, $f6, $f7
	.loc	1 67 40	#@in 20
	mul_s	$f0, $27, $27
	addiu	$f31, $sp, 684
	.loc	1 67 12	#@in 20
	add_s	$f0, $6, $f0
	FPINVSQRT	$6, $f0
	.loc	1 72 5	#@in 21
	mul_s	$4, $24, $6
	.loc	1 73 5	#@in 21
	mul_s	$7, $25, $6
	lw	$8, 52($sp)
	.loc	1 394 29	#@in 10
	blez	$8, .trax_main.8
	.loc	1 74 5	#@in 21
	mul_s	$f8, $27, $6
.trax_main.7:
	sw	$8, 52($sp)
	move	$6, $f9
	move	$f0, $5
	move	$f2, $5
	move	$f7, $5
	lw	$f10, 92($sp)
	lw	$23, 88($sp)
	lw	$fp, 84($sp)
	move	$f22, $f9
	move	$f29, $f9
	.loc	1 394 29	#@in 10
	j	.trax_main.9
	move	$f30, $f9
.trax_main.8:
	sw	$8, 52($sp)
	lw	$14, 56($sp)
	lw	$25, 8($sp)
	move	$6, $f9
	move	$f11, $f20
	move	$f29, $f9
	j	.trax_main.112
	move	$f30, $f9
.trax_main.9:
	FPINV	$f3, $4
	.loc	1 178 14	#@in 22
	LOAD	$f1, $f5, 0
	.loc	1 179 13	#@in 22
	LOAD	$f4, $f5, 3
	.loc	1 178 14	#@in 22
	sub_s	$f1, $f1, $fp
	.loc	1 179 13	#@in 22
	sub_s	$f4, $f4, $fp
	.loc	1 178 13	#@in 22
	mul_s	$3, $f1, $f3
	.loc	1 179 12	#@in 22
	mul_s	$f4, $f4, $f3
	FPMIN	$f1, $f4, $3
	FPMAX	$f4, $3, $f4
	FPMAX	$1, $f1, $zero
	lw	$f1, 76($sp)
	FPMIN	$25, $f4, $f1
	.loc	1 186 14	#@in 22
	c_olt_s	$25, $1
	bc1f	.trax_main.11
	lw	$9, 80($sp)
.trax_main.10:
	j	.trax_main.64
	lw	$10, 76($sp)
.trax_main.11:
	FPINV	$f4, $7
	.loc	1 189 14	#@in 22
	LOAD	$f6, $f5, 1
	.loc	1 190 13	#@in 22
	LOAD	$f1, $f5, 4
	.loc	1 189 14	#@in 22
	sub_s	$f6, $f6, $23
	.loc	1 190 13	#@in 22
	sub_s	$f11, $f1, $23
	.loc	1 189 13	#@in 22
	mul_s	$f1, $f6, $f4
	.loc	1 190 12	#@in 22
	mul_s	$f11, $f11, $f4
	FPMIN	$f6, $f11, $f1
	FPMAX	$f11, $f1, $f11
	FPMAX	$f1, $f6, $1
	FPMIN	$1, $f11, $25
	.loc	1 197 14	#@in 22
	c_olt_s	$1, $f1
	bc1f	.trax_main.13
	lw	$9, 80($sp)
.trax_main.12:
	j	.trax_main.64
	lw	$10, 76($sp)
.trax_main.13:
	FPINV	$8, $f8
	.loc	1 200 14	#@in 22
	LOAD	$f6, $f5, 2
	.loc	1 201 13	#@in 22
	LOAD	$f11, $f5, 5
	.loc	1 200 14	#@in 22
	sub_s	$f6, $f6, $f10
	.loc	1 201 13	#@in 22
	sub_s	$f11, $f11, $f10
	.loc	1 200 13	#@in 22
	mul_s	$f6, $f6, $8
	.loc	1 201 12	#@in 22
	mul_s	$f13, $f11, $8
	FPMIN	$f11, $f13, $f6
	FPMAX	$f6, $f6, $f13
	FPMAX	$f11, $f11, $f1
	FPMIN	$f6, $f6, $1
	.loc	1 208 14	#@in 22
	c_olt_s	$f6, $f11
	bc1f	.trax_main.15
	lw	$9, 80($sp)
.trax_main.14:
	j	.trax_main.64
	lw	$10, 76($sp)
.trax_main.15:
	addiu	$11, $sp, 172
	lw	$9, 80($sp)
	lw	$10, 76($sp)
	move	$12, $f9
	move	$13, $f9
.trax_main.16:
	sll	$f6, $13, 3
.trax_main.16.d:
	.loc	1 231 20	#@in 14
	addu	$f11, $f5, $f6
	.loc	1 232 21	#@in 14
	LOAD	$f6, $f11, 6
	.loc	1 234 21	#@in 14
	bgez	$f6, .trax_main.37
	.loc	1 233 21	#@in 14
	LOAD	$13, $f11, 7
.trax_main.17:
	sll	$f6, $13, 3
	.loc	1 174 16	#@in 23
	addu	$14, $f5, $f6
	.loc	1 178 14	#@in 23
	LOAD	$f6, $14, 0
	.loc	1 179 13	#@in 23
	LOAD	$f11, $14, 3
	.loc	1 178 14	#@in 23
	sub_s	$f6, $f6, $fp
	.loc	1 179 13	#@in 23
	sub_s	$f11, $f11, $fp
	.loc	1 178 13	#@in 23
	mul_s	$f1, $f6, $f3
	.loc	1 179 12	#@in 23
	mul_s	$f11, $f11, $f3
	FPMIN	$f6, $f11, $f1
	FPMAX	$f11, $f1, $f11
	FPMAX	$f1, $f6, $zero
	FPMIN	$f6, $f11, $10
	.loc	1 186 14	#@in 23
	c_olt_s	$f6, $f1
	bc1f	.trax_main.19
	move	$15, $f9
.trax_main.18:
	j	.trax_main.22
	move	$24, $f9
.trax_main.19:
	.loc	1 189 14	#@in 23
	LOAD	$f11, $14, 1
	.loc	1 190 13	#@in 23
	LOAD	$f13, $14, 4
	.loc	1 189 14	#@in 23
	sub_s	$f11, $f11, $23
	.loc	1 190 13	#@in 23
	sub_s	$f13, $f13, $23
	.loc	1 189 13	#@in 23
	mul_s	$f11, $f11, $f4
	.loc	1 190 12	#@in 23
	mul_s	$15, $f13, $f4
	FPMIN	$f13, $15, $f11
	FPMAX	$f11, $f11, $15
	FPMAX	$f1, $f13, $f1
	FPMIN	$f6, $f11, $f6
	.loc	1 197 14	#@in 23
	c_olt_s	$f6, $f1
	bc1f	.trax_main.21
	move	$15, $f9
.trax_main.20:
	j	.trax_main.22
	move	$24, $f9
.trax_main.21:
	.loc	1 200 14	#@in 23
	LOAD	$f11, $14, 2
	.loc	1 201 13	#@in 23
	LOAD	$f13, $14, 5
	.loc	1 200 14	#@in 23
	sub_s	$f11, $f11, $f10
	.loc	1 201 13	#@in 23
	sub_s	$f13, $f13, $f10
	.loc	1 200 13	#@in 23
	mul_s	$f11, $f11, $8
	.loc	1 201 12	#@in 23
	mul_s	$15, $f13, $8
	FPMIN	$f13, $15, $f11
	FPMAX	$f11, $f11, $15
	FPMAX	$15, $f13, $f1
	FPMIN	$f11, $f11, $f6
	c_olt_s	$f11, $15
	move	$24, $16
	movt	$24, $f9, $fcc0
	movt	$15, $f9, $fcc0
.trax_main.22:
	.loc	1 178 14	#@in 24
	LOAD	$f11, $14, 8
	.loc	1 179 13	#@in 24
	LOAD	$f13, $14, 11
	.loc	1 178 14	#@in 24
	sub_s	$f11, $f11, $fp
	.loc	1 179 13	#@in 24
	sub_s	$f13, $f13, $fp
	.loc	1 178 13	#@in 24
	mul_s	$f6, $f11, $f3
	.loc	1 179 12	#@in 24
	mul_s	$f13, $f13, $f3
	FPMIN	$f11, $f13, $f6
	FPMAX	$f13, $f6, $f13
	FPMAX	$f6, $f11, $zero
	FPMIN	$f1, $f13, $10
	.loc	1 186 14	#@in 24
	c_olt_s	$f1, $f6
	bc1f	.trax_main.24
	move	$f11, $f9
.trax_main.23:
	j	.trax_main.27
	move	$f6, $f9
.trax_main.24:
	.loc	1 189 14	#@in 24
	LOAD	$f13, $14, 9
	.loc	1 190 13	#@in 24
	LOAD	$f11, $14, 12
	.loc	1 189 14	#@in 24
	sub_s	$f13, $f13, $23
	.loc	1 190 13	#@in 24
	sub_s	$25, $f11, $23
	.loc	1 189 13	#@in 24
	mul_s	$f11, $f13, $f4
	.loc	1 190 12	#@in 24
	mul_s	$25, $25, $f4
	FPMIN	$f13, $25, $f11
	FPMAX	$f11, $f11, $25
	FPMAX	$f6, $f13, $f6
	FPMIN	$f1, $f11, $f1
	.loc	1 197 14	#@in 24
	c_olt_s	$f1, $f6
	bc1f	.trax_main.26
	move	$f11, $f9
.trax_main.25:
	j	.trax_main.27
	move	$f6, $f9
.trax_main.26:
	.loc	1 200 14	#@in 24
	LOAD	$f13, $14, 10
	.loc	1 201 13	#@in 24
	LOAD	$f11, $14, 13
	.loc	1 200 14	#@in 24
	sub_s	$f13, $f13, $f10
	.loc	1 201 13	#@in 24
	sub_s	$14, $f11, $f10
	.loc	1 200 13	#@in 24
	mul_s	$f11, $f13, $8
	.loc	1 201 12	#@in 24
	mul_s	$14, $14, $8
	FPMIN	$f13, $14, $f11
	FPMAX	$f11, $f11, $14
	FPMAX	$f6, $f13, $f6
	FPMIN	$f11, $f11, $f1
	c_olt_s	$f11, $f6
	move	$f11, $16
	movt	$f11, $f9, $fcc0
	movt	$f6, $f9, $fcc0
.trax_main.27:
	.loc	1 238 17	#@in 14
	beqz	$24, .trax_main.34
	nop
.trax_main.28:
	.loc	1 238 29	#@in 14
	beqz	$f11, .trax_main.16
	sll	$24, $12, 3
.trax_main.30:
	addiu	$14, $13, 1
	.loc	1 239 31	#@in 14
	c_ole_s	$15, $f6
	bc1f	.trax_main.32
	addu	$24, $11, $24
.trax_main.31:
	.loc	1 240 21	#@in 14
	sw	$14, 0($24)
	.loc	1 242 21	#@in 14
	j	.trax_main.33
	.loc	1 241 21	#@in 14
	sw	$f6, 4($24)
.trax_main.32:
	.loc	1 244 21	#@in 14
	sw	$13, 0($24)
	.loc	1 245 21	#@in 14
	sw	$15, 4($24)
	move	$13, $14
.trax_main.33:
	.loc	1 248 17	#@in 14
	j	.trax_main.16
	addiu	$12, $12, 1
.trax_main.34:
	.loc	1 255 17	#@in 14
	beqz	$f11, .trax_main.59
	addiu	$13, $13, 1
.trax_main.36:
	.loc	1 256 17	#@in 14
	j	.trax_main.16.d
	sll	$f6, $13, 3
.trax_main.37:
	mul	$14, $f6, $f19
	addu	$14, $13, $14
	.loc	1 261 29	#@in 14
	blez	$f6, .trax_main.59
	addiu	$14, $14, -11
.trax_main.40:
	.loc	1 46 12	#@in 26
	LOAD	$25, $13, 0
	.loc	1 47 12	#@in 26
	LOAD	$26, $13, 1
	.loc	1 48 12	#@in 26
	LOAD	$21, $13, 2
	.loc	1 46 12	#@in 27
	LOAD	$1, $13, 6
	.loc	1 47 12	#@in 27
	LOAD	$15, $13, 7
	.loc	1 48 12	#@in 27
	LOAD	$24, $13, 8
	.loc	1 46 12	#@in 28
	LOAD	$2, $13, 3
	.loc	1 47 12	#@in 28
	LOAD	$27, $13, 4
	.loc	1 54 14	#@in 29
	sub_s	$15, $15, $26
	.loc	1 55 14	#@in 29
	sub_s	$24, $24, $21
	.loc	1 53 14	#@in 29
	sub_s	$f13, $1, $25
	.loc	1 48 12	#@in 28
	LOAD	$1, $13, 5
	.loc	1 60 14	#@in 30
	mul_s	$3, $7, $24
	.loc	1 60 28	#@in 30
	mul_s	$f6, $f8, $15
	.loc	1 61 14	#@in 30
	mul_s	$f1, $f8, $f13
	.loc	1 61 28	#@in 30
	mul_s	$f11, $4, $24
	.loc	1 53 14	#@in 31
	sub_s	$22, $2, $25
	.loc	1 60 14	#@in 30
	sub_s	$2, $3, $f6
	.loc	1 54 14	#@in 31
	sub_s	$27, $27, $26
	.loc	1 61 14	#@in 30
	sub_s	$f1, $f1, $f11
	.loc	1 62 14	#@in 30
	mul_s	$3, $4, $15
	.loc	1 62 28	#@in 30
	mul_s	$f6, $7, $f13
	.loc	1 67 12	#@in 32
	mul_s	$f11, $22, $2
	.loc	1 67 26	#@in 32
	mul_s	$17, $27, $f1
	.loc	1 55 14	#@in 31
	sub_s	$1, $1, $21
	.loc	1 62 14	#@in 30
	sub_s	$f6, $3, $f6
	.loc	1 67 12	#@in 32
	add_s	$3, $f11, $17
	.loc	1 67 40	#@in 32
	mul_s	$f11, $1, $f6
	.loc	1 67 12	#@in 32
	add_s	$3, $3, $f11
	and_m	$f11, $3, $f12
	.loc	1 139 15	#@in 25
	c_olt_s	$f11, $f17
	bc1t	.trax_main.55
	.loc	1 54 14	#@in 33
	sub_s	$26, $23, $26
.trax_main.42:
	FPINV	$20, $3
	.loc	1 53 14	#@in 33
	sub_s	$3, $fp, $25
	.loc	1 67 12	#@in 34
	mul_s	$f11, $3, $2
	.loc	1 67 26	#@in 34
	mul_s	$f1, $26, $f1
	.loc	1 55 14	#@in 33
	sub_s	$2, $f10, $21
	.loc	1 67 12	#@in 34
	add_s	$f1, $f11, $f1
	.loc	1 67 40	#@in 34
	mul_s	$f6, $2, $f6
	.loc	1 67 12	#@in 34
	add_s	$f1, $f1, $f6
	.loc	1 143 9	#@in 25
	mul_s	$25, $f1, $20
	.loc	1 144 13	#@in 25
	c_olt_s	$25, $zero
	bc1t	.trax_main.55
	.loc	1 144 25	#@in 25
	c_olt_s	$5, $25
.trax_main.44:
	bc1t	.trax_main.55
	nop
.trax_main.46:
	.loc	1 60 14	#@in 35
	mul_s	$f1, $26, $1
	.loc	1 60 28	#@in 35
	mul_s	$f6, $2, $27
	.loc	1 61 14	#@in 35
	mul_s	$f11, $2, $22
	.loc	1 61 28	#@in 35
	mul_s	$2, $3, $1
	.loc	1 60 14	#@in 35
	sub_s	$1, $f1, $f6
	.loc	1 61 14	#@in 35
	sub_s	$2, $f11, $2
	.loc	1 62 14	#@in 35
	mul_s	$27, $3, $27
	.loc	1 62 28	#@in 35
	mul_s	$3, $26, $22
	.loc	1 67 12	#@in 36
	mul_s	$f1, $4, $1
	.loc	1 67 26	#@in 36
	mul_s	$f6, $7, $2
	.loc	1 62 14	#@in 35
	sub_s	$26, $27, $3
	.loc	1 67 12	#@in 36
	add_s	$3, $f1, $f6
	.loc	1 67 40	#@in 36
	mul_s	$f1, $f8, $26
	.loc	1 67 12	#@in 36
	add_s	$f1, $3, $f1
	.loc	1 147 9	#@in 25
	mul_s	$f1, $f1, $20
	.loc	1 148 13	#@in 25
	c_olt_s	$f1, $zero
	bc1t	.trax_main.55
	.loc	1 148 21	#@in 25
	add_s	$f1, $25, $f1
.trax_main.48:
	.loc	1 148 29	#@in 25
	c_olt_s	$5, $f1
	bc1t	.trax_main.55
	nop
.trax_main.50:
	.loc	1 67 12	#@in 37
	mul_s	$3, $f13, $1
	.loc	1 67 26	#@in 37
	mul_s	$f1, $15, $2
	.loc	1 67 40	#@in 37
	mul_s	$1, $24, $26
	.loc	1 67 12	#@in 37
	add_s	$2, $3, $f1
	add_s	$27, $2, $1
	.loc	1 150 9	#@in 25
	mul_s	$27, $27, $20
	.loc	1 12 15	#@in 25
	c_ole_s	$27, $f16
	bc1t	.trax_main.55
	.loc	1 151 28	#@in 25
	c_ole_s	$10, $27
.trax_main.52:
	bc1t	.trax_main.55
	c_olt_s	$27, $10
.trax_main.54:
	FPMIN	$10, $27, $10
	movt	$9, $13, $fcc0
.trax_main.55:
	.loc	1 261 29	#@in 14
	bne	$13, $14, .trax_main.40
	addiu	$13, $13, 11
.trax_main.59:
	.loc	1 275 23	#@in 14
	beqz	$12, .trax_main.64
	sll	$13, $12, 3
.trax_main.61:
	addu	$13, $11, $13
	.loc	1 278 17	#@in 14
	lw	$14, -4($13)
	.loc	1 278 31	#@in 14
	c_olt_s	$14, $10
	bc1f	.trax_main.59
	addiu	$12, $12, -1
.trax_main.62:
	.loc	1 281 9	#@in 14
	j	.trax_main.16
	.loc	1 281 16	#@in 14
	lw	$13, -8($13)
.trax_main.64:
	.loc	1 397 23	#@in 10
	bgez	$9, .trax_main.66
	lw	$3, 48($sp)
.trax_main.65:
	.loc	1 398 28	#@in 10
	mul_s	$8, $f7, $3
	lw	$f6, 44($sp)
	.loc	1 399 28	#@in 10
	mul_s	$f13, $f2, $f6
	lw	$26, 40($sp)
	.loc	1 400 28	#@in 10
	mul_s	$9, $f0, $26
	.loc	1 398 13	#@in 10
	add_s	$6, $6, $8
	.loc	1 399 13	#@in 10
	add_s	$f30, $f30, $f13
	.loc	1 400 13	#@in 10
	add_s	$f29, $f29, $9
	lw	$8, 52($sp)
	lw	$14, 56($sp)
	lw	$25, 8($sp)
	j	.trax_main.112
	move	$f11, $f20
.trax_main.66:
	.loc	1 46 12	#@in 39
	LOAD	$f3, $9, 0
	.loc	1 47 12	#@in 39
	LOAD	$f11, $9, 1
	.loc	1 48 12	#@in 39
	LOAD	$f13, $9, 2
	.loc	1 46 12	#@in 40
	LOAD	$f4, $9, 3
	.loc	1 47 12	#@in 40
	LOAD	$8, $9, 4
	.loc	1 48 12	#@in 40
	LOAD	$12, $9, 5
	.loc	1 46 12	#@in 41
	LOAD	$11, $9, 6
	.loc	1 47 12	#@in 41
	LOAD	$14, $9, 7
	.loc	1 48 12	#@in 41
	LOAD	$13, $9, 8
	.loc	1 54 14	#@in 42
	sub_s	$f1, $8, $f11
	.loc	1 55 14	#@in 42
	sub_s	$12, $12, $f13
	.loc	1 54 14	#@in 43
	sub_s	$8, $14, $f11
	.loc	1 55 14	#@in 43
	sub_s	$13, $13, $f13
	.loc	1 53 14	#@in 43
	sub_s	$f13, $11, $f3
	.loc	1 53 14	#@in 42
	sub_s	$11, $f4, $f3
	.loc	1 60 14	#@in 44
	mul_s	$14, $f1, $13
	.loc	1 60 28	#@in 44
	mul_s	$15, $12, $8
	.loc	1 61 14	#@in 44
	mul_s	$12, $12, $f13
	.loc	1 61 28	#@in 44
	mul_s	$13, $11, $13
	.loc	1 60 14	#@in 44
	sub_s	$f6, $14, $15
	.loc	1 61 14	#@in 44
	sub_s	$f11, $12, $13
	.loc	1 62 14	#@in 44
	mul_s	$8, $11, $8
	.loc	1 62 28	#@in 44
	mul_s	$f13, $f1, $f13
	.loc	1 67 12	#@in 46
	mul_s	$11, $f6, $f6
	.loc	1 67 26	#@in 46
	mul_s	$12, $f11, $f11
	.loc	1 62 14	#@in 44
	sub_s	$f13, $8, $f13
	.loc	1 67 12	#@in 46
	add_s	$8, $11, $12
	.loc	1 67 40	#@in 46
	mul_s	$11, $f13, $f13
	.loc	1 67 12	#@in 46
	add_s	$8, $8, $11
	FPINVSQRT	$8, $8
	.loc	1 72 5	#@in 47
	mul_s	$f4, $f6, $8
	.loc	1 73 5	#@in 47
	mul_s	$f3, $f11, $8
	.loc	1 67 12	#@in 48
	mul_s	$11, $f4, $4
	.loc	1 67 26	#@in 48
	mul_s	$12, $f3, $7
	.loc	1 74 5	#@in 47
	mul_s	$8, $f13, $8
	.loc	1 67 12	#@in 48
	add_s	$11, $11, $12
	.loc	1 67 40	#@in 48
	mul_s	$12, $8, $f8
	.loc	1 67 12	#@in 48
	add_s	$11, $11, $12
	.loc	1 404 36	#@in 10
	c_olt_s	$zero, $11
	bc1f	.trax_main.69
	nop
.trax_main.68:
	mul_s	$f4, $f4, $18
	mul_s	$f3, $f3, $18
	mul_s	$8, $8, $18
.trax_main.69:
	.loc	1 406 26	#@in 10
	mul_s	$f11, $10, $4
	.loc	1 407 26	#@in 10
	mul_s	$f13, $10, $7
	.loc	1 406 15	#@in 10
	add_s	$4, $fp, $f11
	.loc	1 407 15	#@in 10
	add_s	$7, $23, $f13
	.loc	1 408 26	#@in 10
	mul_s	$f8, $10, $f8
	lw	$27, 68($sp)
	.loc	1 53 14	#@in 49
	sub_s	$f13, $27, $4
	lw	$1, 64($sp)
	.loc	1 54 14	#@in 49
	sub_s	$13, $1, $7
	.loc	1 408 15	#@in 10
	add_s	$10, $f10, $f8
	.loc	1 67 12	#@in 50
	mul_s	$11, $f13, $f13
	.loc	1 67 26	#@in 50
	mul_s	$12, $13, $13
	lw	$19, 60($sp)
	.loc	1 55 14	#@in 49
	sub_s	$f6, $19, $10
	.loc	1 67 12	#@in 50
	add_s	$f11, $11, $12
	.loc	1 67 40	#@in 50
	mul_s	$11, $f6, $f6
	.loc	1 409 43	#@in 10
	LOAD	$9, $9, 10
	.loc	1 67 12	#@in 50
	add_s	$11, $f11, $11
	FPINVSQRT	$14, $11
	lw	$f11, 72($sp)
	mul	$9, $9, $f11
	move	$f11, $f20
	.loc	1 409 23	#@in 10
	addu	$12, $f11, $9
	.loc	1 46 12	#@in 51
	LOAD	$9, $12, 4
	.loc	1 47 12	#@in 51
	LOAD	$f8, $12, 5
	.loc	1 48 12	#@in 51
	LOAD	$f10, $12, 6
	.loc	1 72 5	#@in 52
	mul_s	$12, $f13, $14
	.loc	1 73 5	#@in 52
	mul_s	$13, $13, $14
	.loc	1 67 12	#@in 53
	mul_s	$15, $f4, $12
	.loc	1 67 26	#@in 53
	mul_s	$24, $f3, $13
	.loc	1 74 5	#@in 52
	mul_s	$fp, $f6, $14
	.loc	1 67 12	#@in 53
	add_s	$14, $15, $24
	.loc	1 67 40	#@in 53
	mul_s	$15, $8, $fp
	.loc	1 67 12	#@in 53
	add_s	$23, $14, $15
	.loc	1 419 19	#@in 10
	c_olt_s	$zero, $23
	bc1f	.trax_main.107
	.loc	1 413 16	#@in 10
	FPSQRT	$11, $11
.trax_main.71:
	FPINV	$14, $12
	FPINV	$15, $13
	FPINV	$24, $fp
	.loc	1 13 23	#@in 10
	mul_s	$25, $f14, $f4
	mul_s	$26, $f14, $f3
	mul_s	$27, $f14, $8
	.loc	1 416 24	#@in 10
	add_s	$21, $4, $25
	.loc	1 417 24	#@in 10
	add_s	$20, $7, $26
	.loc	1 418 24	#@in 10
	add_s	$22, $10, $27
	.loc	1 295 5	#@in 12
	sw	$zero, 684($sp)
	move	$f23, $16
.trax_main.72:
	sll	$25, $f23, 2
.trax_main.72.d:
	addu	$f13, $f31, $25
	.loc	1 297 20	#@in 12
	lw	$25, -4($f13)
	sll	$25, $25, 3
	.loc	1 174 16	#@in 54
	addu	$f20, $f5, $25
	.loc	1 178 14	#@in 54
	LOAD	$25, $f20, 0
	.loc	1 179 13	#@in 54
	LOAD	$26, $f20, 3
	.loc	1 178 14	#@in 54
	sub_s	$25, $25, $21
	.loc	1 179 13	#@in 54
	sub_s	$26, $26, $21
	.loc	1 178 13	#@in 54
	mul_s	$25, $25, $14
	.loc	1 179 12	#@in 54
	mul_s	$27, $26, $14
	FPMIN	$26, $27, $25
	FPMAX	$27, $25, $27
	FPMAX	$25, $26, $zero
	FPMIN	$26, $27, $11
	.loc	1 186 14	#@in 54
	c_olt_s	$26, $25
	bc1t	.trax_main.78
	nop
.trax_main.74:
	.loc	1 189 14	#@in 54
	LOAD	$27, $f20, 1
	.loc	1 190 13	#@in 54
	LOAD	$1, $f20, 4
	.loc	1 189 14	#@in 54
	sub_s	$27, $27, $20
	.loc	1 190 13	#@in 54
	sub_s	$1, $1, $20
	.loc	1 189 13	#@in 54
	mul_s	$27, $27, $15
	.loc	1 190 12	#@in 54
	mul_s	$2, $1, $15
	FPMIN	$1, $2, $27
	FPMAX	$27, $27, $2
	FPMAX	$25, $1, $25
	FPMIN	$26, $27, $26
	.loc	1 197 14	#@in 54
	c_olt_s	$26, $25
	bc1t	.trax_main.78
	nop
.trax_main.76:
	.loc	1 200 14	#@in 54
	LOAD	$27, $f20, 2
	.loc	1 201 13	#@in 54
	LOAD	$1, $f20, 5
	.loc	1 200 14	#@in 54
	sub_s	$27, $27, $22
	.loc	1 201 13	#@in 54
	sub_s	$1, $1, $22
	.loc	1 200 13	#@in 54
	mul_s	$27, $27, $24
	.loc	1 201 12	#@in 54
	mul_s	$2, $1, $24
	FPMIN	$1, $2, $27
	FPMAX	$27, $27, $2
	FPMAX	$25, $1, $25
	FPMIN	$26, $27, $26
	.loc	1 208 14	#@in 54
	c_olt_s	$26, $25
	bc1f	.trax_main.79
	nop
.trax_main.78:
	.loc	1 300 14	#@in 12
	j	.trax_main.103
	addiu	$f23, $f23, -1
.trax_main.79:
	.loc	1 302 17	#@in 12
	LOAD	$25, $f20, 6
	.loc	1 304 21	#@in 12
	bgez	$25, .trax_main.81
	.loc	1 303 17	#@in 12
	LOAD	$f26, $f20, 7
.trax_main.80:
	addiu	$25, $f26, 1
	.loc	1 305 13	#@in 12
	sw	$25, -4($f13)
	.loc	1 306 13	#@in 12
	sw	$f26, 0($f13)
	j	.trax_main.103
	addiu	$f23, $f23, 1
.trax_main.81:
	mul	$26, $25, $f19
	addu	$26, $f26, $26
	.loc	1 309 29	#@in 12
	blez	$25, .trax_main.102
	addiu	$f25, $26, -11
.trax_main.84:
	.loc	1 46 12	#@in 55
	LOAD	$f21, $f26, 0
	.loc	1 47 12	#@in 55
	LOAD	$f1, $f26, 1
	.loc	1 48 12	#@in 55
	LOAD	$25, $f26, 2
	.loc	1 46 12	#@in 56
	LOAD	$2, $f26, 6
	.loc	1 47 12	#@in 56
	LOAD	$f6, $f26, 7
	.loc	1 48 12	#@in 56
	LOAD	$3, $f26, 8
	.loc	1 46 12	#@in 57
	LOAD	$27, $f26, 3
	.loc	1 47 12	#@in 57
	LOAD	$26, $f26, 4
	.loc	1 54 14	#@in 58
	sub_s	$f13, $f6, $f1
	.loc	1 55 14	#@in 58
	sub_s	$f20, $3, $25
	.loc	1 53 14	#@in 58
	sub_s	$f24, $2, $f21
	.loc	1 48 12	#@in 57
	LOAD	$3, $f26, 5
	.loc	1 60 14	#@in 59
	mul_s	$2, $13, $f20
	.loc	1 60 28	#@in 59
	mul_s	$f6, $fp, $f13
	.loc	1 61 14	#@in 59
	mul_s	$f27, $fp, $f24
	.loc	1 61 28	#@in 59
	mul_s	$1, $12, $f20
	.loc	1 53 14	#@in 60
	sub_s	$17, $27, $f21
	.loc	1 60 14	#@in 59
	sub_s	$f6, $2, $f6
	.loc	1 54 14	#@in 60
	sub_s	$2, $26, $f1
	.loc	1 61 14	#@in 59
	sub_s	$26, $f27, $1
	.loc	1 62 14	#@in 59
	mul_s	$27, $12, $f13
	.loc	1 62 28	#@in 59
	mul_s	$f27, $13, $f24
	.loc	1 67 12	#@in 61
	mul_s	$1, $17, $f6
	.loc	1 67 26	#@in 61
	mul_s	$19, $2, $26
	.loc	1 55 14	#@in 60
	sub_s	$3, $3, $25
	.loc	1 62 14	#@in 59
	sub_s	$27, $27, $f27
	.loc	1 67 12	#@in 61
	add_s	$1, $1, $19
	.loc	1 67 40	#@in 61
	mul_s	$19, $3, $27
	.loc	1 67 12	#@in 61
	add_s	$1, $1, $19
	and_m	$19, $1, $f12
	.loc	1 139 15	#@in 13
	c_olt_s	$19, $f17
	bc1t	.trax_main.99
	.loc	1 53 14	#@in 62
	sub_s	$f21, $21, $f21
.trax_main.86:
	FPINV	$f27, $1
	.loc	1 54 14	#@in 62
	sub_s	$f1, $20, $f1
	.loc	1 67 12	#@in 63
	mul_s	$1, $f21, $f6
	.loc	1 67 26	#@in 63
	mul_s	$f6, $f1, $26
	.loc	1 55 14	#@in 62
	sub_s	$26, $22, $25
	.loc	1 67 12	#@in 63
	add_s	$25, $1, $f6
	.loc	1 67 40	#@in 63
	mul_s	$27, $26, $27
	.loc	1 67 12	#@in 63
	add_s	$25, $25, $27
	.loc	1 143 9	#@in 13
	mul_s	$25, $25, $f27
	.loc	1 144 13	#@in 13
	c_olt_s	$25, $zero
	bc1t	.trax_main.99
	.loc	1 144 25	#@in 13
	c_olt_s	$5, $25
.trax_main.88:
	bc1t	.trax_main.99
	nop
.trax_main.90:
	.loc	1 60 14	#@in 64
	mul_s	$27, $f1, $3
	.loc	1 60 28	#@in 64
	mul_s	$f6, $26, $2
	.loc	1 61 14	#@in 64
	mul_s	$1, $26, $17
	.loc	1 61 28	#@in 64
	mul_s	$3, $f21, $3
	.loc	1 60 14	#@in 64
	sub_s	$26, $27, $f6
	.loc	1 61 14	#@in 64
	sub_s	$3, $1, $3
	.loc	1 62 14	#@in 64
	mul_s	$27, $f21, $2
	.loc	1 62 28	#@in 64
	mul_s	$2, $f1, $17
	.loc	1 67 12	#@in 65
	mul_s	$1, $12, $26
	.loc	1 67 26	#@in 65
	mul_s	$f1, $13, $3
	.loc	1 62 14	#@in 64
	sub_s	$27, $27, $2
	.loc	1 67 12	#@in 65
	add_s	$1, $1, $f1
	.loc	1 67 40	#@in 65
	mul_s	$2, $fp, $27
	.loc	1 67 12	#@in 65
	add_s	$1, $1, $2
	.loc	1 147 9	#@in 13
	mul_s	$1, $1, $f27
	.loc	1 148 13	#@in 13
	c_olt_s	$1, $zero
	bc1t	.trax_main.99
	.loc	1 148 21	#@in 13
	add_s	$25, $25, $1
.trax_main.92:
	.loc	1 148 29	#@in 13
	c_olt_s	$5, $25
	bc1t	.trax_main.99
	nop
.trax_main.94:
	.loc	1 67 12	#@in 66
	mul_s	$25, $f24, $26
	.loc	1 67 26	#@in 66
	mul_s	$26, $f13, $3
	.loc	1 67 40	#@in 66
	mul_s	$27, $f20, $27
	.loc	1 67 12	#@in 66
	add_s	$25, $25, $26
	add_s	$25, $25, $27
	.loc	1 150 9	#@in 13
	mul_s	$25, $25, $f27
	.loc	1 12 15	#@in 13
	c_ole_s	$25, $f16
	bc1t	.trax_main.99
	.loc	1 151 28	#@in 13
	c_ole_s	$11, $25
.trax_main.96:
	bc1f	.trax_main.107
	nop
.trax_main.99:
	.loc	1 309 29	#@in 12
	bne	$f26, $f25, .trax_main.84
	addiu	$f26, $f26, 11
.trax_main.102:
	addiu	$f23, $f23, -1
.trax_main.103:
	.loc	1 296 17	#@in 12
	bgtz	$f23, .trax_main.72.d
	sll	$25, $f23, 2
.trax_main.105:
	.loc	1 422 32	#@in 10
	mul_s	$13, $f7, $9
	.loc	1 423 32	#@in 10
	mul_s	$12, $f2, $f8
	.loc	1 424 32	#@in 10
	mul_s	$11, $f0, $f10
	.loc	1 422 32	#@in 10
	mul_s	$15, $13, $23
	.loc	1 423 32	#@in 10
	mul_s	$14, $12, $23
	.loc	1 424 32	#@in 10
	mul_s	$12, $11, $23
	.loc	1 422 17	#@in 10
	add_s	$6, $6, $15
	.loc	1 423 17	#@in 10
	add_s	$f30, $f30, $14
	.loc	1 424 17	#@in 10
	add_s	$f29, $f29, $12
.trax_main.107:
	sll	$14, $f28, 13
	.loc	1 338 5	#@in 67
	xor_m	$13, $f28, $14
	srl_m	$15, $13, 17
	.loc	1 339 5	#@in 67
	xor_m	$13, $13, $15
	sll	$15, $13, 5
	.loc	1 340 5	#@in 67
	xor_m	$11, $13, $15
	sll	$12, $11, 13
	.loc	1 338 5	#@in 68
	xor_m	$12, $11, $12
	srl_m	$13, $12, 17
	.loc	1 339 5	#@in 68
	xor_m	$12, $12, $13
	sll	$13, $12, 5
	.loc	1 340 5	#@in 68
	xor_m	$f28, $12, $13
	srl_m	$2, $11, 8
	srl_m	$12, $f28, 8
	.loc	1 342 12	#@in 67
	cvt_s_w	$3, $2
	.loc	1 342 12	#@in 68
	cvt_s_w	$12, $12
	mul_s	$f1, $3, $f18
	mul_s	$13, $12, $f18
	mul_s	$f1, $f15, $f1
	mul_s	$13, $f15, $13
	sub_s	$11, $f1, $5
	sub_s	$12, $13, $5
	.loc	1 365 13	#@in 11
	mul_s	$14, $11, $11
	.loc	1 365 21	#@in 11
	mul_s	$24, $12, $12
	.loc	1 365 13	#@in 11
	add_s	$13, $14, $24
	.loc	1 366 19	#@in 11
	c_ole_s	$5, $13
	bc1t	.trax_main.107
	.loc	1 371 9	#@in 11
	and_m	$15, $f4, $f12
.trax_main.109:
	lw	$14, 56($sp)
	c_olt_s	$14, $15
	move	$25, $f9
	movt	$25, $5, $fcc0
	move	$26, $5
	movt	$26, $f9, $fcc0
	.loc	1 60 14	#@in 69
	mul_s	$15, $25, $8
	mul_s	$24, $zero, $f3
	mul_s	$27, $zero, $f4
	.loc	1 61 28	#@in 69
	mul_s	$1, $26, $8
	.loc	1 60 14	#@in 69
	sub_s	$24, $15, $24
	.loc	1 61 14	#@in 69
	sub_s	$15, $27, $1
	.loc	1 62 14	#@in 69
	mul_s	$26, $26, $f3
	.loc	1 62 28	#@in 69
	mul_s	$25, $25, $f4
	.loc	1 67 12	#@in 71
	mul_s	$27, $24, $24
	.loc	1 67 26	#@in 71
	mul_s	$1, $15, $15
	.loc	1 62 14	#@in 69
	sub_s	$25, $26, $25
	.loc	1 67 12	#@in 71
	add_s	$26, $27, $1
	.loc	1 67 40	#@in 71
	mul_s	$27, $25, $25
	sub_s	$13, $5, $13
	.loc	1 67 12	#@in 71
	add_s	$26, $26, $27
	.loc	1 367 9	#@in 11
	FPSQRT	$13, $13
	FPINVSQRT	$26, $26
	mul_s	$f13, $f14, $f4
	mul_s	$27, $f14, $f3
	mul_s	$f6, $f14, $8
	mul_s	$f7, $f7, $9
	mul_s	$f2, $f2, $f8
	mul_s	$f0, $f0, $f10
	add_s	$fp, $4, $f13
	add_s	$23, $7, $27
	add_s	$f10, $10, $f6
	addiu	$f22, $f22, 1
	.loc	1 72 5	#@in 72
	mul_s	$24, $24, $26
	.loc	1 74 5	#@in 72
	mul_s	$9, $25, $26
	.loc	1 73 5	#@in 72
	mul_s	$10, $15, $26
	.loc	1 60 14	#@in 73
	mul_s	$2, $f3, $9
	.loc	1 60 28	#@in 73
	mul_s	$4, $8, $10
	.loc	1 61 14	#@in 73
	mul_s	$15, $8, $24
	.loc	1 61 28	#@in 73
	mul_s	$25, $f4, $9
	.loc	1 60 14	#@in 73
	sub_s	$7, $2, $4
	.loc	1 61 14	#@in 73
	sub_s	$25, $15, $25
	.loc	1 62 14	#@in 73
	mul_s	$15, $f4, $10
	.loc	1 62 28	#@in 73
	mul_s	$26, $f3, $24
	.loc	1 378 14	#@in 11
	mul_s	$f1, $24, $11
	.loc	1 378 24	#@in 11
	mul_s	$f6, $7, $12
	.loc	1 379 14	#@in 11
	mul_s	$27, $10, $11
	.loc	1 379 24	#@in 11
	mul_s	$2, $25, $12
	.loc	1 62 14	#@in 73
	sub_s	$10, $15, $26
	.loc	1 378 14	#@in 11
	add_s	$f1, $f1, $f6
	.loc	1 378 34	#@in 11
	mul_s	$f4, $f4, $13
	.loc	1 379 14	#@in 11
	add_s	$3, $27, $2
	.loc	1 379 34	#@in 11
	mul_s	$7, $f3, $13
	.loc	1 380 14	#@in 11
	mul_s	$15, $9, $11
	.loc	1 380 24	#@in 11
	mul_s	$24, $10, $12
	.loc	1 378 14	#@in 11
	add_s	$9, $f1, $f4
	.loc	1 379 14	#@in 11
	add_s	$10, $3, $7
	.loc	1 380 14	#@in 11
	add_s	$15, $15, $24
	.loc	1 380 34	#@in 11
	mul_s	$24, $8, $13
	.loc	1 67 12	#@in 75
	mul_s	$f1, $9, $9
	.loc	1 67 26	#@in 75
	mul_s	$f3, $10, $10
	.loc	1 380 14	#@in 11
	add_s	$11, $15, $24
	.loc	1 67 12	#@in 75
	add_s	$24, $f1, $f3
	.loc	1 67 40	#@in 75
	mul_s	$26, $11, $11
	.loc	1 67 12	#@in 75
	add_s	$25, $24, $26
	FPINVSQRT	$15, $25
	.loc	1 72 5	#@in 76
	mul_s	$4, $9, $15
	.loc	1 73 5	#@in 76
	mul_s	$7, $10, $15
	lw	$8, 52($sp)
	.loc	1 394 29	#@in 10
	beq	$f22, $8, .trax_main.111
	.loc	1 74 5	#@in 76
	mul_s	$f8, $11, $15
.trax_main.110:
	move	$f20, $f11
	sw	$8, 52($sp)
	.loc	1 394 29	#@in 10
	j	.trax_main.9
	sw	$14, 56($sp)
.trax_main.111:
	lw	$25, 8($sp)
.trax_main.112:
	.loc	1 467 13
	add_s	$25, $25, $6
	lw	$f27, 12($sp)
	.loc	1 468 13
	add_s	$f27, $f27, $f30
	lw	$f24, 16($sp)
	.loc	1 469 13
	add_s	$f24, $f24, $f29
	lw	$f1, 4($sp)
	lw	$f25, 36($sp)
	.loc	1 457 25
	beq	$f1, $f25, .trax_main.114
	addiu	$9, $f1, 6271
.trax_main.113:
	move	$f1, $9
	move	$f20, $f11
	sw	$9, 4($sp)
	sw	$25, 8($sp)
	sw	$f27, 12($sp)
	sw	$f24, 16($sp)
	sw	$f25, 36($sp)
	sw	$8, 52($sp)
	j	.trax_main.6
	sw	$14, 56($sp)
.trax_main.114:
	lw	$22, 24($sp)
.trax_main.115:
	.loc	1 471 19
	div_s	$9, $25, $22
	.loc	1 85 13	#@in 77
	c_olt_s	$9, $zero
	bc1t	.trax_main.118
	move	$f13, $f9
.trax_main.117:
	FPMIN	$f13, $5, $9
.trax_main.118:
	.loc	1 472 19
	div_s	$10, $f27, $22
	lw	$25, 0($sp)
	lw	$23, 32($sp)
	mul	$9, $25, $23
	lw	$f10, 28($sp)
	.loc	1 439 16	#@in 8
	addu	$9, $f10, $9
	.loc	1 85 13	#@in 78
	c_olt_s	$10, $zero
	bc1f	.trax_main.120
	.loc	1 440 5	#@in 8
	STORE	$9, $f13, 0
.trax_main.119:
	.loc	1 85 13	#@in 78
	j	.trax_main.121
	move	$10, $f9
.trax_main.120:
	FPMIN	$10, $5, $10
.trax_main.121:
	.loc	1 441 5	#@in 8
	STORE	$9, $10, 1
	.loc	1 473 19
	div_s	$10, $f24, $22
	.loc	1 85 13	#@in 9
	c_olt_s	$10, $zero
	bc1f	.trax_main.123
	nop
.trax_main.122:
	j	.trax_main.124
	move	$10, $f9
.trax_main.123:
	FPMIN	$10, $5, $10
.trax_main.124:
	.loc	1 442 5	#@in 8
	STORE	$9, $10, 2
	.loc	1 451 67
	ATOMIC_INC	$25, $zero
	lw	$4, 20($sp)
	.loc	1 451 36
	slt	$9, $25, $4
	beqz	$9, .trax_main.127
	sw	$25, 0($sp)
.trax_main.125:
	lw	$25, 0($sp)
	lw	$7, 168($sp)
	move	$f20, $f11
	sw	$4, 20($sp)
	sw	$22, 24($sp)
	sw	$f10, 28($sp)
	sw	$23, 32($sp)
	sw	$8, 52($sp)
	j	.trax_main.3
	sw	$14, 56($sp)
.trax_main.127:
	jr	$ra
	addiu	$sp, $sp, 944
.TRaX_INIT:
