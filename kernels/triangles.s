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
	ATOMIC_INC	$13, $zero
	.loc	2 91 50
	LOAD	$24, $zero, 10
	.loc	3 22 67
	LOAD	$27, $zero, 11
	.loc	2 92 49
	LOAD	$26, $zero, 12
	.loc	2 84 48
	LOAD	$8, $zero, 1
	.loc	2 85 48
	LOAD	$25, $zero, 4
	.loc	4 60 63
	LOAD	$10, $24, 12
	sw	$10, 28($sp)
	LOAD	$11, $24, 15
	sw	$11, 32($sp)
	.loc	2 86 53
	LOAD	$11, $zero, 2
	.loc	4 60 63
	LOAD	$f17, $24, 18
	.loc	2 87 53
	LOAD	$12, $zero, 5
	.loc	4 60 79
	LOAD	$f14, $24, 13
	LOAD	$f18, $24, 16
	LOAD	$f15, $24, 19
	.loc	4 60 95
	LOAD	$f9, $24, 14
	sw	$f9, 24($sp)
	LOAD	$f11, $24, 17
	LOAD	$f8, $24, 20
	sw	$f8, 20($sp)
	.loc	2 94 56
	LOAD	$1, $zero, 29
	.loc	2 93 53
	LOAD	$18, $zero, 28
	sw	$18, 0($sp)
	.loc	4 60 63
	LOAD	$14, $24, 0
	.loc	4 60 79
	LOAD	$15, $24, 1
	.loc	4 60 95
	LOAD	$24, $24, 2
	.loc	4 60 63
	LOAD	$9, $27, 0
	sw	$9, 4($sp)
	.loc	4 60 79
	LOAD	$9, $27, 1
	sw	$9, 8($sp)
	.loc	4 60 95
	LOAD	$f5, $27, 2
	sw	$f5, 12($sp)
	.loc	4 60 63
	LOAD	$2, $26, 0
	.loc	4 60 79
	LOAD	$3, $26, 1
	.loc	4 60 95
	LOAD	$4, $26, 2
	.loc	2 90 53
	LOAD	$5, $zero, 9
	.loc	2 88 55
	LOAD	$6, $zero, 7
	.loc	5 8 16
	LOADIMM	$f7, 1
	.loc	1 14 47
	mul	$7, $8, $25
	LOADIMM	$f0, 1065353216
	LOADIMM	$f1, 3
	LOADIMM	$f2, 1045220557
	LOADIMM	$f3, 1061997773
	LOADIMM	$f6, 25
	LOADIMM	$f10, 0
	.loc	5 8 16
	LOADIMM	$f19, 1900671690
	.loc	6 18 26
	LOADIMM	$f12, 730643660
	.loc	6 97 15
	LOADIMM	$f13, 2147483647
	.loc	3 35 40
	LOADIMM	$f4, 897988541
	LOADIMM	$f16, 2
	LOADIMM	$16, 1073741824
	LOADIMM	$17, 1056964608
	.loc	5 25 14
	negu	$f8, $f7
	.loc	1 14 47
	slt	$9, $13, $7
	beqz	$9, .trax_main.70
	sw	$f8, 16($sp)
.trax_main.3:
	.loc	1 15 46
	div	$zero, $13, $8
.trax_main.3.d:
	mfhi	$9
	.loc	5 51 24
	cvt_s_w	$9, $9
	.loc	1 15 58
	mflo	$f8
	add_s	$9, $9, $17
	.loc	5 52 24
	cvt_s_w	$f8, $f8
	mul_s	$9, $9, $16
	add_s	$f8, $f8, $17
	.loc	5 51 43
	mul_s	$9, $9, $11
	mul_s	$f8, $f8, $16
	sub_s	$f5, $9, $f0
	.loc	5 52 43
	mul_s	$f8, $f8, $12
	lw	$10, 32($sp)
	.loc	4 24 78
	mul_s	$9, $10, $f5
	sub_s	$10, $f8, $f0
	.loc	4 24 87
	mul_s	$f8, $f18, $f5
	lw	$25, 28($sp)
	.loc	4 21 82
	add_s	$9, $25, $9
	.loc	4 24 78
	mul_s	$25, $f17, $10
	.loc	4 21 93
	add_s	$26, $f14, $f8
	.loc	4 24 87
	mul_s	$f8, $f15, $10
	.loc	4 24 96
	mul_s	$27, $f11, $f5
	.loc	4 21 82
	add_s	$f5, $9, $25
	.loc	4 21 93
	add_s	$9, $26, $f8
	lw	$f9, 24($sp)
	.loc	4 21 104
	add_s	$25, $f9, $27
	lw	$f9, 20($sp)
	.loc	4 24 96
	mul_s	$f8, $f9, $10
	.loc	4 26 73
	mul_s	$10, $f5, $f5
	.loc	4 26 85
	mul_s	$26, $9, $9
	.loc	4 21 104
	add_s	$f25, $25, $f8
	.loc	4 26 85
	add_s	$f8, $10, $26
	.loc	4 26 97
	mul_s	$f9, $f25, $f25
	add_s	$f8, $f8, $f9
	FPINVSQRT	$f30, $f8
	.loc	4 24 78
	mul_s	$20, $f5, $f30
	.loc	4 24 87
	mul_s	$21, $9, $f30
	.loc	6 54 22
	and_m	$f5, $20, $f13
	.loc	6 54 43
	and_m	$9, $21, $f13
	.loc	6 55 17
	c_olt_s	$9, $f5
	bc1f	.trax_main.5
	mul_s	$f8, $f25, $f30
.trax_main.4:
	and_m	$f8, $f8, $f13
	c_olt_s	$f8, $f5
	move	$9, $f16
	.loc	6 55 28
	j	.trax_main.6
	movt	$9, $f10, $fcc0
.trax_main.5:
	.loc	4 24 96
	mul_s	$10, $f25, $f30
	.loc	6 54 64
	and_m	$10, $10, $f13
	c_olt_s	$10, $9
	move	$9, $f16
	movt	$9, $f7, $fcc0
.trax_main.6:
	.loc	6 49 64
	beqz	$9, .trax_main.9
	move	$25, $20
.trax_main.8:
	mul_s	$25, $f25, $f30
	xori	$10, $9, 1
	movz	$25, $21, $10
.trax_main.9:
	addiu	$f5, $9, 1
	xori	$9, $9, 2
	movz	$f5, $f10, $9
	addiu	$9, $f5, 1
	xori	$10, $f5, 2
	movz	$9, $f10, $10
	c_olt_s	$25, $zero
	move	$26, $f5
	movt	$26, $9, $fcc0
	beqz	$26, .trax_main.12
	move	$10, $20
.trax_main.11:
	mul_s	$10, $f25, $f30
	xori	$26, $26, 1
	movz	$10, $21, $26
.trax_main.12:
	c_olt_s	$25, $zero
	movt	$9, $f5, $fcc0
	beqz	$9, .trax_main.15
	move	$10, $20
.trax_main.14:
	mul_s	$10, $f25, $f30
	xori	$9, $9, 1
	movz	$10, $21, $9
.trax_main.15:
	.loc	6 116 25
	blez	$1, .trax_main.17
	mul_s	$22, $f25, $f30
.trax_main.16:
	lw	$19, 16($sp)
	move	$23, $f19
	lw	$fp, 0($sp)
	j	.trax_main.18
	move	$f20, $f10
.trax_main.17:
	lw	$19, 16($sp)
	j	.trax_main.32
	move	$23, $f19
.trax_main.18:
	.loc	4 60 63
	LOAD	$f25, $fp, 0
	.loc	4 60 95
	LOAD	$10, $fp, 8
	LOAD	$f23, $fp, 2
	.loc	4 60 79
	LOAD	$26, $fp, 7
	LOAD	$25, $fp, 1
	.loc	4 60 63
	LOAD	$27, $fp, 6
	LOAD	$9, $fp, 3
	.loc	4 22 104
	sub_s	$f26, $10, $f23
	.loc	4 22 93
	sub_s	$f31, $26, $25
	.loc	4 60 79
	LOAD	$10, $fp, 4
	.loc	4 22 82
	sub_s	$f21, $27, $f25
	.loc	4 30 21
	mul_s	$27, $21, $f26
	.loc	4 30 33
	mul_s	$f22, $22, $f31
	.loc	4 30 44
	mul_s	$f5, $22, $f21
	.loc	4 30 56
	mul_s	$f28, $20, $f26
	.loc	4 60 95
	LOAD	$26, $fp, 5
	.loc	4 22 82
	sub_s	$f24, $9, $f25
	.loc	4 30 33
	sub_s	$27, $27, $f22
	.loc	4 22 93
	sub_s	$f27, $10, $25
	.loc	4 30 56
	sub_s	$f5, $f5, $f28
	.loc	4 30 67
	mul_s	$9, $20, $f31
	.loc	4 30 79
	mul_s	$f22, $21, $f21
	.loc	4 26 73
	mul_s	$10, $f24, $27
	.loc	4 26 85
	mul_s	$f8, $f27, $f5
	.loc	4 22 104
	sub_s	$26, $26, $f23
	.loc	4 30 79
	sub_s	$9, $9, $f22
	.loc	4 26 85
	add_s	$10, $10, $f8
	.loc	4 26 97
	mul_s	$f8, $26, $9
	add_s	$10, $10, $f8
	.loc	6 97 15
	and_m	$f8, $10, $f13
	.loc	6 18 26
	c_olt_s	$f8, $f12
	bc1f	.trax_main.20.d
	FPINV	$f22, $10
.trax_main.19:
	j	.trax_main.29
	move	$f5, $f19
.trax_main.20:
	FPINV	$f22, $10
.trax_main.20.d:
	.loc	4 22 82
	sub_s	$f25, $14, $f25
	.loc	4 22 93
	sub_s	$f28, $15, $25
	.loc	4 26 73
	mul_s	$25, $f25, $27
	.loc	4 26 85
	mul_s	$27, $f28, $f5
	.loc	4 22 104
	sub_s	$10, $24, $f23
	.loc	4 26 85
	add_s	$25, $25, $27
	.loc	4 26 97
	mul_s	$9, $10, $9
	add_s	$9, $25, $9
	.loc	6 101 32
	mul_s	$25, $9, $f22
	.loc	6 102 13
	c_olt_s	$25, $zero
	bc1t	.trax_main.29
	move	$f5, $f19
.trax_main.22:
	.loc	6 102 25
	c_olt_s	$f0, $25
	bc1t	.trax_main.29
	move	$f5, $f19
.trax_main.24:
	.loc	4 30 21
	mul_s	$9, $f28, $26
	.loc	4 30 33
	mul_s	$27, $10, $f27
	.loc	4 30 44
	mul_s	$10, $10, $f24
	.loc	4 30 56
	mul_s	$26, $f25, $26
	.loc	4 30 33
	sub_s	$9, $9, $27
	.loc	4 30 56
	sub_s	$26, $10, $26
	.loc	4 30 67
	mul_s	$10, $f25, $f27
	.loc	4 30 79
	mul_s	$f5, $f28, $f24
	.loc	4 26 73
	mul_s	$27, $20, $9
	.loc	4 26 85
	mul_s	$f8, $21, $26
	.loc	4 30 79
	sub_s	$10, $10, $f5
	.loc	4 26 85
	add_s	$27, $27, $f8
	.loc	4 26 97
	mul_s	$f5, $22, $10
	add_s	$27, $27, $f5
	.loc	6 105 35
	mul_s	$27, $27, $f22
	.loc	6 106 13
	c_olt_s	$27, $zero
	bc1t	.trax_main.29
	move	$f5, $f19
.trax_main.26:
	.loc	6 106 25
	add_s	$25, $25, $27
	.loc	6 106 29
	c_olt_s	$f0, $25
	bc1t	.trax_main.29
	move	$f5, $f19
.trax_main.28:
	.loc	4 26 73
	mul_s	$9, $f21, $9
	.loc	4 26 85
	mul_s	$25, $f31, $26
	.loc	4 26 97
	mul_s	$10, $f26, $10
	.loc	4 26 85
	add_s	$9, $9, $25
	.loc	4 26 97
	add_s	$9, $9, $10
	.loc	6 108 32
	mul_s	$9, $9, $f22
	c_olt_s	$9, $23
	move	$f5, $f19
	movt	$f5, $9, $fcc0
	c_olt_s	$zero, $9
	movf	$f5, $f19, $fcc0
.trax_main.29:
	c_olt_s	$f5, $23
	addiu	$f20, $f20, 1
	FPMIN	$23, $f5, $23
	movt	$19, $fp, $fcc0
	.loc	6 116 25
	bne	$f20, $1, .trax_main.18
	addiu	$fp, $fp, 11
.trax_main.32:
	.loc	1 18 22
	bgez	$19, .trax_main.34
	nop
.trax_main.33:
	lw	$9, 12($sp)
	lw	$10, 4($sp)
	j	.trax_main.67
	lw	$25, 8($sp)
.trax_main.34:
	.loc	4 60 79
	LOAD	$9, $19, 4
	LOAD	$10, $19, 1
	.loc	4 60 95
	LOAD	$25, $19, 8
	LOAD	$26, $19, 2
	LOAD	$27, $19, 5
	.loc	4 60 79
	LOAD	$f5, $19, 7
	.loc	4 60 63
	LOAD	$f26, $19, 6
	LOAD	$f25, $19, 0
	LOAD	$f27, $19, 3
	.loc	4 22 93
	sub_s	$9, $9, $10
	.loc	4 22 104
	sub_s	$25, $25, $26
	sub_s	$f30, $27, $26
	.loc	4 22 93
	sub_s	$26, $f5, $10
	.loc	4 22 82
	sub_s	$27, $f26, $f25
	sub_s	$f5, $f27, $f25
	.loc	4 30 21
	mul_s	$10, $9, $25
	.loc	4 30 33
	mul_s	$f8, $f30, $26
	.loc	4 30 44
	mul_s	$f31, $f30, $27
	.loc	4 30 56
	mul_s	$25, $f5, $25
	.loc	4 30 33
	sub_s	$10, $10, $f8
	.loc	4 30 56
	sub_s	$25, $f31, $25
	.loc	4 30 67
	mul_s	$26, $f5, $26
	.loc	4 30 79
	mul_s	$9, $9, $27
	.loc	4 26 73
	mul_s	$27, $10, $10
	.loc	4 26 85
	mul_s	$f5, $25, $25
	.loc	4 30 79
	sub_s	$9, $26, $9
	.loc	4 26 85
	add_s	$26, $27, $f5
	.loc	4 26 97
	mul_s	$27, $9, $9
	add_s	$26, $26, $27
	FPINVSQRT	$26, $26
	.loc	4 24 78
	mul_s	$f20, $10, $26
	.loc	4 24 87
	mul_s	$fp, $25, $26
	.loc	4 26 73
	mul_s	$10, $f20, $20
	.loc	4 26 85
	mul_s	$25, $fp, $21
	.loc	4 24 96
	mul_s	$f21, $9, $26
	.loc	4 26 85
	add_s	$9, $10, $25
	.loc	4 26 97
	mul_s	$10, $f21, $22
	add_s	$9, $9, $10
	.loc	3 25 98
	c_olt_s	$zero, $9
	bc1f	.trax_main.37.d
	.loc	4 36 27
	mul_s	$9, $20, $23
.trax_main.36:
	.loc	4 25 62
	neg_s	$f20, $f20
	.loc	4 25 68
	neg_s	$fp, $fp
	.loc	4 25 74
	neg_s	$f21, $f21
.trax_main.37:
	.loc	4 36 27
	mul_s	$9, $20, $23
.trax_main.37.d:
	.loc	4 36 42
	mul_s	$10, $21, $23
	.loc	4 36 27
	add_s	$21, $14, $9
	.loc	4 36 42
	add_s	$f24, $15, $10
	.loc	4 36 57
	mul_s	$25, $22, $23
	.loc	4 22 82
	sub_s	$9, $2, $21
	.loc	4 22 93
	sub_s	$10, $3, $f24
	.loc	4 36 57
	add_s	$f25, $24, $25
	.loc	4 26 73
	mul_s	$26, $9, $9
	.loc	4 26 85
	mul_s	$27, $10, $10
	.loc	4 22 104
	sub_s	$25, $4, $f25
	.loc	4 26 85
	add_s	$26, $26, $27
	.loc	4 26 97
	mul_s	$27, $25, $25
	add_s	$27, $26, $27
	FPINVSQRT	$26, $27
	.loc	4 24 78
	mul_s	$f27, $9, $26
	.loc	4 24 87
	mul_s	$f23, $10, $26
	.loc	4 26 73
	mul_s	$9, $f20, $f27
	.loc	4 26 85
	mul_s	$10, $fp, $f23
	.loc	4 24 96
	mul_s	$22, $25, $26
	.loc	4 26 85
	add_s	$9, $9, $10
	.loc	4 26 97
	mul_s	$10, $f21, $22
	add_s	$f22, $9, $10
	.loc	7 60 16
	c_ole_s	$f22, $zero
	bc1f	.trax_main.39
	.loc	4 51 71
	FPSQRT	$20, $27
.trax_main.38:
	.loc	7 60 16
	j	.trax_main.66
	move	$f22, $f10
.trax_main.39:
	.loc	6 54 22
	and_m	$9, $f27, $f13
	.loc	6 54 43
	and_m	$10, $f23, $f13
	.loc	6 55 17
	c_olt_s	$10, $9
	bc1f	.trax_main.41.d
	.loc	6 54 64
	and_m	$25, $22, $f13
.trax_main.40:
	and_m	$10, $22, $f13
	c_olt_s	$10, $9
	move	$9, $f16
	.loc	6 55 28
	j	.trax_main.42
	movt	$9, $f10, $fcc0
.trax_main.41:
	.loc	6 54 64
	and_m	$25, $22, $f13
.trax_main.41.d:
	c_olt_s	$25, $10
	move	$9, $f16
	movt	$9, $f7, $fcc0
.trax_main.42:
	.loc	3 34 29
	and_m	$9, $21, $f13
	.loc	3 34 41
	and_m	$10, $f24, $f13
	FPMAX	$9, $9, $10
	.loc	3 34 54
	and_m	$10, $f25, $f13
	FPMAX	$9, $9, $10
	.loc	3 35 30
	mul_s	$9, $9, $f4
	.loc	3 35 40
	add_s	$25, $9, $f4
	.loc	4 36 27
	mul_s	$9, $f20, $25
	.loc	4 36 42
	mul_s	$10, $fp, $25
	.loc	4 36 57
	mul_s	$25, $f21, $25
	.loc	4 36 27
	add_s	$21, $21, $9
	.loc	4 36 42
	add_s	$23, $f24, $10
	.loc	7 45 25
	blez	$1, .trax_main.44
	.loc	4 36 57
	add_s	$fp, $f25, $25
.trax_main.43:
	lw	$f20, 0($sp)
	.loc	7 45 25
	j	.trax_main.45
	move	$f21, $f10
.trax_main.44:
	j	.trax_main.65
	move	$9, $f10
.trax_main.45:
	.loc	4 60 63
	LOAD	$f31, $f20, 0
	.loc	4 60 95
	LOAD	$10, $f20, 8
	LOAD	$f29, $f20, 2
	.loc	4 60 79
	LOAD	$27, $f20, 7
	LOAD	$26, $f20, 1
	.loc	4 60 63
	LOAD	$9, $f20, 6
	LOAD	$25, $f20, 3
	.loc	4 22 104
	sub_s	$f24, $10, $f29
	.loc	4 22 93
	sub_s	$f25, $27, $26
	.loc	4 60 79
	LOAD	$27, $f20, 4
	.loc	4 22 82
	sub_s	$f26, $9, $f31
	.loc	4 30 21
	mul_s	$f5, $f23, $f24
	.loc	4 30 33
	mul_s	$18, $22, $f25
	.loc	4 30 44
	mul_s	$9, $22, $f26
	.loc	4 30 56
	mul_s	$f28, $f27, $f24
	.loc	4 60 95
	LOAD	$10, $f20, 5
	.loc	4 22 82
	sub_s	$f30, $25, $f31
	.loc	4 30 33
	sub_s	$f5, $f5, $18
	.loc	4 22 93
	sub_s	$25, $27, $26
	.loc	4 30 56
	sub_s	$9, $9, $f28
	.loc	4 30 67
	mul_s	$18, $f27, $f25
	.loc	4 30 79
	mul_s	$f8, $f23, $f26
	.loc	4 26 73
	mul_s	$f28, $f30, $f5
	.loc	4 26 85
	mul_s	$f9, $25, $9
	.loc	4 22 104
	sub_s	$27, $10, $f29
	.loc	4 30 79
	sub_s	$10, $18, $f8
	.loc	4 26 85
	add_s	$f8, $f28, $f9
	.loc	4 26 97
	mul_s	$f9, $27, $10
	add_s	$f8, $f8, $f9
	.loc	6 97 15
	and_m	$f9, $f8, $f13
	.loc	6 18 26
	c_olt_s	$f9, $f12
	bc1t	.trax_main.62
	FPINV	$f28, $f8
.trax_main.47:
	.loc	4 22 82
	sub_s	$f31, $21, $f31
	.loc	4 22 93
	sub_s	$18, $23, $26
	.loc	4 26 73
	mul_s	$f8, $f31, $f5
	.loc	4 26 85
	mul_s	$f9, $18, $9
	.loc	4 22 104
	sub_s	$f5, $fp, $f29
	.loc	4 26 85
	add_s	$26, $f8, $f9
	.loc	4 26 97
	mul_s	$f8, $f5, $10
	add_s	$26, $26, $f8
	.loc	6 101 32
	mul_s	$26, $26, $f28
	.loc	6 102 13
	c_olt_s	$26, $zero
	bc1t	.trax_main.62
	.loc	6 102 25
	c_olt_s	$f0, $26
.trax_main.49:
	bc1t	.trax_main.62
	.loc	4 30 21
	mul_s	$f8, $18, $27
.trax_main.51:
	.loc	4 30 33
	mul_s	$f9, $f5, $25
	.loc	4 30 44
	mul_s	$f5, $f5, $f30
	.loc	4 30 56
	mul_s	$10, $f31, $27
	.loc	4 30 33
	sub_s	$9, $f8, $f9
	.loc	4 30 56
	sub_s	$27, $f5, $10
	.loc	4 30 67
	mul_s	$25, $f31, $25
	.loc	4 30 79
	mul_s	$f8, $18, $f30
	.loc	4 26 73
	mul_s	$f5, $f27, $9
	.loc	4 26 85
	mul_s	$f9, $f23, $27
	.loc	4 30 79
	sub_s	$10, $25, $f8
	.loc	4 26 85
	add_s	$25, $f5, $f9
	.loc	4 26 97
	mul_s	$f5, $22, $10
	add_s	$25, $25, $f5
	.loc	6 105 35
	mul_s	$25, $25, $f28
	.loc	6 106 13
	c_olt_s	$25, $zero
	bc1t	.trax_main.62
	.loc	6 106 25
	add_s	$25, $26, $25
.trax_main.53:
	.loc	6 106 29
	c_olt_s	$f0, $25
	bc1t	.trax_main.62
	.loc	4 26 73
	mul_s	$25, $f26, $9
.trax_main.55:
	.loc	4 26 85
	mul_s	$26, $f25, $27
	.loc	4 26 97
	mul_s	$27, $f24, $10
	.loc	4 26 85
	add_s	$25, $25, $26
	.loc	4 26 97
	add_s	$25, $25, $27
	.loc	6 108 32
	mul_s	$10, $25, $f28
	.loc	6 109 17
	c_olt_s	$zero, $10
	bc1f	.trax_main.62
	.loc	6 109 28
	c_olt_s	$10, $20
.trax_main.57:
	bc1f	.trax_main.62
	.loc	5 8 16
	c_olt_s	$10, $f19
.trax_main.59:
	bc1t	.trax_main.65
	move	$9, $f7
.trax_main.62:
	addiu	$f21, $f21, 1
	.loc	7 45 25
	bne	$f21, $1, .trax_main.45
	addiu	$f20, $f20, 11
.trax_main.64:
	move	$9, $f10
.trax_main.65:
	movn	$f22, $f10, $9
.trax_main.66:
	.loc	6 33 54
	LOAD	$26, $19, 10
	mul_s	$25, $f3, $f22
	mul	$26, $26, $f6
	.loc	3 18 90
	addu	$f5, $5, $26
	.loc	4 60 63
	LOAD	$26, $f5, 4
	.loc	4 60 79
	LOAD	$27, $f5, 5
	.loc	4 60 95
	LOAD	$f5, $f5, 6
	add_s	$f8, $f2, $25
	.loc	4 24 78
	mul_s	$10, $26, $f8
	.loc	4 24 87
	mul_s	$25, $27, $f8
	.loc	4 24 96
	mul_s	$9, $f5, $f8
.trax_main.67:
	FPMIN	$26, $10, $f0
	mul	$27, $13, $f1
	FPMAX	$13, $26, $zero
	.loc	4 65 22
	addu	$10, $6, $27
	FPMIN	$25, $25, $f0
	.loc	4 66 20
	STORE	$10, $13, 0
	FPMAX	$25, $25, $zero
	FPMIN	$13, $9, $f0
	.loc	4 67 20
	STORE	$10, $25, 1
	FPMAX	$25, $13, $zero
	.loc	4 68 20
	STORE	$10, $25, 2
	.loc	1 14 69
	ATOMIC_INC	$13, $zero
	.loc	1 14 47
	slt	$25, $13, $7
	bnez	$25, .trax_main.3.d
	.loc	1 15 46
	div	$zero, $13, $8
.trax_main.70:
	.loc	1 14 47
	jr	$ra
	addiu	$sp, $sp, 808
.TRaX_INIT:
