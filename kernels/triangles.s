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
	ATOMIC_INC	$12, $zero
	.loc	2 91 50
	LOAD	$14, $zero, 10
	.loc	3 22 67
	LOAD	$26, $zero, 11
	.loc	2 92 49
	LOAD	$25, $zero, 12
	.loc	2 84 48
	LOAD	$8, $zero, 1
	.loc	2 85 48
	LOAD	$15, $zero, 4
	.loc	4 60 63
	LOAD	$10, $14, 12
	sw	$10, 28($sp)
	LOAD	$11, $14, 15
	sw	$11, 32($sp)
	.loc	2 86 53
	LOAD	$11, $zero, 2
	.loc	4 60 63
	LOAD	$f15, $14, 18
	sw	$f15, 24($sp)
	.loc	2 87 53
	LOAD	$f18, $zero, 5
	.loc	4 60 79
	LOAD	$f14, $14, 13
	sw	$f14, 20($sp)
	LOAD	$f15, $14, 16
	LOAD	$f12, $14, 19
	.loc	4 60 95
	LOAD	$f5, $14, 14
	LOAD	$f8, $14, 17
	LOAD	$f6, $14, 20
	.loc	2 94 56
	LOAD	$1, $zero, 29
	.loc	2 93 53
	LOAD	$18, $zero, 28
	sw	$18, 0($sp)
	.loc	4 60 63
	LOAD	$24, $14, 0
	.loc	4 60 79
	LOAD	$13, $14, 1
	.loc	4 60 95
	LOAD	$14, $14, 2
	.loc	4 60 63
	LOAD	$9, $26, 0
	sw	$9, 4($sp)
	.loc	4 60 79
	LOAD	$9, $26, 1
	sw	$9, 8($sp)
	.loc	4 60 95
	LOAD	$f7, $26, 2
	sw	$f7, 12($sp)
	.loc	4 60 63
	LOAD	$2, $25, 0
	.loc	4 60 79
	LOAD	$27, $25, 1
	.loc	4 60 95
	LOAD	$3, $25, 2
	.loc	2 90 53
	LOAD	$4, $zero, 9
	.loc	2 88 55
	LOAD	$5, $zero, 7
	.loc	5 8 16
	LOADIMM	$f9, 1
	.loc	1 14 47
	mul	$6, $8, $15
	LOADIMM	$7, 1065353216
	LOADIMM	$f0, 3
	LOADIMM	$f1, 1045220557
	LOADIMM	$f2, 1061997773
	LOADIMM	$f10, 25
	LOADIMM	$f13, 0
	.loc	5 8 16
	LOADIMM	$f16, 1900671690
	.loc	6 18 26
	LOADIMM	$f17, 730643660
	.loc	6 97 15
	LOADIMM	$f19, 2147483647
	.loc	3 35 40
	LOADIMM	$f3, 897988541
	LOADIMM	$f4, 2
	LOADIMM	$16, 1073741824
	.loc	5 25 14
	negu	$f11, $f9
	sw	$f11, 16($sp)
	.loc	1 14 47
	slt	$f11, $12, $6
	beqz	$f11, .trax_main.66
	LOADIMM	$17, 1056964608
.trax_main.3:
	.loc	1 15 46
	div	$zero, $12, $8
.trax_main.3.d:
	mfhi	$f11
	.loc	5 51 24
	cvt_s_w	$f11, $f11
	.loc	1 15 58
	mflo	$f7
	add_s	$f11, $f11, $17
	.loc	5 52 24
	cvt_s_w	$f7, $f7
	mul_s	$f11, $f11, $16
	add_s	$f7, $f7, $17
	.loc	5 51 43
	mul_s	$f14, $f11, $11
	mul_s	$f7, $f7, $16
	sub_s	$26, $f14, $7
	.loc	5 52 43
	mul_s	$f7, $f7, $f18
	lw	$10, 32($sp)
	.loc	4 24 78
	mul_s	$9, $10, $26
	sub_s	$f7, $f7, $7
	.loc	4 24 87
	mul_s	$f11, $f15, $26
	lw	$10, 28($sp)
	.loc	4 21 82
	add_s	$9, $10, $9
	lw	$25, 24($sp)
	.loc	4 24 78
	mul_s	$10, $25, $f7
	lw	$f14, 20($sp)
	.loc	4 21 93
	add_s	$15, $f14, $f11
	.loc	4 24 87
	mul_s	$f11, $f12, $f7
	.loc	4 24 96
	mul_s	$18, $f8, $26
	.loc	4 21 82
	add_s	$25, $9, $10
	.loc	4 21 93
	add_s	$26, $15, $f11
	.loc	4 21 104
	add_s	$9, $f5, $18
	.loc	4 24 96
	mul_s	$f11, $f6, $f7
	.loc	4 26 73
	mul_s	$f7, $25, $25
	.loc	4 26 85
	mul_s	$f14, $26, $26
	.loc	4 21 104
	add_s	$f28, $9, $f11
	.loc	4 26 85
	add_s	$f7, $f7, $f14
	.loc	4 26 97
	mul_s	$f11, $f28, $f28
	add_s	$f7, $f7, $f11
	FPINVSQRT	$19, $f7
	.loc	4 24 78
	mul_s	$20, $25, $19
	.loc	4 24 87
	mul_s	$21, $26, $19
	.loc	6 54 22
	and_m	$f7, $20, $f19
	.loc	6 54 43
	and_m	$9, $21, $f19
	.loc	6 55 17
	c_olt_s	$9, $f7
	bc1f	.trax_main.5
	mul_s	$f11, $f28, $19
.trax_main.4:
	and_m	$f11, $f11, $f19
	c_olt_s	$f11, $f7
	move	$10, $f4
	.loc	6 55 28
	j	.trax_main.6
	movt	$10, $f13, $fcc0
.trax_main.5:
	.loc	4 24 96
	mul_s	$f11, $f28, $19
	.loc	6 54 64
	and_m	$f11, $f11, $f19
	c_olt_s	$f11, $9
	move	$10, $f4
	movt	$10, $f9, $fcc0
.trax_main.6:
	.loc	6 49 64
	bnez	$10, .trax_main.8
	move	$9, $20
.trax_main.7:
	j	.trax_main.9.d
	addiu	$f7, $10, 1
.trax_main.8:
	mul_s	$9, $f28, $19
	xori	$f11, $10, 1
	movz	$9, $21, $f11
.trax_main.9:
	addiu	$f7, $10, 1
.trax_main.9.d:
	xori	$f11, $10, 2
	movz	$f7, $f13, $f11
	addiu	$10, $f7, 1
	xori	$f11, $f7, 2
	movz	$10, $f13, $f11
	c_olt_s	$9, $zero
	move	$f14, $f7
	movt	$f14, $10, $fcc0
.trax_main.12:
	c_olt_s	$9, $zero
	movt	$10, $f7, $fcc0
.trax_main.15:
	.loc	6 116 25
	blez	$1, .trax_main.17
	mul_s	$22, $f28, $19
.trax_main.16:
	lw	$19, 16($sp)
	move	$23, $f16
	lw	$fp, 0($sp)
	j	.trax_main.18
	move	$f20, $f13
.trax_main.17:
	lw	$19, 16($sp)
	j	.trax_main.32
	move	$23, $f16
.trax_main.18:
	.loc	4 60 63
	LOAD	$f26, $fp, 0
	.loc	4 60 95
	LOAD	$10, $fp, 8
	LOAD	$f24, $fp, 2
	.loc	4 60 79
	LOAD	$25, $fp, 7
	LOAD	$15, $fp, 1
	.loc	4 60 63
	LOAD	$26, $fp, 6
	LOAD	$9, $fp, 3
	.loc	4 22 104
	sub_s	$f23, $10, $f24
	.loc	4 22 93
	sub_s	$f28, $25, $15
	.loc	4 60 79
	LOAD	$10, $fp, 4
	.loc	4 22 82
	sub_s	$f21, $26, $f26
	.loc	4 30 21
	mul_s	$26, $21, $f23
	.loc	4 30 33
	mul_s	$f22, $22, $f28
	.loc	4 30 44
	mul_s	$f7, $22, $f21
	.loc	4 30 56
	mul_s	$f29, $20, $f23
	.loc	4 60 95
	LOAD	$25, $fp, 5
	.loc	4 22 82
	sub_s	$f25, $9, $f26
	.loc	4 30 33
	sub_s	$26, $26, $f22
	.loc	4 22 93
	sub_s	$f27, $10, $15
	.loc	4 30 56
	sub_s	$f7, $f7, $f29
	.loc	4 30 67
	mul_s	$9, $20, $f28
	.loc	4 30 79
	mul_s	$f22, $21, $f21
	.loc	4 26 73
	mul_s	$10, $f25, $26
	.loc	4 26 85
	mul_s	$f11, $f27, $f7
	.loc	4 22 104
	sub_s	$25, $25, $f24
	.loc	4 30 79
	sub_s	$9, $9, $f22
	.loc	4 26 85
	add_s	$10, $10, $f11
	.loc	4 26 97
	mul_s	$f11, $25, $9
	add_s	$10, $10, $f11
	.loc	6 97 15
	and_m	$f11, $10, $f19
	.loc	6 18 26
	c_olt_s	$f11, $f17
	bc1f	.trax_main.20.d
	FPINV	$f22, $10
.trax_main.19:
	j	.trax_main.29
	move	$f7, $f16
.trax_main.20:
	FPINV	$f22, $10
.trax_main.20.d:
	.loc	4 22 82
	sub_s	$f26, $24, $f26
	.loc	4 22 93
	sub_s	$f29, $13, $15
	.loc	4 26 73
	mul_s	$15, $f26, $26
	.loc	4 26 85
	mul_s	$26, $f29, $f7
	.loc	4 22 104
	sub_s	$10, $14, $f24
	.loc	4 26 85
	add_s	$15, $15, $26
	.loc	4 26 97
	mul_s	$9, $10, $9
	add_s	$9, $15, $9
	.loc	6 101 32
	mul_s	$15, $9, $f22
	.loc	6 102 13
	c_olt_s	$15, $zero
	bc1f	.trax_main.22
	move	$f7, $f16
.trax_main.21:
	j	.trax_main.29.d
	addiu	$f20, $f20, 1
.trax_main.22:
	.loc	6 102 25
	c_olt_s	$7, $15
	bc1f	.trax_main.24
	move	$f7, $f16
.trax_main.23:
	j	.trax_main.29
	nop
.trax_main.24:
	.loc	4 30 21
	mul_s	$9, $f29, $25
	.loc	4 30 33
	mul_s	$26, $10, $f27
	.loc	4 30 44
	mul_s	$10, $10, $f25
	.loc	4 30 56
	mul_s	$25, $f26, $25
	.loc	4 30 33
	sub_s	$9, $9, $26
	.loc	4 30 56
	sub_s	$25, $10, $25
	.loc	4 30 67
	mul_s	$10, $f26, $f27
	.loc	4 30 79
	mul_s	$f7, $f29, $f25
	.loc	4 26 73
	mul_s	$26, $20, $9
	.loc	4 26 85
	mul_s	$f11, $21, $25
	.loc	4 30 79
	sub_s	$10, $10, $f7
	.loc	4 26 85
	add_s	$26, $26, $f11
	.loc	4 26 97
	mul_s	$f7, $22, $10
	add_s	$26, $26, $f7
	.loc	6 105 35
	mul_s	$26, $26, $f22
	.loc	6 106 13
	c_olt_s	$26, $zero
	bc1f	.trax_main.26
	move	$f7, $f16
.trax_main.25:
	j	.trax_main.29
	nop
.trax_main.26:
	.loc	6 106 25
	add_s	$15, $15, $26
	.loc	6 106 29
	c_olt_s	$7, $15
	bc1f	.trax_main.28
	move	$f7, $f16
.trax_main.27:
	j	.trax_main.29
	nop
.trax_main.28:
	.loc	4 26 73
	mul_s	$9, $f21, $9
	.loc	4 26 85
	mul_s	$15, $f28, $25
	.loc	4 26 97
	mul_s	$10, $f23, $10
	.loc	4 26 85
	add_s	$9, $9, $15
	.loc	4 26 97
	add_s	$9, $9, $10
	.loc	6 108 32
	mul_s	$9, $9, $f22
	c_olt_s	$9, $23
	move	$f7, $f16
	movt	$f7, $9, $fcc0
	c_olt_s	$zero, $9
	movf	$f7, $f16, $fcc0
.trax_main.29:
	addiu	$f20, $f20, 1
.trax_main.29.d:
	c_olt_s	$f7, $23
	FPMIN	$23, $f7, $23
	movt	$19, $fp, $fcc0
	.loc	6 116 25
	slt	$9, $f20, $1
	bnez	$9, .trax_main.18
	addiu	$fp, $fp, 11
.trax_main.32:
	.loc	1 18 22
	bgez	$19, .trax_main.34
	nop
.trax_main.33:
	lw	$9, 12($sp)
	lw	$10, 4($sp)
	j	.trax_main.63
	lw	$15, 8($sp)
.trax_main.34:
	.loc	4 60 79
	LOAD	$9, $19, 4
	LOAD	$10, $19, 1
	.loc	4 60 95
	LOAD	$15, $19, 8
	LOAD	$25, $19, 2
	LOAD	$26, $19, 5
	.loc	4 60 79
	LOAD	$f7, $19, 7
	.loc	4 60 63
	LOAD	$f23, $19, 6
	LOAD	$f22, $19, 0
	LOAD	$f24, $19, 3
	.loc	4 22 93
	sub_s	$9, $9, $10
	.loc	4 22 104
	sub_s	$15, $15, $25
	sub_s	$f27, $26, $25
	.loc	4 22 93
	sub_s	$25, $f7, $10
	.loc	4 22 82
	sub_s	$26, $f23, $f22
	sub_s	$f7, $f24, $f22
	.loc	4 30 21
	mul_s	$10, $9, $15
	.loc	4 30 33
	mul_s	$f11, $f27, $25
	.loc	4 30 44
	mul_s	$f28, $f27, $26
	.loc	4 30 56
	mul_s	$15, $f7, $15
	.loc	4 30 33
	sub_s	$10, $10, $f11
	.loc	4 30 56
	sub_s	$15, $f28, $15
	.loc	4 30 67
	mul_s	$25, $f7, $25
	.loc	4 30 79
	mul_s	$9, $9, $26
	.loc	4 26 73
	mul_s	$26, $10, $10
	.loc	4 26 85
	mul_s	$f7, $15, $15
	.loc	4 30 79
	sub_s	$9, $25, $9
	.loc	4 26 85
	add_s	$25, $26, $f7
	.loc	4 26 97
	mul_s	$26, $9, $9
	add_s	$25, $25, $26
	FPINVSQRT	$25, $25
	.loc	4 24 78
	mul_s	$f21, $10, $25
	.loc	4 24 87
	mul_s	$fp, $15, $25
	.loc	4 26 73
	mul_s	$10, $f21, $20
	.loc	4 26 85
	mul_s	$15, $fp, $21
	.loc	4 24 96
	mul_s	$f22, $9, $25
	.loc	4 26 85
	add_s	$9, $10, $15
	.loc	4 26 97
	mul_s	$10, $f22, $22
	add_s	$9, $9, $10
	.loc	3 25 98
	c_olt_s	$zero, $9
	bc1f	.trax_main.37.d
	.loc	4 36 27
	mul_s	$9, $20, $23
.trax_main.36:
	.loc	4 25 62
	neg_s	$f21, $f21
	.loc	4 25 68
	neg_s	$fp, $fp
	.loc	4 25 74
	neg_s	$f22, $f22
.trax_main.37:
	.loc	4 36 27
	mul_s	$9, $20, $23
.trax_main.37.d:
	.loc	4 36 42
	mul_s	$10, $21, $23
	.loc	4 36 27
	add_s	$f23, $24, $9
	.loc	4 36 42
	add_s	$f25, $13, $10
	.loc	4 36 57
	mul_s	$15, $22, $23
	.loc	4 22 82
	sub_s	$9, $2, $f23
	.loc	4 22 93
	sub_s	$10, $27, $f25
	.loc	4 36 57
	add_s	$f26, $14, $15
	.loc	4 26 73
	mul_s	$25, $9, $9
	.loc	4 26 85
	mul_s	$26, $10, $10
	.loc	4 22 104
	sub_s	$15, $3, $f26
	.loc	4 26 85
	add_s	$25, $25, $26
	.loc	4 26 97
	mul_s	$26, $15, $15
	add_s	$26, $25, $26
	FPINVSQRT	$25, $26
	.loc	4 24 78
	mul_s	$f24, $9, $25
	.loc	4 24 87
	mul_s	$f20, $10, $25
	.loc	4 26 73
	mul_s	$9, $f21, $f24
	.loc	4 26 85
	mul_s	$10, $fp, $f20
	.loc	4 24 96
	mul_s	$22, $15, $25
	.loc	4 26 85
	add_s	$9, $9, $10
	.loc	4 26 97
	mul_s	$10, $f22, $22
	add_s	$21, $9, $10
	.loc	7 60 16
	c_ole_s	$21, $zero
	bc1f	.trax_main.39
	.loc	4 51 71
	FPSQRT	$20, $26
.trax_main.38:
	.loc	7 60 16
	j	.trax_main.62
	move	$21, $f13
.trax_main.39:
	.loc	6 54 22
	and_m	$9, $f24, $f19
	.loc	6 54 43
	and_m	$10, $f20, $f19
	.loc	6 55 17
	c_olt_s	$10, $9
	bc1f	.trax_main.41
	nop
.trax_main.40:
	and_m	$10, $22, $f19
	c_olt_s	$10, $9
	move	$9, $f4
	.loc	6 55 28
	j	.trax_main.42
	movt	$9, $f13, $fcc0
.trax_main.41:
	.loc	6 54 64
	and_m	$9, $22, $f19
	c_olt_s	$9, $10
	move	$9, $f4
	movt	$9, $f9, $fcc0
.trax_main.42:
	.loc	3 34 29
	and_m	$9, $f23, $f19
	.loc	3 34 41
	and_m	$10, $f25, $f19
	FPMAX	$9, $9, $10
	.loc	3 34 54
	and_m	$10, $f26, $f19
	FPMAX	$9, $9, $10
	.loc	3 35 30
	mul_s	$9, $9, $f3
	.loc	3 35 40
	add_s	$15, $9, $f3
	.loc	4 36 27
	mul_s	$9, $f21, $15
	.loc	4 36 42
	mul_s	$10, $fp, $15
	.loc	4 36 57
	mul_s	$15, $f22, $15
	.loc	4 36 27
	add_s	$23, $f23, $9
	.loc	4 36 42
	add_s	$fp, $f25, $10
	.loc	7 45 25
	blez	$1, .trax_main.44
	.loc	4 36 57
	add_s	$f21, $f26, $15
.trax_main.43:
	lw	$f22, 0($sp)
	.loc	7 45 25
	j	.trax_main.45
	move	$f23, $f13
.trax_main.44:
	j	.trax_main.61
	move	$f14, $f13
.trax_main.45:
	.loc	4 60 63
	LOAD	$f31, $f22, 0
	.loc	4 60 95
	LOAD	$9, $f22, 8
	LOAD	$f29, $f22, 2
	.loc	4 60 79
	LOAD	$10, $f22, 7
	LOAD	$25, $f22, 1
	.loc	4 60 63
	LOAD	$f7, $f22, 6
	LOAD	$15, $f22, 3
	.loc	4 22 104
	sub_s	$f25, $9, $f29
	.loc	4 22 93
	sub_s	$f26, $10, $25
	.loc	4 60 79
	LOAD	$26, $f22, 4
	.loc	4 22 82
	sub_s	$f27, $f7, $f31
	.loc	4 30 21
	mul_s	$f7, $f20, $f25
	.loc	4 30 33
	mul_s	$18, $22, $f26
	.loc	4 30 44
	mul_s	$9, $22, $f27
	.loc	4 30 56
	mul_s	$f28, $f24, $f25
	.loc	4 60 95
	LOAD	$10, $f22, 5
	.loc	4 22 82
	sub_s	$f30, $15, $f31
	.loc	4 30 33
	sub_s	$f7, $f7, $18
	.loc	4 22 93
	sub_s	$15, $26, $25
	.loc	4 30 56
	sub_s	$9, $9, $f28
	.loc	4 30 67
	mul_s	$18, $f24, $f26
	.loc	4 30 79
	mul_s	$f11, $f20, $f27
	.loc	4 26 73
	mul_s	$f28, $f30, $f7
	.loc	4 26 85
	mul_s	$f14, $15, $9
	.loc	4 22 104
	sub_s	$26, $10, $f29
	.loc	4 30 79
	sub_s	$10, $18, $f11
	.loc	4 26 85
	add_s	$f11, $f28, $f14
	.loc	4 26 97
	mul_s	$f14, $26, $10
	add_s	$f11, $f11, $f14
	.loc	6 97 15
	and_m	$f14, $f11, $f19
	.loc	6 18 26
	c_olt_s	$f14, $f17
	bc1f	.trax_main.47.d
	FPINV	$f28, $f11
.trax_main.46:
	j	.trax_main.56
	move	$f7, $f16
.trax_main.47:
	FPINV	$f28, $f11
.trax_main.47.d:
	.loc	4 22 82
	sub_s	$f31, $23, $f31
	.loc	4 22 93
	sub_s	$18, $fp, $25
	.loc	4 26 73
	mul_s	$25, $f31, $f7
	.loc	4 26 85
	mul_s	$f7, $18, $9
	.loc	4 22 104
	sub_s	$9, $f21, $f29
	.loc	4 26 85
	add_s	$25, $25, $f7
	.loc	4 26 97
	mul_s	$f7, $9, $10
	add_s	$25, $25, $f7
	.loc	6 101 32
	mul_s	$25, $25, $f28
	.loc	6 102 13
	c_olt_s	$25, $zero
	bc1f	.trax_main.49
	move	$f7, $f16
.trax_main.48:
	j	.trax_main.56.d
	.loc	5 8 16
	c_olt_s	$f7, $f16
.trax_main.49:
	.loc	6 102 25
	c_olt_s	$7, $25
	bc1f	.trax_main.51
	move	$f7, $f16
.trax_main.50:
	j	.trax_main.56
	nop
.trax_main.51:
	.loc	4 30 21
	mul_s	$f7, $18, $26
	.loc	4 30 33
	mul_s	$f11, $9, $15
	.loc	4 30 44
	mul_s	$f14, $9, $f30
	.loc	4 30 56
	mul_s	$26, $f31, $26
	.loc	4 30 33
	sub_s	$9, $f7, $f11
	.loc	4 30 56
	sub_s	$26, $f14, $26
	.loc	4 30 67
	mul_s	$10, $f31, $15
	.loc	4 30 79
	mul_s	$15, $18, $f30
	.loc	4 26 73
	mul_s	$f7, $f24, $9
	.loc	4 26 85
	mul_s	$f11, $f20, $26
	.loc	4 30 79
	sub_s	$10, $10, $15
	.loc	4 26 85
	add_s	$15, $f7, $f11
	.loc	4 26 97
	mul_s	$f7, $22, $10
	add_s	$15, $15, $f7
	.loc	6 105 35
	mul_s	$15, $15, $f28
	.loc	6 106 13
	c_olt_s	$15, $zero
	bc1f	.trax_main.53
	move	$f7, $f16
.trax_main.52:
	j	.trax_main.56
	nop
.trax_main.53:
	.loc	6 106 25
	add_s	$15, $25, $15
	.loc	6 106 29
	c_olt_s	$7, $15
	bc1f	.trax_main.55
	move	$f7, $f16
.trax_main.54:
	j	.trax_main.56
	nop
.trax_main.55:
	.loc	4 26 73
	mul_s	$15, $f27, $9
	.loc	4 26 85
	mul_s	$25, $f26, $26
	.loc	4 26 97
	mul_s	$10, $f25, $10
	.loc	4 26 85
	add_s	$15, $15, $25
	.loc	4 26 97
	add_s	$9, $15, $10
	.loc	6 108 32
	mul_s	$9, $9, $f28
	c_olt_s	$9, $20
	move	$f7, $f16
	movt	$f7, $9, $fcc0
	c_olt_s	$zero, $9
	movf	$f7, $f16, $fcc0
.trax_main.56:
	.loc	5 8 16
	c_olt_s	$f7, $f16
.trax_main.56.d:
	bc1f	.trax_main.58
	move	$f14, $f9
.trax_main.57:
	j	.trax_main.61
	nop
.trax_main.58:
	addiu	$f23, $f23, 1
	.loc	7 45 25
	slt	$15, $f23, $1
	bnez	$15, .trax_main.45
	addiu	$f22, $f22, 11
.trax_main.60:
	move	$f14, $f13
.trax_main.61:
	movn	$21, $f13, $f14
.trax_main.62:
	.loc	6 33 54
	LOAD	$15, $19, 10
	mul_s	$9, $f2, $21
	mul	$15, $15, $f10
	.loc	3 18 90
	addu	$25, $4, $15
	.loc	4 60 63
	LOAD	$10, $25, 4
	.loc	4 60 79
	LOAD	$15, $25, 5
	.loc	4 60 95
	LOAD	$25, $25, 6
	add_s	$9, $f1, $9
	.loc	4 24 78
	mul_s	$10, $10, $9
	.loc	4 24 87
	mul_s	$15, $15, $9
	.loc	4 24 96
	mul_s	$9, $25, $9
.trax_main.63:
	FPMIN	$10, $10, $7
	mul	$25, $12, $f0
	FPMAX	$12, $10, $zero
	.loc	4 65 22
	addu	$10, $5, $25
	FPMIN	$15, $15, $7
	.loc	4 66 20
	STORE	$10, $12, 0
	FPMAX	$12, $15, $zero
	FPMIN	$9, $9, $7
	.loc	4 67 20
	STORE	$10, $12, 1
	FPMAX	$9, $9, $zero
	.loc	4 68 20
	STORE	$10, $9, 2
	.loc	1 14 69
	ATOMIC_INC	$12, $zero
	.loc	1 14 47
	slt	$9, $12, $6
	bnez	$9, .trax_main.3.d
	.loc	1 15 46
	div	$zero, $12, $8
.trax_main.66:
	.loc	1 14 47
	jr	$ra
	addiu	$sp, $sp, 808
.TRaX_INIT:
