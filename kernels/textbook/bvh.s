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
	.file	1 "kernels/textbook/bvh.c"
	#@inline	1 shade 1 389 9 0
	#@inline	2 occluded 1 357 14 1
	#@inline	3 scene_init 1 383 5 0
	#@inline	4 vec_load 1 104 5 3
	#@inline	5 vec_load 1 105 5 3
	#@inline	6 vec_load 1 106 5 3
	#@inline	7 vec_load 1 107 5 3
	#@inline	8 vec_load 1 108 5 3
	#@inline	9 vec_load 1 109 5 3
	#@inline	10 write_color 1 390 9 0
	#@inline	11 clamp01 1 372 12 10
	#@inline	12 intersect_triangle 1 309 21 2
	#@inline	13 trace 1 388 9 0
	#@inline	14 intersect_box 1 226 10 13
	#@inline	15 camera_ray 1 387 9 0
	#@inline	16 vec_normalize 1 121 5 15
	#@inline	17 vec_dot 1 79 23 16
	#@inline	18 vec_scale 1 80 5 16
	#@inline	19 intersect_box 1 234 28 13
	#@inline	20 intersect_box 1 235 29 13
	#@inline	21 intersect_triangle 1 261 21 13
	#@inline	22 vec_load 1 130 5 21
	#@inline	23 vec_load 1 132 5 21
	#@inline	24 vec_load 1 131 5 21
	#@inline	25 vec_sub 1 134 5 21
	#@inline	26 vec_cross 1 135 5 21
	#@inline	27 vec_sub 1 133 5 21
	#@inline	28 vec_dot 1 136 11 21
	#@inline	29 vec_sub 1 140 5 21
	#@inline	30 vec_dot 1 141 9 21
	#@inline	31 vec_cross 1 144 5 21
	#@inline	32 vec_dot 1 145 9 21
	#@inline	33 vec_dot 1 148 9 21
	#@inline	34 triangle_normal 1 340 5 1
	#@inline	35 vec_load 1 320 5 34
	#@inline	36 vec_load 1 321 5 34
	#@inline	37 vec_load 1 322 5 34
	#@inline	38 vec_sub 1 323 5 34
	#@inline	39 vec_sub 1 324 5 34
	#@inline	40 vec_cross 1 325 5 34
	#@inline	41 vec_normalize 1 326 5 34
	#@inline	42 vec_dot 1 79 23 41
	#@inline	43 vec_scale 1 80 5 41
	#@inline	44 vec_dot 1 341 9 1
	#@inline	45 vec_sub 1 346 5 1
	#@inline	46 vec_dot 1 347 18 1
	#@inline	47 vec_scale 1 348 5 1
	#@inline	48 vec_dot 1 351 11 1
	#@inline	49 intersect_box 1 298 14 2
	#@inline	50 vec_load 1 130 5 12
	#@inline	51 vec_load 1 132 5 12
	#@inline	52 vec_load 1 131 5 12
	#@inline	53 vec_sub 1 134 5 12
	#@inline	54 vec_cross 1 135 5 12
	#@inline	55 vec_sub 1 133 5 12
	#@inline	56 vec_dot 1 136 11 12
	#@inline	57 vec_sub 1 140 5 12
	#@inline	58 vec_dot 1 141 9 12
	#@inline	59 vec_cross 1 144 5 12
	#@inline	60 vec_dot 1 145 9 12
	#@inline	61 vec_dot 1 148 9 12
	#@inline	62 vec_load 1 361 5 1
	#@inline	63 clamp01 1 370 12 10
	#@inline	64 clamp01 1 371 12 10
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -832
	LOAD	$12, $zero, 10
	LOAD	$11, $zero, 12
	LOAD	$10, $zero, 11
	.loc	1 294 17	#@in 2
	LOADIMM	$1, 1
	.loc	1 46 12	#@in 4
	LOAD	$8, $12, 0
	.loc	1 47 12	#@in 4
	LOAD	$9, $12, 1
	.loc	1 48 12	#@in 4
	LOAD	$f16, $12, 2
	.loc	1 46 12	#@in 5
	LOAD	$13, $12, 12
	sw	$13, 48($sp)
	.loc	1 47 12	#@in 5
	LOAD	$13, $12, 13
	sw	$13, 40($sp)
	.loc	1 48 12	#@in 5
	LOAD	$f18, $12, 14
	sw	$f18, 32($sp)
	.loc	1 46 12	#@in 6
	LOAD	$f10, $12, 15
	sw	$f10, 52($sp)
	.loc	1 47 12	#@in 6
	LOAD	$13, $12, 16
	sw	$13, 44($sp)
	.loc	1 48 12	#@in 6
	LOAD	$13, $12, 17
	sw	$13, 36($sp)
	.loc	1 46 12	#@in 7
	LOAD	$13, $12, 18
	.loc	1 47 12	#@in 7
	LOAD	$14, $12, 19
	.loc	1 48 12	#@in 7
	LOAD	$f15, $12, 20
	.loc	1 46 12	#@in 8
	LOAD	$15, $11, 0
	.loc	1 47 12	#@in 8
	LOAD	$24, $11, 1
	.loc	1 48 12	#@in 8
	LOAD	$25, $11, 2
	.loc	1 46 12	#@in 9
	LOAD	$27, $10, 0
	sw	$27, 16($sp)
	.loc	1 47 12	#@in 9
	LOAD	$2, $10, 1
	sw	$2, 20($sp)
	.loc	1 48 12	#@in 9
	LOAD	$19, $10, 2
	sw	$19, 24($sp)
	.loc	1 384 16
	ATOMIC_INC	$f4, $zero
	LOAD	$3, $zero, 1
	LOAD	$6, $zero, 4
	LOAD	$f11, $zero, 8
	LOAD	$5, $zero, 2
	sw	$5, 56($sp)
	LOAD	$5, $zero, 5
	LOAD	$f12, $zero, 9
	sw	$f12, 8($sp)
	LOAD	$f5, $zero, 7
	sw	$f5, 0($sp)
	.loc	1 384 36
	mul	$6, $3, $6
	LOADIMM	$f1, 1065353216
	.loc	1 85 13	#@in 11
	LOADIMM	$f3, 0
	LOADIMM	$f12, 3
	sw	$f12, 4($sp)
	LOADIMM	$7, 25
	LOADIMM	$f0, 1045220557
	LOADIMM	$10, 1061997773
	sw	$10, 12($sp)
	.loc	1 13 15	#@in 12
	LOADIMM	$f6, 953267991
	.loc	1 137 15	#@in 12
	LOADIMM	$f7, 841731191
	LOADIMM	$f9, 2147483647
	LOADIMM	$f13, 11
	.loc	1 14 23	#@in 1
	LOADIMM	$f14, 1008981770
	LOADIMM	$f19, -1082130432
	.loc	1 226 10	#@in 13
	LOADIMM	$16, 1900671690
	LOADIMM	$17, 1073741824
	LOADIMM	$18, 1056964608
	.loc	1 384 36
	slt	$10, $f4, $6
	.loc	1 222 14	#@in 13
	negu	$f10, $1
	sw	$f10, 28($sp)
	.loc	1 384 36
	beqz	$10, .trax_main.113
	addiu	$f27, $sp, 572
.trax_main.3:
	.loc	1 385 17
	div	$zero, $f4, $3
	.loc	1 176 14	#@in 14
	LOAD	$11, $f11, 0
	.loc	1 177 13	#@in 14
	LOAD	$10, $f11, 3
	.loc	1 385 17
	mfhi	$12
	.loc	1 115 17	#@in 15
	cvt_s_w	$12, $12
	.loc	1 386 17
	mflo	$f17
	add_s	$12, $12, $18
	.loc	1 116 17	#@in 15
	cvt_s_w	$f17, $f17
	mul_s	$12, $12, $17
	add_s	$f17, $f17, $18
	lw	$f2, 56($sp)
	mul_s	$12, $12, $f2
	mul_s	$f17, $f17, $17
	sub_s	$f5, $12, $f1
	.loc	1 116 16	#@in 15
	mul_s	$f18, $f17, $5
	lw	$f10, 52($sp)
	.loc	1 118 28	#@in 15
	mul_s	$12, $f5, $f10
	sub_s	$f8, $f18, $f1
	lw	$2, 44($sp)
	.loc	1 119 28	#@in 15
	mul_s	$f18, $f5, $2
	lw	$27, 48($sp)
	.loc	1 118 16	#@in 15
	add_s	$12, $27, $12
	.loc	1 118 46	#@in 15
	mul_s	$26, $f8, $13
	lw	$f10, 40($sp)
	.loc	1 119 16	#@in 15
	add_s	$f18, $f10, $f18
	.loc	1 119 46	#@in 15
	mul_s	$27, $f8, $14
	lw	$2, 36($sp)
	.loc	1 120 28	#@in 15
	mul_s	$f12, $f5, $2
	.loc	1 118 16	#@in 15
	add_s	$f5, $12, $26
	.loc	1 119 16	#@in 15
	add_s	$22, $f18, $27
	lw	$f18, 32($sp)
	.loc	1 120 16	#@in 15
	add_s	$f10, $f18, $f12
	.loc	1 120 46	#@in 15
	mul_s	$f12, $f8, $f15
	.loc	1 67 12	#@in 17
	mul_s	$12, $f5, $f5
	.loc	1 67 26	#@in 17
	mul_s	$26, $22, $22
	.loc	1 120 16	#@in 15
	add_s	$23, $f10, $f12
	.loc	1 67 12	#@in 17
	add_s	$12, $12, $26
	.loc	1 67 40	#@in 17
	mul_s	$f17, $23, $23
	.loc	1 176 14	#@in 14
	sub_s	$f18, $11, $8
	.loc	1 67 12	#@in 17
	add_s	$f17, $12, $f17
	.loc	1 177 13	#@in 14
	sub_s	$10, $10, $8
	FPINVSQRT	$fp, $f17
	.loc	1 72 5	#@in 18
	mul_s	$21, $f5, $fp
	FPINV	$f21, $21
	.loc	1 176 13	#@in 14
	mul_s	$f18, $f18, $f21
	.loc	1 177 12	#@in 14
	mul_s	$10, $10, $f21
	FPMIN	$f17, $10, $f18
	FPMAX	$10, $f18, $10
	FPMAX	$f18, $f17, $zero
	FPMIN	$f10, $10, $16
	.loc	1 184 14	#@in 14
	c_olt_s	$f10, $f18
	bc1f	.trax_main.5
	lw	$20, 28($sp)
.trax_main.4:
	j	.trax_main.58
	move	$f20, $16
.trax_main.5:
	.loc	1 73 5	#@in 18
	mul_s	$f22, $22, $fp
	.loc	1 187 14	#@in 14
	LOAD	$10, $f11, 1
	FPINV	$f23, $f22
	.loc	1 188 13	#@in 14
	LOAD	$11, $f11, 4
	.loc	1 187 14	#@in 14
	sub_s	$10, $10, $9
	.loc	1 188 13	#@in 14
	sub_s	$11, $11, $9
	.loc	1 187 13	#@in 14
	mul_s	$10, $10, $f23
	.loc	1 188 12	#@in 14
	mul_s	$12, $11, $f23
	FPMIN	$11, $12, $10
	FPMAX	$10, $10, $12
	FPMAX	$f18, $11, $f18
	FPMIN	$10, $10, $f10
	.loc	1 195 14	#@in 14
	c_olt_s	$10, $f18
	bc1f	.trax_main.7
	lw	$20, 28($sp)
.trax_main.6:
	j	.trax_main.58
	move	$f20, $16
.trax_main.7:
	.loc	1 74 5	#@in 18
	mul_s	$f24, $23, $fp
	.loc	1 198 14	#@in 14
	LOAD	$11, $f11, 2
	FPINV	$f25, $f24
	.loc	1 199 13	#@in 14
	LOAD	$12, $f11, 5
	.loc	1 198 14	#@in 14
	sub_s	$11, $11, $f16
	.loc	1 199 13	#@in 14
	sub_s	$12, $12, $f16
	.loc	1 198 13	#@in 14
	mul_s	$11, $11, $f25
	.loc	1 199 12	#@in 14
	mul_s	$26, $12, $f25
	FPMIN	$12, $26, $11
	FPMAX	$11, $11, $26
	FPMAX	$12, $12, $f18
	FPMIN	$10, $11, $10
	.loc	1 206 14	#@in 14
	c_olt_s	$10, $12
	bc1f	.trax_main.9
	lw	$20, 28($sp)
.trax_main.8:
	j	.trax_main.58
	move	$f20, $16
.trax_main.9:
	addiu	$f26, $sp, 60
	lw	$20, 28($sp)
	move	$f20, $16
	move	$f28, $f3
	move	$f29, $f3
.trax_main.10:
	sll	$10, $f29, 3
.trax_main.10.d:
	.loc	1 229 20	#@in 13
	addu	$11, $f11, $10
	.loc	1 230 21	#@in 13
	LOAD	$10, $11, 6
	.loc	1 232 21	#@in 13
	bgez	$10, .trax_main.31
	.loc	1 231 21	#@in 13
	LOAD	$f29, $11, 7
.trax_main.11:
	sll	$10, $f29, 3
	.loc	1 172 16	#@in 19
	addu	$f30, $f11, $10
	.loc	1 176 14	#@in 19
	LOAD	$10, $f30, 0
	.loc	1 177 13	#@in 19
	LOAD	$11, $f30, 3
	.loc	1 176 14	#@in 19
	sub_s	$10, $10, $8
	.loc	1 177 13	#@in 19
	sub_s	$11, $11, $8
	.loc	1 176 13	#@in 19
	mul_s	$10, $10, $f21
	.loc	1 177 12	#@in 19
	mul_s	$12, $11, $f21
	FPMIN	$11, $12, $10
	FPMAX	$10, $10, $12
	FPMAX	$f18, $11, $zero
	FPMIN	$10, $10, $f20
	.loc	1 184 14	#@in 19
	c_olt_s	$10, $f18
	bc1f	.trax_main.13
	move	$26, $f3
.trax_main.12:
	j	.trax_main.16
	move	$27, $f3
.trax_main.13:
	.loc	1 187 14	#@in 19
	LOAD	$11, $f30, 1
	.loc	1 188 13	#@in 19
	LOAD	$12, $f30, 4
	.loc	1 187 14	#@in 19
	sub_s	$11, $11, $9
	.loc	1 188 13	#@in 19
	sub_s	$12, $12, $9
	.loc	1 187 13	#@in 19
	mul_s	$11, $11, $f23
	.loc	1 188 12	#@in 19
	mul_s	$26, $12, $f23
	FPMIN	$12, $26, $11
	FPMAX	$26, $11, $26
	FPMAX	$11, $12, $f18
	FPMIN	$f18, $26, $10
	.loc	1 195 14	#@in 19
	c_olt_s	$f18, $11
	bc1f	.trax_main.15
	move	$26, $f3
.trax_main.14:
	j	.trax_main.16
	move	$27, $f3
.trax_main.15:
	.loc	1 198 14	#@in 19
	LOAD	$10, $f30, 2
	.loc	1 199 13	#@in 19
	LOAD	$12, $f30, 5
	.loc	1 198 14	#@in 19
	sub_s	$10, $10, $f16
	.loc	1 199 13	#@in 19
	sub_s	$12, $12, $f16
	.loc	1 198 13	#@in 19
	mul_s	$10, $10, $f25
	.loc	1 199 12	#@in 19
	mul_s	$26, $12, $f25
	FPMIN	$12, $26, $10
	FPMAX	$10, $10, $26
	FPMAX	$26, $12, $11
	FPMIN	$10, $10, $f18
	c_olt_s	$10, $26
	move	$27, $1
	movt	$27, $f3, $fcc0
	movt	$26, $f3, $fcc0
.trax_main.16:
	.loc	1 176 14	#@in 20
	LOAD	$10, $f30, 8
	.loc	1 177 13	#@in 20
	LOAD	$11, $f30, 11
	.loc	1 176 14	#@in 20
	sub_s	$10, $10, $8
	.loc	1 177 13	#@in 20
	sub_s	$11, $11, $8
	.loc	1 176 13	#@in 20
	mul_s	$10, $10, $f21
	.loc	1 177 12	#@in 20
	mul_s	$12, $11, $f21
	FPMIN	$11, $12, $10
	FPMAX	$12, $10, $12
	FPMAX	$10, $11, $zero
	FPMIN	$f18, $12, $f20
	.loc	1 184 14	#@in 20
	c_olt_s	$f18, $10
	bc1f	.trax_main.18
	move	$f5, $f3
.trax_main.17:
	j	.trax_main.21
	move	$f8, $f3
.trax_main.18:
	.loc	1 187 14	#@in 20
	LOAD	$11, $f30, 9
	.loc	1 188 13	#@in 20
	LOAD	$12, $f30, 12
	.loc	1 187 14	#@in 20
	sub_s	$11, $11, $9
	.loc	1 188 13	#@in 20
	sub_s	$12, $12, $9
	.loc	1 187 13	#@in 20
	mul_s	$11, $11, $f23
	.loc	1 188 12	#@in 20
	mul_s	$2, $12, $f23
	FPMIN	$12, $2, $11
	FPMAX	$11, $11, $2
	FPMAX	$10, $12, $10
	FPMIN	$f18, $11, $f18
	.loc	1 195 14	#@in 20
	c_olt_s	$f18, $10
	bc1f	.trax_main.20
	move	$f5, $f3
.trax_main.19:
	j	.trax_main.21
	move	$f8, $f3
.trax_main.20:
	.loc	1 198 14	#@in 20
	LOAD	$11, $f30, 10
	.loc	1 199 13	#@in 20
	LOAD	$12, $f30, 13
	.loc	1 198 14	#@in 20
	sub_s	$11, $11, $f16
	.loc	1 199 13	#@in 20
	sub_s	$12, $12, $f16
	.loc	1 198 13	#@in 20
	mul_s	$11, $11, $f25
	.loc	1 199 12	#@in 20
	mul_s	$2, $12, $f25
	FPMIN	$12, $2, $11
	FPMAX	$11, $11, $2
	FPMAX	$f5, $12, $10
	FPMIN	$10, $11, $f18
	c_olt_s	$10, $f5
	move	$f8, $1
	movt	$f8, $f3, $fcc0
	movt	$f5, $f3, $fcc0
.trax_main.21:
	.loc	1 236 17	#@in 13
	beqz	$27, .trax_main.28
	nop
.trax_main.22:
	.loc	1 236 29	#@in 13
	beqz	$f8, .trax_main.10.d
	sll	$10, $f29, 3
.trax_main.24:
	sll	$11, $f28, 3
	addiu	$10, $f29, 1
	.loc	1 237 31	#@in 13
	c_ole_s	$26, $f5
	bc1f	.trax_main.26
	addu	$11, $f26, $11
.trax_main.25:
	.loc	1 238 21	#@in 13
	sw	$10, 0($11)
	.loc	1 240 21	#@in 13
	j	.trax_main.27
	.loc	1 239 21	#@in 13
	sw	$f5, 4($11)
.trax_main.26:
	.loc	1 242 21	#@in 13
	sw	$f29, 0($11)
	.loc	1 243 21	#@in 13
	sw	$26, 4($11)
	move	$f29, $10
.trax_main.27:
	.loc	1 246 17	#@in 13
	j	.trax_main.10
	addiu	$f28, $f28, 1
.trax_main.28:
	.loc	1 253 17	#@in 13
	beqz	$f8, .trax_main.53
	addiu	$f29, $f29, 1
.trax_main.30:
	.loc	1 254 17	#@in 13
	j	.trax_main.10.d
	sll	$10, $f29, 3
.trax_main.31:
	mul	$f2, $10, $f13
	addu	$f2, $f29, $f2
	.loc	1 259 29	#@in 13
	blez	$10, .trax_main.53
	addiu	$f30, $f2, -11
.trax_main.34:
	.loc	1 46 12	#@in 22
	LOAD	$12, $f29, 0
	.loc	1 47 12	#@in 22
	LOAD	$11, $f29, 1
	.loc	1 48 12	#@in 22
	LOAD	$19, $f29, 2
	.loc	1 46 12	#@in 23
	LOAD	$f2, $f29, 6
	.loc	1 47 12	#@in 23
	LOAD	$f18, $f29, 7
	.loc	1 48 12	#@in 23
	LOAD	$f10, $f29, 8
	.loc	1 46 12	#@in 24
	LOAD	$f8, $f29, 3
	.loc	1 47 12	#@in 24
	LOAD	$f5, $f29, 4
	.loc	1 54 14	#@in 25
	sub_s	$f31, $f18, $11
	.loc	1 55 14	#@in 25
	sub_s	$26, $f10, $19
	.loc	1 53 14	#@in 25
	sub_s	$27, $f2, $12
	.loc	1 48 12	#@in 24
	LOAD	$f18, $f29, 5
	.loc	1 60 14	#@in 26
	mul_s	$f10, $f22, $26
	.loc	1 60 28	#@in 26
	mul_s	$4, $f24, $f31
	.loc	1 61 14	#@in 26
	mul_s	$2, $f24, $27
	.loc	1 61 28	#@in 26
	mul_s	$f12, $21, $26
	.loc	1 53 14	#@in 27
	sub_s	$10, $f8, $12
	.loc	1 60 14	#@in 26
	sub_s	$f2, $f10, $4
	.loc	1 54 14	#@in 27
	sub_s	$f10, $f5, $11
	.loc	1 61 14	#@in 26
	sub_s	$f5, $2, $f12
	.loc	1 62 14	#@in 26
	mul_s	$2, $21, $f31
	.loc	1 62 28	#@in 26
	mul_s	$f12, $f22, $27
	.loc	1 67 12	#@in 28
	mul_s	$4, $10, $f2
	.loc	1 67 26	#@in 28
	mul_s	$f17, $f10, $f5
	.loc	1 55 14	#@in 27
	sub_s	$f18, $f18, $19
	.loc	1 62 14	#@in 26
	sub_s	$f8, $2, $f12
	.loc	1 67 12	#@in 28
	add_s	$f17, $4, $f17
	.loc	1 67 40	#@in 28
	mul_s	$2, $f18, $f8
	.loc	1 67 12	#@in 28
	add_s	$f12, $f17, $2
	and_m	$f17, $f12, $f9
	.loc	1 137 15	#@in 21
	c_olt_s	$f17, $f7
	bc1t	.trax_main.49
	.loc	1 53 14	#@in 29
	sub_s	$12, $8, $12
.trax_main.36:
	FPINV	$2, $f12
	.loc	1 54 14	#@in 29
	sub_s	$4, $9, $11
	.loc	1 67 12	#@in 30
	mul_s	$f17, $12, $f2
	.loc	1 67 26	#@in 30
	mul_s	$11, $4, $f5
	.loc	1 55 14	#@in 29
	sub_s	$f2, $f16, $19
	.loc	1 67 12	#@in 30
	add_s	$f17, $f17, $11
	.loc	1 67 40	#@in 30
	mul_s	$11, $f2, $f8
	.loc	1 67 12	#@in 30
	add_s	$f17, $f17, $11
	.loc	1 141 9	#@in 21
	mul_s	$11, $f17, $2
	.loc	1 142 13	#@in 21
	c_olt_s	$11, $zero
	bc1t	.trax_main.49
	.loc	1 142 25	#@in 21
	c_olt_s	$f1, $11
.trax_main.38:
	bc1t	.trax_main.49
	nop
.trax_main.40:
	.loc	1 60 14	#@in 31
	mul_s	$f5, $4, $f18
	.loc	1 60 28	#@in 31
	mul_s	$f8, $f2, $f10
	.loc	1 61 14	#@in 31
	mul_s	$f17, $f2, $10
	.loc	1 61 28	#@in 31
	mul_s	$f18, $12, $f18
	.loc	1 60 14	#@in 31
	sub_s	$f2, $f5, $f8
	.loc	1 61 14	#@in 31
	sub_s	$f5, $f17, $f18
	.loc	1 62 14	#@in 31
	mul_s	$f12, $12, $f10
	.loc	1 62 28	#@in 31
	mul_s	$f17, $4, $10
	.loc	1 67 12	#@in 32
	mul_s	$10, $21, $f2
	.loc	1 67 26	#@in 32
	mul_s	$12, $f22, $f5
	.loc	1 62 14	#@in 31
	sub_s	$f8, $f12, $f17
	.loc	1 67 12	#@in 32
	add_s	$f17, $10, $12
	.loc	1 67 40	#@in 32
	mul_s	$f18, $f24, $f8
	.loc	1 67 12	#@in 32
	add_s	$f17, $f17, $f18
	.loc	1 145 9	#@in 21
	mul_s	$f17, $f17, $2
	.loc	1 146 13	#@in 21
	c_olt_s	$f17, $zero
	bc1t	.trax_main.49
	.loc	1 146 21	#@in 21
	add_s	$f17, $11, $f17
.trax_main.42:
	.loc	1 146 29	#@in 21
	c_olt_s	$f1, $f17
	bc1t	.trax_main.49
	nop
.trax_main.44:
	.loc	1 67 12	#@in 33
	mul_s	$f12, $27, $f2
	.loc	1 67 26	#@in 33
	mul_s	$f17, $f31, $f5
	.loc	1 67 40	#@in 33
	mul_s	$f18, $26, $f8
	.loc	1 67 12	#@in 33
	add_s	$f12, $f12, $f17
	add_s	$f10, $f12, $f18
	.loc	1 148 9	#@in 21
	mul_s	$f10, $f10, $2
	.loc	1 13 15	#@in 21
	c_ole_s	$f10, $f6
	bc1t	.trax_main.49
	.loc	1 149 28	#@in 21
	c_ole_s	$f20, $f10
.trax_main.46:
	bc1t	.trax_main.49
	c_olt_s	$f10, $f20
.trax_main.48:
	FPMIN	$f20, $f10, $f20
	movt	$20, $f29, $fcc0
.trax_main.49:
	.loc	1 259 29	#@in 13
	bne	$f29, $f30, .trax_main.34
	addiu	$f29, $f29, 11
.trax_main.53:
	.loc	1 273 23	#@in 13
	beqz	$f28, .trax_main.58
	sll	$10, $f28, 3
.trax_main.55:
	addu	$10, $f26, $10
	.loc	1 276 17	#@in 13
	lw	$11, -4($10)
	.loc	1 276 31	#@in 13
	c_olt_s	$11, $f20
	bc1f	.trax_main.53
	addiu	$f28, $f28, -1
.trax_main.56:
	.loc	1 279 9	#@in 13
	j	.trax_main.10
	.loc	1 279 16	#@in 13
	lw	$f29, -8($10)
.trax_main.58:
	.loc	1 336 18	#@in 1
	bgez	$20, .trax_main.60
	lw	$12, 20($sp)
.trax_main.59:
	lw	$4, 12($sp)
	lw	$f5, 8($sp)
	lw	$f10, 16($sp)
	j	.trax_main.101
	lw	$f18, 24($sp)
.trax_main.60:
	.loc	1 46 12	#@in 35
	LOAD	$f18, $20, 0
	.loc	1 47 12	#@in 35
	LOAD	$12, $20, 1
	.loc	1 48 12	#@in 35
	LOAD	$11, $20, 2
	.loc	1 46 12	#@in 36
	LOAD	$10, $20, 3
	.loc	1 47 12	#@in 36
	LOAD	$27, $20, 4
	.loc	1 48 12	#@in 36
	LOAD	$2, $20, 5
	.loc	1 46 12	#@in 37
	LOAD	$26, $20, 6
	.loc	1 47 12	#@in 37
	LOAD	$f2, $20, 7
	.loc	1 48 12	#@in 37
	LOAD	$4, $20, 8
	.loc	1 54 14	#@in 38
	sub_s	$f10, $27, $12
	.loc	1 55 14	#@in 38
	sub_s	$27, $2, $11
	.loc	1 54 14	#@in 39
	sub_s	$12, $f2, $12
	.loc	1 55 14	#@in 39
	sub_s	$11, $4, $11
	.loc	1 53 14	#@in 39
	sub_s	$26, $26, $f18
	.loc	1 53 14	#@in 38
	sub_s	$f18, $10, $f18
	.loc	1 60 14	#@in 40
	mul_s	$10, $f10, $11
	.loc	1 60 28	#@in 40
	mul_s	$2, $27, $12
	.loc	1 61 14	#@in 40
	mul_s	$27, $27, $26
	.loc	1 61 28	#@in 40
	mul_s	$11, $f18, $11
	.loc	1 60 14	#@in 40
	sub_s	$10, $10, $2
	.loc	1 61 14	#@in 40
	sub_s	$11, $27, $11
	.loc	1 62 14	#@in 40
	mul_s	$12, $f18, $12
	.loc	1 62 28	#@in 40
	mul_s	$27, $f10, $26
	.loc	1 67 12	#@in 42
	mul_s	$26, $10, $10
	.loc	1 67 26	#@in 42
	mul_s	$2, $11, $11
	.loc	1 62 14	#@in 40
	sub_s	$12, $12, $27
	.loc	1 67 12	#@in 42
	add_s	$26, $26, $2
	.loc	1 67 40	#@in 42
	mul_s	$27, $12, $12
	mul_s	$f10, $22, $fp
	.loc	1 67 12	#@in 42
	add_s	$26, $26, $27
	mul_s	$f18, $23, $fp
	FPINVSQRT	$2, $26
	.loc	1 72 5	#@in 43
	mul_s	$26, $10, $2
	.loc	1 73 5	#@in 43
	mul_s	$27, $11, $2
	.loc	1 67 12	#@in 44
	mul_s	$10, $26, $21
	.loc	1 67 26	#@in 44
	mul_s	$11, $27, $f10
	.loc	1 74 5	#@in 43
	mul_s	$f24, $12, $2
	.loc	1 67 12	#@in 44
	add_s	$10, $10, $11
	.loc	1 67 40	#@in 44
	mul_s	$11, $f24, $f18
	.loc	1 67 12	#@in 44
	add_s	$10, $10, $11
	.loc	1 341 32	#@in 1
	c_olt_s	$zero, $10
	bc1f	.trax_main.63
	nop
.trax_main.62:
	mul_s	$26, $26, $f19
	mul_s	$27, $27, $f19
	mul_s	$f24, $f24, $f19
.trax_main.63:
	.loc	1 343 22	#@in 1
	mul_s	$10, $f20, $21
	.loc	1 344 22	#@in 1
	mul_s	$11, $f20, $f10
	.loc	1 343 11	#@in 1
	add_s	$f10, $8, $10
	.loc	1 344 11	#@in 1
	add_s	$10, $9, $11
	.loc	1 345 22	#@in 1
	mul_s	$f17, $f20, $f18
	.loc	1 53 14	#@in 45
	sub_s	$f18, $15, $f10
	.loc	1 54 14	#@in 45
	sub_s	$12, $24, $10
	.loc	1 345 11	#@in 1
	add_s	$11, $f16, $f17
	.loc	1 67 12	#@in 46
	mul_s	$4, $f18, $f18
	.loc	1 67 26	#@in 46
	mul_s	$f2, $12, $12
	.loc	1 55 14	#@in 45
	sub_s	$2, $25, $11
	.loc	1 67 12	#@in 46
	add_s	$4, $4, $f2
	.loc	1 67 40	#@in 46
	mul_s	$f2, $2, $2
	.loc	1 67 12	#@in 46
	add_s	$f2, $4, $f2
	FPINVSQRT	$4, $f2
	.loc	1 347 12	#@in 1
	FPSQRT	$21, $f2
	.loc	1 72 5	#@in 47
	mul_s	$22, $f18, $4
	.loc	1 73 5	#@in 47
	mul_s	$23, $12, $4
	.loc	1 67 12	#@in 48
	mul_s	$12, $26, $22
	.loc	1 67 26	#@in 48
	mul_s	$f2, $27, $23
	.loc	1 74 5	#@in 47
	mul_s	$fp, $2, $4
	.loc	1 67 12	#@in 48
	add_s	$12, $12, $f2
	.loc	1 67 40	#@in 48
	mul_s	$2, $f24, $fp
	.loc	1 67 12	#@in 48
	add_s	$f20, $12, $2
	.loc	1 352 15	#@in 1
	c_olt_s	$zero, $f20
	bc1t	.trax_main.65.d
	FPINV	$f21, $22
.trax_main.64:
	lw	$4, 12($sp)
	j	.trax_main.100
	move	$f2, $f0
.trax_main.65:
	FPINV	$f21, $22
.trax_main.65.d:
	FPINV	$f22, $23
	FPINV	$f23, $fp
	.loc	1 14 23	#@in 1
	mul_s	$12, $f14, $26
	mul_s	$26, $f14, $27
	mul_s	$27, $f14, $f24
	.loc	1 353 24	#@in 1
	add_s	$f24, $f10, $12
	.loc	1 354 24	#@in 1
	add_s	$f25, $10, $26
	.loc	1 355 24	#@in 1
	add_s	$f26, $11, $27
	.loc	1 293 5	#@in 2
	sw	$zero, 572($sp)
	move	$f28, $1
.trax_main.66:
	sll	$10, $f28, 2
.trax_main.66.d:
	addu	$26, $f27, $10
	.loc	1 295 20	#@in 2
	lw	$10, -4($26)
	sll	$10, $10, 3
	.loc	1 172 16	#@in 49
	addu	$27, $f11, $10
	.loc	1 176 14	#@in 49
	LOAD	$10, $27, 0
	.loc	1 177 13	#@in 49
	LOAD	$11, $27, 3
	.loc	1 176 14	#@in 49
	sub_s	$10, $10, $f24
	.loc	1 177 13	#@in 49
	sub_s	$11, $11, $f24
	.loc	1 176 13	#@in 49
	mul_s	$10, $10, $f21
	.loc	1 177 12	#@in 49
	mul_s	$12, $11, $f21
	FPMIN	$11, $12, $10
	FPMAX	$12, $10, $12
	FPMAX	$10, $11, $zero
	FPMIN	$f18, $12, $21
	.loc	1 184 14	#@in 49
	c_olt_s	$f18, $10
	bc1t	.trax_main.72
	nop
.trax_main.68:
	.loc	1 187 14	#@in 49
	LOAD	$11, $27, 1
	.loc	1 188 13	#@in 49
	LOAD	$12, $27, 4
	.loc	1 187 14	#@in 49
	sub_s	$11, $11, $f25
	.loc	1 188 13	#@in 49
	sub_s	$12, $12, $f25
	.loc	1 187 13	#@in 49
	mul_s	$11, $11, $f22
	.loc	1 188 12	#@in 49
	mul_s	$2, $12, $f22
	FPMIN	$12, $2, $11
	FPMAX	$11, $11, $2
	FPMAX	$10, $12, $10
	FPMIN	$f18, $11, $f18
	.loc	1 195 14	#@in 49
	c_olt_s	$f18, $10
	bc1t	.trax_main.72
	nop
.trax_main.70:
	.loc	1 198 14	#@in 49
	LOAD	$11, $27, 2
	.loc	1 199 13	#@in 49
	LOAD	$12, $27, 5
	.loc	1 198 14	#@in 49
	sub_s	$11, $11, $f26
	.loc	1 199 13	#@in 49
	sub_s	$12, $12, $f26
	.loc	1 198 13	#@in 49
	mul_s	$11, $11, $f23
	.loc	1 199 12	#@in 49
	mul_s	$2, $12, $f23
	FPMIN	$12, $2, $11
	FPMAX	$11, $11, $2
	FPMAX	$10, $12, $10
	FPMIN	$11, $11, $f18
	.loc	1 206 14	#@in 49
	c_olt_s	$11, $10
	bc1f	.trax_main.73
	nop
.trax_main.72:
	.loc	1 298 14	#@in 2
	j	.trax_main.97
	addiu	$f28, $f28, -1
.trax_main.73:
	.loc	1 300 17	#@in 2
	LOAD	$10, $27, 6
	.loc	1 302 21	#@in 2
	bgez	$10, .trax_main.75
	.loc	1 301 17	#@in 2
	LOAD	$f29, $27, 7
.trax_main.74:
	addiu	$f17, $f29, 1
	.loc	1 303 13	#@in 2
	sw	$f17, -4($26)
	.loc	1 304 13	#@in 2
	sw	$f29, 0($26)
	j	.trax_main.97
	addiu	$f28, $f28, 1
.trax_main.75:
	mul	$11, $10, $f13
	addu	$11, $f29, $11
	.loc	1 307 29	#@in 2
	blez	$10, .trax_main.96
	addiu	$f30, $11, -11
.trax_main.78:
	.loc	1 46 12	#@in 50
	LOAD	$11, $f29, 0
	.loc	1 47 12	#@in 50
	LOAD	$12, $f29, 1
	.loc	1 48 12	#@in 50
	LOAD	$10, $f29, 2
	.loc	1 46 12	#@in 51
	LOAD	$27, $f29, 6
	.loc	1 47 12	#@in 51
	LOAD	$26, $f29, 7
	.loc	1 48 12	#@in 51
	LOAD	$2, $f29, 8
	.loc	1 46 12	#@in 52
	LOAD	$4, $f29, 3
	.loc	1 47 12	#@in 52
	LOAD	$f2, $f29, 4
	.loc	1 54 14	#@in 53
	sub_s	$26, $26, $12
	.loc	1 55 14	#@in 53
	sub_s	$f31, $2, $10
	.loc	1 53 14	#@in 53
	sub_s	$27, $27, $11
	.loc	1 48 12	#@in 52
	LOAD	$2, $f29, 5
	.loc	1 60 14	#@in 54
	mul_s	$f5, $23, $f31
	.loc	1 60 28	#@in 54
	mul_s	$f10, $fp, $26
	.loc	1 61 14	#@in 54
	mul_s	$f8, $fp, $27
	.loc	1 61 28	#@in 54
	mul_s	$f12, $22, $f31
	.loc	1 53 14	#@in 55
	sub_s	$19, $4, $11
	.loc	1 60 14	#@in 54
	sub_s	$4, $f5, $f10
	.loc	1 54 14	#@in 55
	sub_s	$f10, $f2, $12
	.loc	1 61 14	#@in 54
	sub_s	$f2, $f8, $f12
	.loc	1 62 14	#@in 54
	mul_s	$f5, $22, $26
	.loc	1 62 28	#@in 54
	mul_s	$f12, $23, $27
	.loc	1 67 12	#@in 56
	mul_s	$f8, $19, $4
	.loc	1 67 26	#@in 56
	mul_s	$f17, $f10, $f2
	.loc	1 55 14	#@in 55
	sub_s	$f18, $2, $10
	.loc	1 62 14	#@in 54
	sub_s	$f5, $f5, $f12
	.loc	1 67 12	#@in 56
	add_s	$2, $f8, $f17
	.loc	1 67 40	#@in 56
	mul_s	$f8, $f18, $f5
	.loc	1 67 12	#@in 56
	add_s	$2, $2, $f8
	and_m	$f8, $2, $f9
	.loc	1 137 15	#@in 12
	c_olt_s	$f8, $f7
	bc1t	.trax_main.93
	.loc	1 53 14	#@in 57
	sub_s	$11, $f24, $11
.trax_main.80:
	FPINV	$2, $2
	.loc	1 54 14	#@in 57
	sub_s	$12, $f25, $12
	.loc	1 67 12	#@in 58
	mul_s	$f8, $11, $4
	.loc	1 67 26	#@in 58
	mul_s	$f2, $12, $f2
	.loc	1 55 14	#@in 57
	sub_s	$4, $f26, $10
	.loc	1 67 12	#@in 58
	add_s	$f2, $f8, $f2
	.loc	1 67 40	#@in 58
	mul_s	$f5, $4, $f5
	.loc	1 67 12	#@in 58
	add_s	$f2, $f2, $f5
	.loc	1 141 9	#@in 12
	mul_s	$10, $f2, $2
	.loc	1 142 13	#@in 12
	c_olt_s	$10, $zero
	bc1t	.trax_main.93
	.loc	1 142 25	#@in 12
	c_olt_s	$f1, $10
.trax_main.82:
	bc1t	.trax_main.93
	nop
.trax_main.84:
	.loc	1 60 14	#@in 59
	mul_s	$f2, $12, $f18
	.loc	1 60 28	#@in 59
	mul_s	$f5, $4, $f10
	.loc	1 61 14	#@in 59
	mul_s	$f8, $4, $19
	.loc	1 61 28	#@in 59
	mul_s	$f12, $11, $f18
	.loc	1 60 14	#@in 59
	sub_s	$4, $f2, $f5
	.loc	1 61 14	#@in 59
	sub_s	$f2, $f8, $f12
	.loc	1 62 14	#@in 59
	mul_s	$11, $11, $f10
	.loc	1 62 28	#@in 59
	mul_s	$12, $12, $19
	.loc	1 67 12	#@in 60
	mul_s	$f5, $22, $4
	.loc	1 67 26	#@in 60
	mul_s	$f8, $23, $f2
	.loc	1 62 14	#@in 59
	sub_s	$11, $11, $12
	.loc	1 67 12	#@in 60
	add_s	$12, $f5, $f8
	.loc	1 67 40	#@in 60
	mul_s	$f5, $fp, $11
	.loc	1 67 12	#@in 60
	add_s	$12, $12, $f5
	.loc	1 145 9	#@in 12
	mul_s	$12, $12, $2
	.loc	1 146 13	#@in 12
	c_olt_s	$12, $zero
	bc1t	.trax_main.93
	.loc	1 146 21	#@in 12
	add_s	$12, $10, $12
.trax_main.86:
	.loc	1 146 29	#@in 12
	c_olt_s	$f1, $12
	bc1t	.trax_main.93
	nop
.trax_main.88:
	.loc	1 67 12	#@in 61
	mul_s	$10, $27, $4
	.loc	1 67 26	#@in 61
	mul_s	$12, $26, $f2
	.loc	1 67 40	#@in 61
	mul_s	$11, $f31, $11
	.loc	1 67 12	#@in 61
	add_s	$10, $10, $12
	add_s	$10, $10, $11
	.loc	1 148 9	#@in 12
	mul_s	$10, $10, $2
	.loc	1 13 15	#@in 12
	c_ole_s	$10, $f6
	bc1t	.trax_main.93
	.loc	1 149 28	#@in 12
	c_ole_s	$21, $10
.trax_main.90:
	bc1t	.trax_main.93
	lw	$4, 12($sp)
.trax_main.92:
	j	.trax_main.100
	move	$f2, $f0
.trax_main.93:
	.loc	1 307 29	#@in 2
	bne	$f29, $f30, .trax_main.78
	addiu	$f29, $f29, 11
.trax_main.96:
	addiu	$f28, $f28, -1
.trax_main.97:
	.loc	1 294 17	#@in 2
	bgtz	$f28, .trax_main.66.d
	sll	$10, $f28, 2
.trax_main.99:
	lw	$4, 12($sp)
	mul_s	$10, $4, $f20
	add_s	$f2, $f0, $10
.trax_main.100:
	.loc	1 360 11	#@in 1
	LOAD	$10, $20, 10
	mul	$10, $10, $7
	lw	$f5, 8($sp)
	.loc	1 361 19	#@in 1
	addu	$10, $f5, $10
	.loc	1 46 12	#@in 62
	LOAD	$11, $10, 4
	.loc	1 47 12	#@in 62
	LOAD	$12, $10, 5
	.loc	1 48 12	#@in 62
	LOAD	$10, $10, 6
	.loc	1 362 16	#@in 1
	mul_s	$f10, $11, $f2
	.loc	1 363 16	#@in 1
	mul_s	$12, $12, $f2
	.loc	1 364 16	#@in 1
	mul_s	$f18, $10, $f2
.trax_main.101:
	.loc	1 85 13	#@in 63
	c_olt_s	$f10, $zero
	bc1f	.trax_main.103
	lw	$10, 4($sp)
.trax_main.102:
	j	.trax_main.104
	move	$26, $f3
.trax_main.103:
	FPMIN	$26, $f1, $f10
	lw	$10, 4($sp)
.trax_main.104:
	mul	$11, $f4, $10
	lw	$f10, 0($sp)
	.loc	1 369 16	#@in 10
	addu	$11, $f10, $11
	.loc	1 85 13	#@in 64
	c_olt_s	$12, $zero
	bc1f	.trax_main.106
	.loc	1 370 5	#@in 10
	STORE	$11, $26, 0
.trax_main.105:
	.loc	1 85 13	#@in 64
	j	.trax_main.107
	move	$12, $f3
.trax_main.106:
	FPMIN	$12, $f1, $12
.trax_main.107:
	.loc	1 371 5	#@in 10
	STORE	$11, $12, 1
	.loc	1 85 13	#@in 11
	c_olt_s	$f18, $zero
	bc1t	.trax_main.110
	move	$12, $f3
.trax_main.109:
	FPMIN	$12, $f1, $f18
.trax_main.110:
	.loc	1 372 5	#@in 10
	STORE	$11, $12, 2
	.loc	1 384 67
	ATOMIC_INC	$f4, $zero
	.loc	1 384 36
	slt	$26, $f4, $6
	beqz	$26, .trax_main.113
	nop
.trax_main.111:
	sw	$f10, 0($sp)
	sw	$10, 4($sp)
	sw	$f5, 8($sp)
	j	.trax_main.3
	sw	$4, 12($sp)
.trax_main.113:
	jr	$ra
	addiu	$sp, $sp, 832
.TRaX_INIT:
