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
	.file	4 "runtime/vec3.h"
	.file	5 "runtime/ray.h"
	.file	6 "runtime/triangle.h"
	.file	7 "runtime/scene.h"
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -808
	.loc	1 14 30
	ATOMIC_INC	$9, $zero
	.loc	2 91 50
	LOAD	$10, $zero, 10
	.loc	3 22 67
	LOAD	$14, $zero, 11
	.loc	2 92 49
	LOAD	$15, $zero, 12
	.loc	2 84 48
	LOAD	$f19, $zero, 1
	.loc	2 85 48
	LOAD	$11, $zero, 4
	.loc	4 60 63
	LOAD	$f12, $10, 12
	LOAD	$f15, $10, 15
	.loc	2 86 53
	LOAD	$f3, $zero, 2
	sw	$f3, 32($sp)
	.loc	4 60 63
	LOAD	$f10, $10, 18
	sw	$f10, 24($sp)
	.loc	2 87 53
	LOAD	$f10, $zero, 5
	sw	$f10, 28($sp)
	.loc	4 60 79
	LOAD	$f6, $10, 13
	sw	$f6, 20($sp)
	LOAD	$f7, $10, 16
	LOAD	$f4, $10, 19
	.loc	4 60 95
	LOAD	$5, $10, 14
	LOAD	$f0, $10, 17
	LOAD	$6, $10, 20
	.loc	2 94 56
	LOAD	$1, $zero, 29
	.loc	2 93 53
	LOAD	$f8, $zero, 28
	sw	$f8, 0($sp)
	.loc	4 60 63
	LOAD	$24, $10, 0
	.loc	4 60 79
	LOAD	$13, $10, 1
	.loc	4 60 95
	LOAD	$10, $10, 2
	.loc	4 60 63
	LOAD	$12, $14, 0
	sw	$12, 4($sp)
	.loc	4 60 79
	LOAD	$18, $14, 1
	sw	$18, 8($sp)
	.loc	4 60 95
	LOAD	$18, $14, 2
	sw	$18, 12($sp)
	.loc	4 60 63
	LOAD	$2, $15, 0
	.loc	4 60 79
	LOAD	$26, $15, 1
	.loc	4 60 95
	LOAD	$15, $15, 2
	.loc	2 90 53
	LOAD	$3, $zero, 9
	.loc	2 88 55
	LOAD	$25, $zero, 7
	.loc	5 8 16
	LOADIMM	$f9, 1
	.loc	1 14 47
	mul	$27, $f19, $11
	LOADIMM	$4, 1065353216
	LOADIMM	$7, 3
	LOADIMM	$f1, 1045220557
	LOADIMM	$f2, 1061997773
	LOADIMM	$f5, 25
	LOADIMM	$f11, 0
	.loc	5 8 16
	LOADIMM	$f16, 1900671690
	.loc	6 18 26
	LOADIMM	$f13, 730643660
	.loc	6 97 15
	LOADIMM	$f14, 2147483647
	.loc	3 35 40
	LOADIMM	$f17, 897988541
	LOADIMM	$f18, 2
	LOADIMM	$16, 1073741824
	LOADIMM	$17, 1056964608
	.loc	5 25 14
	negu	$f6, $f9
	.loc	1 14 47
	slt	$f3, $9, $27
	beqz	$f3, .trax_main.60
	sw	$f6, 16($sp)
.trax_main.3:
	.loc	1 15 46
	div	$zero, $9, $f19
.trax_main.3.d:
	mfhi	$f3
	.loc	5 51 24
	cvt_s_w	$f3, $f3
	.loc	1 15 58
	mflo	$f6
	add_s	$f3, $f3, $17
	.loc	5 52 24
	cvt_s_w	$f6, $f6
	mul_s	$f3, $f3, $16
	add_s	$f8, $f6, $17
	lw	$8, 32($sp)
	.loc	5 51 43
	mul_s	$f6, $f3, $8
	mul_s	$f3, $f8, $16
	sub_s	$12, $f6, $4
	lw	$8, 28($sp)
	.loc	5 52 43
	mul_s	$f3, $f3, $8
	.loc	4 24 78
	mul_s	$f6, $f15, $12
	sub_s	$11, $f3, $4
	.loc	4 24 87
	mul_s	$8, $f7, $12
	.loc	4 21 82
	add_s	$f3, $f12, $f6
	lw	$f10, 24($sp)
	.loc	4 24 78
	mul_s	$f8, $f10, $11
	lw	$f6, 20($sp)
	.loc	4 21 93
	add_s	$8, $f6, $8
	.loc	4 24 87
	mul_s	$f6, $f4, $11
	.loc	4 24 96
	mul_s	$18, $f0, $12
	.loc	4 21 82
	add_s	$12, $f3, $f8
	.loc	4 21 93
	add_s	$14, $8, $f6
	.loc	4 21 104
	add_s	$f3, $5, $18
	.loc	4 24 96
	mul_s	$f8, $6, $11
	.loc	4 26 73
	mul_s	$f6, $12, $12
	.loc	4 26 85
	mul_s	$f10, $14, $14
	.loc	4 21 104
	add_s	$11, $f3, $f8
	.loc	4 26 85
	add_s	$f3, $f6, $f10
	.loc	4 26 97
	mul_s	$f6, $11, $11
	add_s	$f3, $f3, $f6
	FPINVSQRT	$f8, $f3
	.loc	4 24 78
	mul_s	$19, $12, $f8
	.loc	4 24 87
	mul_s	$20, $14, $f8
	.loc	6 54 22
	and_m	$14, $19, $f14
	.loc	6 54 43
	and_m	$f3, $20, $f14
	.loc	6 55 17
	c_olt_s	$f3, $14
	bc1f	.trax_main.5.d
	.loc	4 24 96
	mul_s	$f6, $11, $f8
.trax_main.4:
	mul_s	$f3, $11, $f8
	and_m	$f3, $f3, $f14
	c_olt_s	$f3, $14
	move	$8, $f18
	.loc	6 55 28
	j	.trax_main.6
	movt	$8, $f11, $fcc0
.trax_main.5:
	.loc	4 24 96
	mul_s	$f6, $11, $f8
.trax_main.5.d:
	.loc	6 54 64
	and_m	$f6, $f6, $f14
	c_olt_s	$f6, $f3
	move	$8, $f18
	movt	$8, $f9, $fcc0
.trax_main.6:
	.loc	6 49 64
	bnez	$8, .trax_main.8
	move	$12, $19
.trax_main.7:
	j	.trax_main.9.d
	mul_s	$21, $11, $f8
.trax_main.8:
	mul_s	$12, $11, $f8
	xori	$f3, $8, 1
	movz	$12, $20, $f3
.trax_main.9:
	mul_s	$21, $11, $f8
.trax_main.9.d:
	.loc	6 116 25
	blez	$1, .trax_main.11
	move	$fp, $f11
.trax_main.10:
	lw	$f22, 0($sp)
	move	$f24, $f16
	j	.trax_main.12
	lw	$f25, 16($sp)
.trax_main.11:
	move	$f24, $f16
	j	.trax_main.26
	lw	$f25, 16($sp)
.trax_main.12:
	.loc	4 60 63
	LOAD	$f26, $f22, 0
	.loc	4 60 95
	LOAD	$f3, $f22, 8
	LOAD	$f21, $f22, 2
	.loc	4 60 79
	LOAD	$11, $f22, 7
	LOAD	$f8, $f22, 1
	.loc	4 60 63
	LOAD	$12, $f22, 6
	LOAD	$8, $f22, 3
	.loc	4 22 104
	sub_s	$22, $f3, $f21
	.loc	4 22 93
	sub_s	$23, $11, $f8
	.loc	4 60 79
	LOAD	$11, $f22, 4
	.loc	4 22 82
	sub_s	$f20, $12, $f26
	.loc	4 30 21
	mul_s	$12, $20, $22
	.loc	4 30 33
	mul_s	$18, $21, $23
	.loc	4 30 44
	mul_s	$14, $21, $f20
	.loc	4 30 56
	mul_s	$f28, $19, $22
	.loc	4 60 95
	LOAD	$f3, $f22, 5
	.loc	4 22 82
	sub_s	$f23, $8, $f26
	.loc	4 30 33
	sub_s	$12, $12, $18
	.loc	4 22 93
	sub_s	$f27, $11, $f8
	.loc	4 30 56
	sub_s	$14, $14, $f28
	.loc	4 30 67
	mul_s	$8, $19, $23
	.loc	4 30 79
	mul_s	$f28, $20, $f20
	.loc	4 26 73
	mul_s	$18, $f23, $12
	.loc	4 26 85
	mul_s	$f6, $f27, $14
	.loc	4 22 104
	sub_s	$11, $f3, $f21
	.loc	4 30 79
	sub_s	$8, $8, $f28
	.loc	4 26 85
	add_s	$f3, $18, $f6
	.loc	4 26 97
	mul_s	$f6, $11, $8
	add_s	$f3, $f3, $f6
	.loc	6 97 15
	and_m	$f6, $f3, $f14
	.loc	6 18 26
	c_olt_s	$f6, $f13
	bc1f	.trax_main.14.d
	FPINV	$f29, $f3
.trax_main.13:
	j	.trax_main.23
	move	$8, $f16
.trax_main.14:
	FPINV	$f29, $f3
.trax_main.14.d:
	.loc	4 22 82
	sub_s	$f26, $24, $f26
	.loc	4 22 93
	sub_s	$f28, $13, $f8
	.loc	4 26 73
	mul_s	$f3, $f26, $12
	.loc	4 26 85
	mul_s	$14, $f28, $14
	.loc	4 22 104
	sub_s	$12, $10, $f21
	.loc	4 26 85
	add_s	$14, $f3, $14
	.loc	4 26 97
	mul_s	$8, $12, $8
	add_s	$8, $14, $8
	.loc	6 101 32
	mul_s	$f8, $8, $f29
	.loc	6 102 13
	c_olt_s	$f8, $zero
	bc1f	.trax_main.16
	move	$8, $f16
.trax_main.15:
	j	.trax_main.23.d
	addiu	$fp, $fp, 1
.trax_main.16:
	.loc	6 102 25
	c_olt_s	$4, $f8
	bc1f	.trax_main.18
	move	$8, $f16
.trax_main.17:
	j	.trax_main.23
	nop
.trax_main.18:
	.loc	4 30 21
	mul_s	$8, $f28, $11
	.loc	4 30 33
	mul_s	$14, $12, $f27
	.loc	4 30 44
	mul_s	$12, $12, $f23
	.loc	4 30 56
	mul_s	$11, $f26, $11
	.loc	4 30 33
	sub_s	$8, $8, $14
	.loc	4 30 56
	sub_s	$11, $12, $11
	.loc	4 30 67
	mul_s	$12, $f26, $f27
	.loc	4 30 79
	mul_s	$f3, $f28, $f23
	.loc	4 26 73
	mul_s	$14, $19, $8
	.loc	4 26 85
	mul_s	$f6, $20, $11
	.loc	4 30 79
	sub_s	$f3, $12, $f3
	.loc	4 26 85
	add_s	$12, $14, $f6
	.loc	4 26 97
	mul_s	$14, $21, $f3
	add_s	$12, $12, $14
	.loc	6 105 35
	mul_s	$12, $12, $f29
	.loc	6 106 13
	c_olt_s	$12, $zero
	bc1f	.trax_main.20.d
	.loc	6 106 25
	add_s	$12, $f8, $12
.trax_main.19:
	.loc	6 106 13
	j	.trax_main.23
	move	$8, $f16
.trax_main.20:
	.loc	6 106 25
	add_s	$12, $f8, $12
.trax_main.20.d:
	.loc	6 106 29
	c_olt_s	$4, $12
	bc1f	.trax_main.22.d
	.loc	4 26 73
	mul_s	$8, $f20, $8
.trax_main.21:
	.loc	6 106 29
	j	.trax_main.23
	move	$8, $f16
.trax_main.22:
	.loc	4 26 73
	mul_s	$8, $f20, $8
.trax_main.22.d:
	.loc	4 26 85
	mul_s	$11, $23, $11
	.loc	4 26 97
	mul_s	$12, $22, $f3
	.loc	4 26 85
	add_s	$8, $8, $11
	.loc	4 26 97
	add_s	$8, $8, $12
	.loc	6 108 32
	mul_s	$11, $8, $f29
	c_olt_s	$11, $f24
	move	$8, $f16
	movt	$8, $11, $fcc0
	c_olt_s	$zero, $11
	movf	$8, $f16, $fcc0
.trax_main.23:
	addiu	$fp, $fp, 1
.trax_main.23.d:
	c_olt_s	$8, $f24
	FPMIN	$f24, $8, $f24
	movt	$f25, $f22, $fcc0
	.loc	6 116 25
	slt	$8, $fp, $1
	bnez	$8, .trax_main.12
	addiu	$f22, $f22, 11
.trax_main.26:
	.loc	1 18 22
	bgez	$f25, .trax_main.28
	nop
.trax_main.27:
	lw	$8, 12($sp)
	lw	$11, 8($sp)
	j	.trax_main.57
	lw	$f3, 4($sp)
.trax_main.28:
	.loc	4 60 79
	LOAD	$11, $f25, 4
	LOAD	$8, $f25, 1
	.loc	4 60 95
	LOAD	$12, $f25, 8
	LOAD	$14, $f25, 2
	LOAD	$f3, $f25, 5
	.loc	4 60 79
	LOAD	$18, $f25, 7
	.loc	4 60 63
	LOAD	$22, $f25, 6
	LOAD	$23, $f25, 0
	LOAD	$f20, $f25, 3
	.loc	4 22 93
	sub_s	$f8, $11, $8
	.loc	4 22 104
	sub_s	$11, $12, $14
	sub_s	$fp, $f3, $14
	.loc	4 22 93
	sub_s	$12, $18, $8
	.loc	4 22 82
	sub_s	$14, $22, $23
	sub_s	$f3, $f20, $23
	.loc	4 30 21
	mul_s	$8, $f8, $11
	.loc	4 30 33
	mul_s	$f6, $fp, $12
	.loc	4 30 44
	mul_s	$18, $fp, $14
	.loc	4 30 56
	mul_s	$11, $f3, $11
	.loc	4 30 33
	sub_s	$8, $8, $f6
	.loc	4 30 56
	sub_s	$11, $18, $11
	.loc	4 30 67
	mul_s	$12, $f3, $12
	.loc	4 30 79
	mul_s	$f3, $f8, $14
	.loc	4 26 73
	mul_s	$14, $8, $8
	.loc	4 26 85
	mul_s	$f6, $11, $11
	.loc	4 30 79
	sub_s	$12, $12, $f3
	.loc	4 26 85
	add_s	$14, $14, $f6
	.loc	4 26 97
	mul_s	$f3, $12, $12
	add_s	$14, $14, $f3
	FPINVSQRT	$14, $14
	.loc	4 24 78
	mul_s	$fp, $8, $14
	.loc	4 24 87
	mul_s	$f20, $11, $14
	.loc	4 26 73
	mul_s	$8, $fp, $19
	.loc	4 26 85
	mul_s	$11, $f20, $20
	.loc	4 24 96
	mul_s	$f26, $12, $14
	.loc	4 26 85
	add_s	$8, $8, $11
	.loc	4 26 97
	mul_s	$11, $f26, $21
	add_s	$8, $8, $11
	.loc	3 25 98
	c_olt_s	$zero, $8
	bc1f	.trax_main.31.d
	.loc	4 36 27
	mul_s	$8, $19, $f24
.trax_main.30:
	.loc	4 25 62
	neg_s	$fp, $fp
	.loc	4 25 68
	neg_s	$f20, $f20
	.loc	4 25 74
	neg_s	$f26, $f26
.trax_main.31:
	.loc	4 36 27
	mul_s	$8, $19, $f24
.trax_main.31.d:
	.loc	4 36 42
	mul_s	$11, $20, $f24
	.loc	4 36 27
	add_s	$f21, $24, $8
	.loc	4 36 42
	add_s	$f22, $13, $11
	.loc	4 36 57
	mul_s	$12, $21, $f24
	.loc	4 22 82
	sub_s	$8, $2, $f21
	.loc	4 22 93
	sub_s	$11, $26, $f22
	.loc	4 36 57
	add_s	$f23, $10, $12
	.loc	4 26 73
	mul_s	$14, $8, $8
	.loc	4 26 85
	mul_s	$f3, $11, $11
	.loc	4 22 104
	sub_s	$12, $15, $f23
	.loc	4 26 85
	add_s	$14, $14, $f3
	.loc	4 26 97
	mul_s	$f3, $12, $12
	add_s	$f3, $14, $f3
	FPINVSQRT	$14, $f3
	.loc	4 24 78
	mul_s	$20, $8, $14
	.loc	4 24 87
	mul_s	$21, $11, $14
	.loc	4 26 73
	mul_s	$8, $fp, $20
	.loc	4 26 85
	mul_s	$11, $f20, $21
	.loc	4 24 96
	mul_s	$23, $12, $14
	.loc	4 26 85
	add_s	$8, $8, $11
	.loc	4 26 97
	mul_s	$11, $f26, $23
	add_s	$22, $8, $11
	.loc	7 60 16
	c_ole_s	$22, $zero
	bc1f	.trax_main.33
	.loc	4 51 71
	FPSQRT	$19, $f3
.trax_main.32:
	.loc	7 60 16
	j	.trax_main.56
	move	$22, $f11
.trax_main.33:
	.loc	6 54 22
	and_m	$8, $20, $f14
	.loc	6 54 43
	and_m	$11, $21, $f14
	.loc	6 55 17
	c_olt_s	$11, $8
	bc1f	.trax_main.35
	nop
.trax_main.34:
	and_m	$11, $23, $f14
	c_olt_s	$11, $8
	move	$8, $f18
	.loc	6 55 28
	j	.trax_main.36
	movt	$8, $f11, $fcc0
.trax_main.35:
	.loc	6 54 64
	and_m	$8, $23, $f14
	c_olt_s	$8, $11
	move	$8, $f18
	movt	$8, $f9, $fcc0
.trax_main.36:
	.loc	3 34 29
	and_m	$8, $f21, $f14
	.loc	3 34 41
	and_m	$11, $f22, $f14
	FPMAX	$8, $8, $11
	.loc	3 34 54
	and_m	$11, $f23, $f14
	FPMAX	$8, $8, $11
	.loc	3 35 30
	mul_s	$8, $8, $f17
	.loc	3 35 40
	add_s	$12, $8, $f17
	.loc	4 36 27
	mul_s	$8, $fp, $12
	.loc	4 36 42
	mul_s	$11, $f20, $12
	.loc	4 36 57
	mul_s	$12, $f26, $12
	.loc	4 36 27
	add_s	$fp, $f21, $8
	.loc	4 36 42
	add_s	$f20, $f22, $11
	.loc	7 45 25
	blez	$1, .trax_main.38
	.loc	4 36 57
	add_s	$f21, $f23, $12
.trax_main.37:
	move	$f26, $f11
	.loc	7 45 25
	j	.trax_main.39
	lw	$f27, 0($sp)
.trax_main.38:
	j	.trax_main.55
	move	$f3, $f11
.trax_main.39:
	.loc	4 60 63
	LOAD	$f31, $f27, 0
	.loc	4 60 95
	LOAD	$12, $f27, 8
	LOAD	$f28, $f27, 2
	.loc	4 60 79
	LOAD	$14, $f27, 7
	LOAD	$11, $f27, 1
	.loc	4 60 63
	LOAD	$f3, $f27, 6
	LOAD	$8, $f27, 3
	.loc	4 22 104
	sub_s	$f24, $12, $f28
	.loc	4 22 93
	sub_s	$f29, $14, $11
	.loc	4 60 79
	LOAD	$12, $f27, 4
	.loc	4 22 82
	sub_s	$f22, $f3, $f31
	.loc	4 30 21
	mul_s	$14, $21, $f24
	.loc	4 30 33
	mul_s	$f8, $23, $f29
	.loc	4 30 44
	mul_s	$f23, $23, $f22
	.loc	4 30 56
	mul_s	$18, $20, $f24
	.loc	4 60 95
	LOAD	$f3, $f27, 5
	.loc	4 22 82
	sub_s	$f30, $8, $f31
	.loc	4 30 33
	sub_s	$14, $14, $f8
	.loc	4 22 93
	sub_s	$f8, $12, $11
	.loc	4 30 56
	sub_s	$8, $f23, $18
	.loc	4 30 67
	mul_s	$18, $20, $f29
	.loc	4 30 79
	mul_s	$f6, $21, $f22
	.loc	4 26 73
	mul_s	$f23, $f30, $14
	.loc	4 26 85
	mul_s	$f10, $f8, $8
	.loc	4 22 104
	sub_s	$12, $f3, $f28
	.loc	4 30 79
	sub_s	$f3, $18, $f6
	.loc	4 26 85
	add_s	$f6, $f23, $f10
	.loc	4 26 97
	mul_s	$f10, $12, $f3
	add_s	$f6, $f6, $f10
	.loc	6 97 15
	and_m	$f10, $f6, $f14
	.loc	6 18 26
	c_olt_s	$f10, $f13
	bc1f	.trax_main.41.d
	FPINV	$f23, $f6
.trax_main.40:
	j	.trax_main.50
	move	$11, $f16
.trax_main.41:
	FPINV	$f23, $f6
.trax_main.41.d:
	.loc	4 22 82
	sub_s	$f31, $fp, $f31
	.loc	4 22 93
	sub_s	$18, $f20, $11
	.loc	4 26 73
	mul_s	$11, $f31, $14
	.loc	4 26 85
	mul_s	$14, $18, $8
	.loc	4 22 104
	sub_s	$8, $f21, $f28
	.loc	4 26 85
	add_s	$11, $11, $14
	.loc	4 26 97
	mul_s	$14, $8, $f3
	add_s	$11, $11, $14
	.loc	6 101 32
	mul_s	$11, $11, $f23
	.loc	6 102 13
	c_olt_s	$11, $zero
	bc1f	.trax_main.43.d
	.loc	6 102 25
	c_olt_s	$4, $11
.trax_main.42:
	.loc	6 102 13
	j	.trax_main.50
	move	$11, $f16
.trax_main.43:
	.loc	6 102 25
	c_olt_s	$4, $11
.trax_main.43.d:
	bc1f	.trax_main.45.d
	.loc	4 30 21
	mul_s	$14, $18, $12
.trax_main.44:
	.loc	6 102 25
	j	.trax_main.50
	move	$11, $f16
.trax_main.45:
	.loc	4 30 21
	mul_s	$14, $18, $12
.trax_main.45.d:
	.loc	4 30 33
	mul_s	$f3, $8, $f8
	.loc	4 30 44
	mul_s	$f6, $8, $f30
	.loc	4 30 56
	mul_s	$12, $f31, $12
	.loc	4 30 33
	sub_s	$8, $14, $f3
	.loc	4 30 56
	sub_s	$12, $f6, $12
	.loc	4 30 67
	mul_s	$14, $f31, $f8
	.loc	4 30 79
	mul_s	$f6, $18, $f30
	.loc	4 26 73
	mul_s	$f3, $20, $8
	.loc	4 26 85
	mul_s	$f8, $21, $12
	.loc	4 30 79
	sub_s	$14, $14, $f6
	.loc	4 26 85
	add_s	$f3, $f3, $f8
	.loc	4 26 97
	mul_s	$f6, $23, $14
	add_s	$f3, $f3, $f6
	.loc	6 105 35
	mul_s	$f3, $f3, $f23
	.loc	6 106 13
	c_olt_s	$f3, $zero
	bc1f	.trax_main.47.d
	.loc	6 106 25
	add_s	$11, $11, $f3
.trax_main.46:
	.loc	6 106 13
	j	.trax_main.50
	move	$11, $f16
.trax_main.47:
	.loc	6 106 25
	add_s	$11, $11, $f3
.trax_main.47.d:
	.loc	6 106 29
	c_olt_s	$4, $11
	bc1f	.trax_main.49
	move	$11, $f16
.trax_main.48:
	j	.trax_main.50.d
	.loc	5 8 16
	c_olt_s	$11, $f16
.trax_main.49:
	.loc	4 26 73
	mul_s	$8, $f22, $8
	.loc	4 26 85
	mul_s	$11, $f29, $12
	.loc	4 26 97
	mul_s	$12, $f24, $14
	.loc	4 26 85
	add_s	$8, $8, $11
	.loc	4 26 97
	add_s	$8, $8, $12
	.loc	6 108 32
	mul_s	$8, $8, $f23
	c_olt_s	$8, $19
	move	$11, $f16
	movt	$11, $8, $fcc0
	c_olt_s	$zero, $8
	movf	$11, $f16, $fcc0
.trax_main.50:
	.loc	5 8 16
	c_olt_s	$11, $f16
.trax_main.50.d:
	bc1f	.trax_main.52
	move	$f3, $f9
.trax_main.51:
	j	.trax_main.55
	nop
.trax_main.52:
	addiu	$f26, $f26, 1
	.loc	7 45 25
	slt	$8, $f26, $1
	bnez	$8, .trax_main.39
	addiu	$f27, $f27, 11
.trax_main.54:
	move	$f3, $f11
.trax_main.55:
	movn	$22, $f11, $f3
.trax_main.56:
	.loc	6 33 54
	LOAD	$11, $f25, 10
	mul_s	$8, $f2, $22
	mul	$11, $11, $f5
	.loc	3 18 90
	addu	$14, $3, $11
	.loc	4 60 63
	LOAD	$11, $14, 4
	.loc	4 60 79
	LOAD	$12, $14, 5
	.loc	4 60 95
	LOAD	$14, $14, 6
	add_s	$8, $f1, $8
	.loc	4 24 78
	mul_s	$f3, $11, $8
	.loc	4 24 87
	mul_s	$11, $12, $8
	.loc	4 24 96
	mul_s	$8, $14, $8
.trax_main.57:
	FPMIN	$12, $f3, $4
	mul	$9, $9, $7
	FPMAX	$12, $12, $zero
	.loc	4 65 22
	addu	$9, $25, $9
	FPMIN	$11, $11, $4
	.loc	4 66 20
	STORE	$9, $12, 0
	FPMAX	$11, $11, $zero
	FPMIN	$8, $8, $4
	.loc	4 67 20
	STORE	$9, $11, 1
	FPMAX	$8, $8, $zero
	.loc	4 68 20
	STORE	$9, $8, 2
	.loc	1 14 69
	ATOMIC_INC	$9, $zero
	.loc	1 14 47
	slt	$8, $9, $27
	bnez	$8, .trax_main.3.d
	.loc	1 15 46
	div	$zero, $9, $f19
.trax_main.60:
	.loc	1 14 47
	jr	$ra
	addiu	$sp, $sp, 808
.TRaX_INIT:
