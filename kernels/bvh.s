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
	.file	1 "kernels/bvh.c"
	.file	2 "runtime/trax.h"
	.file	3 "runtime/shade.h"
	.file	4 "runtime/vec3.h"
	.file	5 "runtime/ray.h"
	.file	6 "runtime/triangle.h"
	.file	7 "runtime/box.h"
	.file	8 "runtime/bvh.h"
	.file	9 "runtime/scene.h"
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -864
	.loc	1 15 30
	ATOMIC_INC	$12, $zero
	.loc	2 91 50
	LOAD	$25, $zero, 10
	.loc	3 22 67
	LOAD	$24, $zero, 11
	.loc	2 92 49
	LOAD	$15, $zero, 12
	.loc	2 84 48
	LOAD	$13, $zero, 1
	.loc	2 85 48
	LOAD	$1, $zero, 4
	.loc	4 60 63
	LOAD	$9, $25, 12
	sw	$9, 76($sp)
	LOAD	$10, $25, 15
	sw	$10, 80($sp)
	.loc	2 86 53
	LOAD	$14, $zero, 2
	sw	$14, 84($sp)
	.loc	4 60 63
	LOAD	$14, $25, 18
	sw	$14, 68($sp)
	.loc	2 87 53
	LOAD	$9, $zero, 5
	sw	$9, 72($sp)
	.loc	4 60 79
	LOAD	$8, $25, 13
	sw	$8, 60($sp)
	LOAD	$8, $25, 16
	sw	$8, 64($sp)
	LOAD	$26, $25, 19
	sw	$26, 56($sp)
	.loc	4 60 95
	LOAD	$27, $25, 14
	sw	$27, 48($sp)
	LOAD	$8, $25, 17
	sw	$8, 52($sp)
	LOAD	$4, $25, 20
	sw	$4, 44($sp)
	.loc	2 89 47
	LOAD	$2, $zero, 8
	.loc	4 60 95
	LOAD	$f8, $25, 2
	.loc	4 60 79
	LOAD	$f15, $25, 1
	.loc	4 60 63
	LOAD	$3, $25, 0
	LOAD	$f4, $24, 0
	sw	$f4, 28($sp)
	.loc	4 60 79
	LOAD	$f6, $24, 1
	sw	$f6, 32($sp)
	.loc	4 60 95
	LOAD	$20, $24, 2
	sw	$20, 36($sp)
	.loc	4 60 63
	LOAD	$5, $15, 0
	sw	$5, 24($sp)
	.loc	4 60 79
	LOAD	$6, $15, 1
	sw	$6, 20($sp)
	.loc	4 60 95
	LOAD	$f1, $15, 2
	move	$f30, $f1
	.loc	2 90 53
	LOAD	$f1, $zero, 9
	sw	$f1, 12($sp)
	.loc	2 88 55
	LOAD	$f7, $zero, 7
	sw	$f7, 0($sp)
	.loc	5 8 16
	LOADIMM	$7, 1
	.loc	1 15 47
	mul	$f0, $13, $1
	sw	$13, 88($sp)
	LOADIMM	$f3, 1065353216
	LOADIMM	$f10, 3
	LOADIMM	$f9, 1045220557
	sw	$f9, 4($sp)
	LOADIMM	$f1, 1061997773
	sw	$f1, 8($sp)
	LOADIMM	$13, 25
	sw	$13, 16($sp)
	LOADIMM	$f11, 0
	.loc	5 8 16
	LOADIMM	$f12, 1900671690
	.loc	6 18 26
	LOADIMM	$f13, 730643660
	.loc	6 97 15
	LOADIMM	$f14, 2147483647
	LOADIMM	$f17, 1065353219
	LOADIMM	$f18, -246811958
	LOADIMM	$f19, 4
	LOADIMM	$16, 5
	LOADIMM	$17, 897988541
	LOADIMM	$18, 2
	.loc	1 15 47
	slt	$8, $12, $f0
	LOADIMM	$19, 1073741824
	.loc	5 25 14
	negu	$f4, $7
	sw	$f4, 40($sp)
	.loc	1 15 47
	beqz	$8, .trax_main.117
	LOADIMM	$21, 1056964608
.trax_main.1:
	lw	$8, 88($sp)
.trax_main.3:
	.loc	1 16 46
	div	$zero, $12, $8
	sw	$8, 88($sp)
	mfhi	$8
	.loc	5 51 24
	cvt_s_w	$8, $8
	.loc	1 16 58
	mflo	$9
	add_s	$8, $8, $21
	.loc	5 52 24
	cvt_s_w	$9, $9
	mul_s	$8, $8, $19
	add_s	$9, $9, $21
	lw	$15, 84($sp)
	.loc	5 51 43
	mul_s	$8, $8, $15
	mul_s	$9, $9, $19
	sub_s	$f16, $8, $f3
	lw	$f1, 72($sp)
	.loc	5 52 43
	mul_s	$8, $9, $f1
	lw	$10, 80($sp)
	.loc	4 24 78
	mul_s	$9, $10, $f16
	sub_s	$8, $8, $f3
	lw	$25, 64($sp)
	.loc	4 24 87
	mul_s	$11, $25, $f16
	lw	$f2, 76($sp)
	.loc	4 21 82
	add_s	$9, $f2, $9
	lw	$14, 68($sp)
	.loc	4 24 78
	mul_s	$10, $14, $8
	lw	$24, 60($sp)
	.loc	4 21 93
	add_s	$11, $24, $11
	lw	$26, 56($sp)
	.loc	4 24 87
	mul_s	$13, $26, $8
	lw	$1, 52($sp)
	.loc	4 24 96
	mul_s	$14, $1, $f16
	.loc	4 21 82
	add_s	$f16, $9, $10
	.loc	4 21 93
	add_s	$10, $11, $13
	lw	$27, 48($sp)
	.loc	4 21 104
	add_s	$9, $27, $14
	lw	$4, 44($sp)
	.loc	4 24 96
	mul_s	$8, $4, $8
	.loc	4 26 73
	mul_s	$11, $f16, $f16
	.loc	4 26 85
	mul_s	$13, $10, $10
	.loc	4 21 104
	add_s	$8, $9, $8
	.loc	4 26 85
	add_s	$9, $11, $13
	.loc	4 26 97
	mul_s	$11, $8, $8
	add_s	$9, $9, $11
	FPINVSQRT	$9, $9
	.loc	4 24 78
	mul_s	$23, $f16, $9
	.loc	4 24 87
	mul_s	$fp, $10, $9
	.loc	6 54 22
	and_m	$10, $23, $f14
	.loc	6 54 43
	and_m	$11, $fp, $f14
	.loc	6 55 17
	c_olt_s	$11, $10
	bc1f	.trax_main.5
	nop
.trax_main.4:
	mul_s	$11, $8, $9
	and_m	$11, $11, $f14
	c_olt_s	$11, $10
	move	$f16, $18
	.loc	6 55 28
	j	.trax_main.6
	movt	$f16, $f11, $fcc0
.trax_main.5:
	.loc	4 24 96
	mul_s	$10, $8, $9
	.loc	6 54 64
	and_m	$10, $10, $f14
	c_olt_s	$10, $11
	move	$f16, $18
	movt	$f16, $7, $fcc0
.trax_main.6:
	.loc	6 49 64
	bnez	$f16, .trax_main.8
	move	$10, $23
.trax_main.7:
	j	.trax_main.9.d
	mul_s	$f25, $8, $9
.trax_main.8:
	mul_s	$10, $8, $9
	xori	$11, $f16, 1
	movz	$10, $fp, $11
.trax_main.9:
	mul_s	$f25, $8, $9
.trax_main.9.d:
	FPINV	$f20, $fp
	FPINV	$f21, $f25
	FPINV	$f22, $23
	c_olt_s	$f21, $zero
	move	$f23, $18
	movt	$f23, $16, $fcc0
	c_olt_s	$f20, $zero
	move	$f24, $7
	movt	$f24, $f19, $fcc0
	c_olt_s	$f22, $zero
	move	$f26, $f11
	movt	$f26, $f10, $fcc0
	c_olt_s	$f21, $zero
	move	$8, $f11
	movt	$8, $f10, $fcc0
	c_olt_s	$f20, $zero
	move	$9, $f11
	movt	$9, $f10, $fcc0
	subu	$f27, $f10, $f26
	subu	$f28, $f19, $9
	.loc	7 35 75
	addu	$10, $2, $f27
	subu	$f29, $16, $8
	.loc	7 36 79
	addu	$9, $2, $f28
	.loc	7 35 75
	LOAD	$8, $10, 0
	.loc	7 35 29
	addu	$10, $2, $f26
	.loc	7 37 79
	addu	$11, $2, $f29
	.loc	7 36 79
	LOAD	$9, $9, 0
	.loc	7 36 34
	addu	$24, $2, $f24
	.loc	7 35 29
	LOAD	$13, $10, 0
	.loc	7 37 79
	LOAD	$10, $11, 0
	.loc	7 37 34
	addu	$4, $2, $f23
	.loc	7 36 34
	LOAD	$27, $24, 0
	.loc	7 37 34
	LOAD	$4, $4, 0
	.loc	7 35 81
	sub_s	$8, $8, $3
	.loc	7 36 85
	sub_s	$9, $9, $f15
	.loc	7 35 35
	sub_s	$1, $13, $3
	.loc	7 37 85
	sub_s	$11, $10, $f8
	.loc	7 35 92
	mul_s	$8, $8, $f22
	.loc	7 36 39
	sub_s	$6, $27, $f15
	.loc	7 36 96
	mul_s	$9, $9, $f20
	.loc	7 37 39
	sub_s	$f4, $4, $f8
	.loc	7 35 46
	mul_s	$5, $1, $f22
	.loc	7 37 96
	mul_s	$10, $11, $f21
	FPMIN	$11, $8, $f12
	.loc	7 36 50
	mul_s	$6, $6, $f20
	.loc	5 8 16
	FPMIN	$9, $9, $11
	.loc	7 37 50
	mul_s	$f1, $f4, $f21
	FPMAX	$f2, $5, $f18
	.loc	5 8 16
	FPMIN	$10, $10, $9
	FPMAX	$f2, $6, $f2
	mul_s	$10, $10, $f17
	FPMAX	$13, $f1, $f2
	.loc	7 41 23
	c_ole_s	$13, $10
	bc1t	.trax_main.11
	move	$f16, $f12
.trax_main.10:
	j	.trax_main.12.d
	.loc	5 8 16
	c_ole_s	$f12, $f16
.trax_main.11:
	FPMIN	$f16, $13, $f12
	c_ole_s	$zero, $10
	movf	$f16, $f12, $fcc0
.trax_main.12:
	c_ole_s	$f12, $f16
.trax_main.12.d:
	bc1f	.trax_main.14.d
	.loc	8 41 57
	addiu	$f2, $sp, 92
.trax_main.13:
	lw	$22, 40($sp)
	.loc	5 8 16
	j	.trax_main.56
	move	$f31, $f12
.trax_main.14:
	.loc	8 41 57
	addiu	$f2, $sp, 92
.trax_main.14.d:
	.loc	8 42 47
	addiu	$f4, $sp, 348
	move	$9, $f11
	move	$f6, $f11
	lw	$22, 40($sp)
	move	$f31, $f12
.trax_main.15:
	sll	$27, $9, 3
	.loc	8 32 30
	addu	$13, $2, $27
	.loc	8 33 27
	LOAD	$8, $13, 6
	.loc	8 35 21
	bgez	$8, .trax_main.32
	nop
.trax_main.16:
	LOAD	$8, $13, 7
	sll	$15, $8, 3
	.loc	8 36 52
	addu	$9, $2, $15
	.loc	7 35 75
	addu	$10, $9, $f27
	.loc	7 36 79
	addu	$11, $9, $f28
	.loc	7 35 75
	LOAD	$10, $10, 0
	.loc	7 35 29
	addu	$13, $9, $f26
	.loc	7 37 79
	addu	$14, $9, $f29
	.loc	7 36 79
	LOAD	$11, $11, 0
	.loc	7 36 34
	addu	$27, $9, $f24
	.loc	7 35 29
	LOAD	$24, $13, 0
	.loc	7 37 79
	LOAD	$13, $14, 0
	.loc	7 37 34
	addu	$6, $9, $f23
	.loc	7 36 34
	LOAD	$4, $27, 0
	.loc	7 37 34
	LOAD	$f1, $6, 0
	.loc	7 35 81
	sub_s	$9, $10, $3
	.loc	7 36 85
	sub_s	$10, $11, $f15
	.loc	7 35 35
	sub_s	$5, $24, $3
	.loc	7 37 85
	sub_s	$15, $13, $f8
	.loc	7 35 92
	mul_s	$9, $9, $f22
	.loc	7 36 39
	sub_s	$f5, $4, $f15
	.loc	7 36 96
	mul_s	$10, $10, $f20
	.loc	7 37 39
	sub_s	$f7, $f1, $f8
	.loc	7 35 46
	mul_s	$f1, $5, $f22
	.loc	7 37 96
	mul_s	$11, $15, $f21
	FPMIN	$13, $9, $f12
	.loc	7 36 50
	mul_s	$f5, $f5, $f20
	.loc	5 8 16
	FPMIN	$13, $10, $13
	.loc	7 37 50
	mul_s	$f7, $f7, $f21
	FPMAX	$f9, $f1, $f18
	.loc	5 8 16
	FPMIN	$14, $11, $13
	FPMAX	$f5, $f5, $f9
	mul_s	$14, $14, $f17
	FPMAX	$10, $f7, $f5
	.loc	7 41 23
	c_ole_s	$10, $14
	bc1t	.trax_main.18.d
	c_olt_s	$10, $f31
.trax_main.17:
	j	.trax_main.19
	move	$10, $f12
.trax_main.18:
	c_olt_s	$10, $f31
.trax_main.18.d:
	movf	$10, $f12, $fcc0
	c_ole_s	$zero, $14
	movf	$10, $f12, $fcc0
.trax_main.19:
	addiu	$9, $8, 1
	sll	$4, $9, 3
	.loc	8 37 61
	addu	$11, $2, $4
	.loc	7 35 75
	addu	$13, $11, $f27
	.loc	7 36 79
	addu	$14, $11, $f28
	.loc	7 35 75
	LOAD	$13, $13, 0
	.loc	7 35 29
	addu	$24, $11, $f26
	.loc	7 37 79
	addu	$15, $11, $f29
	.loc	7 36 79
	LOAD	$14, $14, 0
	.loc	7 36 34
	addu	$4, $11, $f24
	.loc	7 35 29
	LOAD	$27, $24, 0
	.loc	7 37 79
	LOAD	$15, $15, 0
	.loc	7 37 34
	addu	$f5, $11, $f23
	.loc	7 36 34
	LOAD	$f1, $4, 0
	.loc	7 37 34
	LOAD	$f5, $f5, 0
	.loc	7 35 81
	sub_s	$11, $13, $3
	.loc	7 36 85
	sub_s	$13, $14, $f15
	.loc	7 35 35
	sub_s	$6, $27, $3
	.loc	7 37 85
	sub_s	$24, $15, $f8
	.loc	7 35 92
	mul_s	$11, $11, $f22
	.loc	7 36 39
	sub_s	$f7, $f1, $f15
	.loc	7 36 96
	mul_s	$13, $13, $f20
	.loc	7 37 39
	sub_s	$f16, $f5, $f8
	.loc	7 35 46
	mul_s	$f5, $6, $f22
	.loc	7 37 96
	mul_s	$14, $24, $f21
	FPMIN	$11, $11, $f12
	.loc	7 36 50
	mul_s	$f7, $f7, $f20
	.loc	5 8 16
	FPMIN	$11, $13, $11
	.loc	7 37 50
	mul_s	$f9, $f16, $f21
	FPMAX	$f16, $f5, $f18
	.loc	5 8 16
	FPMIN	$11, $14, $11
	FPMAX	$f16, $f7, $f16
	mul_s	$13, $11, $f17
	FPMAX	$11, $f9, $f16
	.loc	7 41 23
	c_ole_s	$11, $13
	bc1t	.trax_main.21.d
	c_olt_s	$11, $f31
.trax_main.20:
	j	.trax_main.22
	move	$11, $f12
.trax_main.21:
	c_olt_s	$11, $f31
.trax_main.21.d:
	movf	$11, $f12, $fcc0
	c_ole_s	$zero, $13
	movf	$11, $f12, $fcc0
.trax_main.22:
	.loc	5 8 16
	c_olt_s	$10, $f12
	bc1f	.trax_main.27
	c_olt_s	$11, $f12
.trax_main.24:
	bc1f	.trax_main.27
	c_ole_s	$10, $11
.trax_main.26:
	sll	$1, $f6, 2
	move	$4, $8
	movt	$4, $9, $fcc0
	.loc	8 41 28
	addu	$5, $f2, $1
	sw	$4, 0($5)
	movt	$10, $11, $fcc0
	.loc	8 42 25
	addu	$5, $f4, $1
	sw	$10, 0($5)
	movt	$9, $8, $fcc0
	.loc	8 44 24
	j	.trax_main.15
	addiu	$f6, $f6, 1
.trax_main.27:
	.loc	5 8 16
	c_olt_s	$10, $f12
	bc1f	.trax_main.29.d
	c_olt_s	$11, $f12
.trax_main.28:
	j	.trax_main.15
	move	$9, $8
.trax_main.29:
	c_olt_s	$11, $f12
.trax_main.29.d:
	bc1t	.trax_main.15
	nop
	j	.trax_main.51
	nop
.trax_main.32:
	.loc	6 116 25
	blez	$8, .trax_main.51
	.loc	8 34 27
	LOAD	$11, $13, 7
.trax_main.33:
	move	$9, $f11
.trax_main.35:
	.loc	4 60 63
	LOAD	$26, $11, 0
	.loc	4 60 95
	LOAD	$10, $11, 8
	LOAD	$25, $11, 2
	.loc	4 60 79
	LOAD	$14, $11, 7
	LOAD	$1, $11, 1
	.loc	4 60 63
	LOAD	$15, $11, 6
	LOAD	$13, $11, 3
	.loc	4 22 104
	sub_s	$10, $10, $25
	.loc	4 22 93
	sub_s	$14, $14, $1
	.loc	4 60 79
	LOAD	$24, $11, 4
	.loc	4 22 82
	sub_s	$15, $15, $26
	.loc	4 30 21
	mul_s	$27, $fp, $10
	.loc	4 30 33
	mul_s	$5, $f25, $14
	.loc	4 30 44
	mul_s	$6, $f25, $15
	.loc	4 30 56
	mul_s	$f1, $23, $10
	.loc	4 60 95
	LOAD	$4, $11, 5
	.loc	4 22 82
	sub_s	$20, $13, $26
	.loc	4 30 33
	sub_s	$5, $27, $5
	.loc	4 22 93
	sub_s	$27, $24, $1
	.loc	4 30 56
	sub_s	$6, $6, $f1
	.loc	4 30 67
	mul_s	$13, $23, $14
	.loc	4 30 79
	mul_s	$f1, $fp, $15
	.loc	4 26 73
	mul_s	$24, $20, $5
	.loc	4 26 85
	mul_s	$f5, $27, $6
	.loc	4 22 104
	sub_s	$4, $4, $25
	.loc	4 30 79
	sub_s	$f1, $13, $f1
	.loc	4 26 85
	add_s	$13, $24, $f5
	.loc	4 26 97
	mul_s	$24, $4, $f1
	add_s	$13, $13, $24
	.loc	6 97 15
	and_m	$24, $13, $f14
	.loc	6 18 26
	c_olt_s	$24, $f13
	bc1f	.trax_main.37.d
	FPINV	$24, $13
.trax_main.36:
	j	.trax_main.46
	move	$10, $f12
.trax_main.37:
	FPINV	$24, $13
.trax_main.37.d:
	.loc	4 22 82
	sub_s	$26, $3, $26
	.loc	4 22 93
	sub_s	$1, $f15, $1
	.loc	4 26 73
	mul_s	$5, $26, $5
	.loc	4 26 85
	mul_s	$6, $1, $6
	.loc	4 22 104
	sub_s	$13, $f8, $25
	.loc	4 26 85
	add_s	$25, $5, $6
	.loc	4 26 97
	mul_s	$5, $13, $f1
	add_s	$25, $25, $5
	.loc	6 101 32
	mul_s	$25, $25, $24
	.loc	6 102 13
	c_olt_s	$25, $zero
	bc1f	.trax_main.39.d
	.loc	6 102 25
	c_olt_s	$f3, $25
.trax_main.38:
	.loc	6 102 13
	j	.trax_main.46
	move	$10, $f12
.trax_main.39:
	.loc	6 102 25
	c_olt_s	$f3, $25
.trax_main.39.d:
	bc1f	.trax_main.41.d
	.loc	4 30 21
	mul_s	$5, $1, $4
.trax_main.40:
	.loc	6 102 25
	j	.trax_main.46
	move	$10, $f12
.trax_main.41:
	.loc	4 30 21
	mul_s	$5, $1, $4
.trax_main.41.d:
	.loc	4 30 33
	mul_s	$6, $13, $27
	.loc	4 30 44
	mul_s	$f1, $13, $20
	.loc	4 30 56
	mul_s	$f5, $26, $4
	.loc	4 30 33
	sub_s	$4, $5, $6
	.loc	4 30 56
	sub_s	$5, $f1, $f5
	.loc	4 30 67
	mul_s	$13, $26, $27
	.loc	4 30 79
	mul_s	$26, $1, $20
	.loc	4 26 73
	mul_s	$27, $23, $4
	.loc	4 26 85
	mul_s	$6, $fp, $5
	.loc	4 30 79
	sub_s	$13, $13, $26
	.loc	4 26 85
	add_s	$26, $27, $6
	.loc	4 26 97
	mul_s	$27, $f25, $13
	add_s	$26, $26, $27
	.loc	6 105 35
	mul_s	$26, $26, $24
	.loc	6 106 13
	c_olt_s	$26, $zero
	bc1f	.trax_main.43.d
	.loc	6 106 25
	add_s	$25, $25, $26
.trax_main.42:
	.loc	6 106 13
	j	.trax_main.46
	move	$10, $f12
.trax_main.43:
	.loc	6 106 25
	add_s	$25, $25, $26
.trax_main.43.d:
	.loc	6 106 29
	c_olt_s	$f3, $25
	bc1f	.trax_main.45.d
	.loc	4 26 73
	mul_s	$15, $15, $4
.trax_main.44:
	.loc	6 106 29
	j	.trax_main.46
	move	$10, $f12
.trax_main.45:
	.loc	4 26 73
	mul_s	$15, $15, $4
.trax_main.45.d:
	.loc	4 26 85
	mul_s	$25, $14, $5
	.loc	4 26 97
	mul_s	$13, $10, $13
	.loc	4 26 85
	add_s	$14, $15, $25
	.loc	4 26 97
	add_s	$13, $14, $13
	.loc	6 108 32
	mul_s	$13, $13, $24
	c_olt_s	$13, $f31
	move	$10, $f12
	movt	$10, $13, $fcc0
	c_olt_s	$zero, $13
	movf	$10, $f12, $fcc0
.trax_main.46:
	c_olt_s	$10, $f31
	addiu	$9, $9, 1
	FPMIN	$f31, $10, $f31
	movt	$22, $11, $fcc0
	.loc	6 116 25
	bne	$9, $8, .trax_main.35
	addiu	$11, $11, 11
.trax_main.51:
	.loc	8 60 23
	beqz	$f6, .trax_main.56
	addiu	$f6, $f6, -1
.trax_main.53:
	sll	$f16, $f6, 2
	.loc	8 63 25
	addu	$8, $f4, $f16
	lw	$8, 0($8)
	.loc	8 63 31
	c_olt_s	$8, $f31
	bc1f	.trax_main.51
	.loc	8 66 27
	addu	$f16, $f2, $f16
.trax_main.55:
	j	.trax_main.15
	lw	$9, 0($f16)
.trax_main.56:
	.loc	1 19 22
	bgez	$22, .trax_main.58
	nop
.trax_main.57:
	lw	$8, 12($sp)
	lw	$9, 8($sp)
	lw	$10, 4($sp)
	lw	$4, 28($sp)
	move	$f1, $f30
	lw	$f2, 36($sp)
	lw	$f4, 32($sp)
	j	.trax_main.114
	lw	$f16, 16($sp)
.trax_main.58:
	.loc	4 60 79
	LOAD	$8, $22, 4
	LOAD	$9, $22, 1
	.loc	4 60 95
	LOAD	$10, $22, 8
	LOAD	$11, $22, 2
	LOAD	$13, $22, 5
	.loc	4 60 79
	LOAD	$15, $22, 7
	.loc	4 60 63
	LOAD	$24, $22, 6
	LOAD	$25, $22, 0
	LOAD	$26, $22, 3
	.loc	4 22 93
	sub_s	$8, $8, $9
	.loc	4 22 104
	sub_s	$14, $10, $11
	sub_s	$11, $13, $11
	.loc	4 22 93
	sub_s	$10, $15, $9
	.loc	4 22 82
	sub_s	$13, $24, $25
	sub_s	$15, $26, $25
	.loc	4 30 21
	mul_s	$24, $8, $14
	.loc	4 30 33
	mul_s	$25, $11, $10
	.loc	4 30 44
	mul_s	$11, $11, $13
	.loc	4 30 56
	mul_s	$14, $15, $14
	.loc	4 30 33
	sub_s	$9, $24, $25
	.loc	4 30 56
	sub_s	$11, $11, $14
	.loc	4 30 67
	mul_s	$10, $15, $10
	.loc	4 30 79
	mul_s	$8, $8, $13
	.loc	4 26 73
	mul_s	$13, $9, $9
	.loc	4 26 85
	mul_s	$14, $11, $11
	.loc	4 30 79
	sub_s	$8, $10, $8
	.loc	4 26 85
	add_s	$10, $13, $14
	.loc	4 26 97
	mul_s	$13, $8, $8
	add_s	$10, $10, $13
	FPINVSQRT	$13, $10
	.loc	4 24 78
	mul_s	$10, $9, $13
	.loc	4 24 87
	mul_s	$9, $11, $13
	.loc	4 26 73
	mul_s	$11, $10, $23
	.loc	4 26 85
	mul_s	$14, $9, $fp
	.loc	4 24 96
	mul_s	$8, $8, $13
	.loc	4 26 85
	add_s	$11, $11, $14
	.loc	4 26 97
	mul_s	$13, $8, $f25
	add_s	$11, $11, $13
	.loc	3 25 98
	c_olt_s	$zero, $11
	bc1f	.trax_main.61.d
	.loc	4 36 27
	mul_s	$11, $23, $f31
.trax_main.60:
	.loc	4 25 62
	neg_s	$10, $10
	.loc	4 25 68
	neg_s	$9, $9
	.loc	4 25 74
	neg_s	$8, $8
.trax_main.61:
	.loc	4 36 27
	mul_s	$11, $23, $f31
.trax_main.61.d:
	.loc	4 36 42
	mul_s	$13, $fp, $f31
	.loc	4 36 27
	add_s	$f2, $3, $11
	.loc	4 36 42
	add_s	$f4, $f15, $13
	.loc	4 36 57
	mul_s	$11, $f25, $f31
	lw	$6, 24($sp)
	.loc	4 22 82
	sub_s	$13, $6, $f2
	lw	$f1, 20($sp)
	.loc	4 22 93
	sub_s	$14, $f1, $f4
	.loc	4 36 57
	add_s	$11, $f8, $11
	.loc	4 26 73
	mul_s	$24, $13, $13
	.loc	4 26 85
	mul_s	$25, $14, $14
	move	$f1, $f30
	.loc	4 22 104
	sub_s	$15, $f1, $11
	.loc	4 26 85
	add_s	$24, $24, $25
	.loc	4 26 97
	mul_s	$25, $15, $15
	add_s	$25, $24, $25
	FPINVSQRT	$24, $25
	.loc	4 24 78
	mul_s	$f28, $13, $24
	.loc	4 24 87
	mul_s	$f24, $14, $24
	.loc	4 26 73
	mul_s	$13, $10, $f28
	.loc	4 26 85
	mul_s	$14, $9, $f24
	.loc	4 24 96
	mul_s	$f20, $15, $24
	.loc	4 26 85
	add_s	$13, $13, $14
	.loc	4 26 97
	mul_s	$14, $8, $f20
	add_s	$fp, $13, $14
	.loc	9 60 16
	c_ole_s	$fp, $zero
	bc1f	.trax_main.63
	.loc	4 51 71
	FPSQRT	$23, $25
.trax_main.62:
	.loc	9 60 16
	j	.trax_main.113
	move	$fp, $f11
.trax_main.63:
	.loc	6 54 22
	and_m	$13, $f28, $f14
	.loc	6 54 43
	and_m	$14, $f24, $f14
	.loc	6 55 17
	c_olt_s	$14, $13
	bc1f	.trax_main.65.d
	.loc	6 54 64
	and_m	$15, $f20, $f14
.trax_main.64:
	and_m	$14, $f20, $f14
	c_olt_s	$14, $13
	move	$f16, $18
	.loc	6 55 28
	j	.trax_main.66
	movt	$f16, $f11, $fcc0
.trax_main.65:
	.loc	6 54 64
	and_m	$15, $f20, $f14
.trax_main.65.d:
	c_olt_s	$15, $14
	move	$f16, $18
	movt	$f16, $7, $fcc0
.trax_main.66:
	FPINV	$f21, $f20
	FPINV	$f22, $f24
	FPINV	$f23, $f28
	.loc	3 34 29
	and_m	$13, $f2, $f14
	.loc	3 34 41
	and_m	$14, $f4, $f14
	FPMAX	$13, $13, $14
	.loc	3 34 54
	and_m	$14, $11, $f14
	FPMAX	$13, $13, $14
	mul_s	$13, $13, $17
	c_olt_s	$f21, $zero
	move	$f25, $18
	movt	$f25, $16, $fcc0
	c_olt_s	$f22, $zero
	move	$f26, $7
	movt	$f26, $f19, $fcc0
	c_olt_s	$f23, $zero
	move	$f27, $f11
	movt	$f27, $f10, $fcc0
	c_olt_s	$f21, $zero
	move	$24, $f11
	movt	$24, $f10, $fcc0
	c_olt_s	$f22, $zero
	add_s	$14, $13, $17
	move	$13, $f11
	movt	$13, $f10, $fcc0
	subu	$f29, $f10, $f27
	subu	$f30, $f19, $13
	.loc	7 35 75
	addu	$13, $2, $f29
	.loc	4 36 27
	mul_s	$15, $10, $14
	subu	$f31, $16, $24
	.loc	7 36 79
	addu	$24, $2, $f30
	.loc	7 35 75
	LOAD	$10, $13, 0
	.loc	4 36 42
	mul_s	$f5, $9, $14
	.loc	7 35 29
	addu	$4, $2, $f27
	.loc	7 37 79
	addu	$13, $2, $f31
	.loc	7 36 79
	LOAD	$9, $24, 0
	.loc	4 36 57
	mul_s	$f7, $8, $14
	.loc	7 36 34
	addu	$f6, $2, $f26
	.loc	7 35 29
	LOAD	$4, $4, 0
	.loc	4 36 27
	add_s	$f2, $f2, $15
	.loc	7 37 79
	LOAD	$15, $13, 0
	.loc	7 37 34
	addu	$8, $2, $f25
	.loc	7 36 34
	LOAD	$f9, $f6, 0
	.loc	4 36 42
	add_s	$f4, $f4, $f5
	.loc	7 37 34
	LOAD	$f16, $8, 0
	.loc	4 36 57
	add_s	$f6, $11, $f7
	.loc	7 35 81
	sub_s	$13, $10, $f2
	.loc	7 36 85
	sub_s	$24, $9, $f4
	.loc	7 35 35
	sub_s	$f5, $4, $f2
	.loc	7 37 85
	sub_s	$4, $15, $f6
	.loc	7 35 92
	mul_s	$15, $13, $f23
	.loc	7 36 39
	sub_s	$9, $f9, $f4
	.loc	7 36 96
	mul_s	$24, $24, $f22
	.loc	7 37 39
	sub_s	$8, $f16, $f6
	.loc	7 35 46
	mul_s	$f16, $f5, $f23
	.loc	7 37 96
	mul_s	$25, $4, $f21
	FPMIN	$1, $15, $f12
	.loc	7 36 50
	mul_s	$9, $9, $f22
	.loc	5 8 16
	FPMIN	$1, $24, $1
	.loc	7 37 50
	mul_s	$8, $8, $f21
	FPMAX	$f16, $f16, $f18
	.loc	5 8 16
	FPMIN	$4, $25, $1
	FPMAX	$f16, $9, $f16
	mul_s	$4, $4, $f17
	FPMAX	$8, $8, $f16
	.loc	7 41 23
	c_ole_s	$8, $4
	bc1t	.trax_main.68.d
	c_olt_s	$8, $23
.trax_main.67:
	j	.trax_main.69
	move	$8, $f12
.trax_main.68:
	c_olt_s	$8, $23
.trax_main.68.d:
	movf	$8, $f12, $fcc0
	c_ole_s	$zero, $4
	movf	$8, $f12, $fcc0
.trax_main.69:
	.loc	5 8 16
	c_ole_s	$f12, $8
	bc1f	.trax_main.71
	.loc	8 88 39
	addiu	$20, $sp, 604
.trax_main.70:
	.loc	5 8 16
	j	.trax_main.112
	move	$11, $f11
.trax_main.71:
	move	$8, $f11
	move	$10, $f11
.trax_main.72:
	sll	$f5, $10, 3
	.loc	8 81 30
	addu	$9, $2, $f5
	.loc	8 82 27
	LOAD	$11, $9, 6
	.loc	8 84 21
	bgez	$11, .trax_main.90
	nop
.trax_main.73:
	LOAD	$11, $9, 7
	sll	$f9, $11, 3
	.loc	8 85 51
	addu	$15, $2, $f9
	.loc	7 35 75
	addu	$24, $15, $f29
	.loc	7 36 79
	addu	$1, $15, $f30
	.loc	7 35 75
	LOAD	$24, $24, 0
	.loc	7 35 29
	addu	$f7, $15, $f27
	.loc	7 37 79
	addu	$f5, $15, $f31
	.loc	7 36 79
	LOAD	$4, $1, 0
	.loc	7 36 34
	addu	$f16, $15, $f26
	.loc	7 35 29
	LOAD	$f9, $f7, 0
	.loc	7 37 79
	LOAD	$f5, $f5, 0
	.loc	7 37 34
	addu	$9, $15, $f25
	.loc	7 36 34
	LOAD	$f16, $f16, 0
	.loc	7 37 34
	LOAD	$9, $9, 0
	.loc	7 35 81
	sub_s	$10, $24, $f2
	.loc	7 36 85
	sub_s	$f7, $4, $f4
	.loc	7 35 35
	sub_s	$13, $f9, $f2
	.loc	7 37 85
	sub_s	$f9, $f5, $f6
	.loc	7 35 92
	mul_s	$f5, $10, $f23
	.loc	7 36 39
	sub_s	$10, $f16, $f4
	.loc	7 36 96
	mul_s	$f7, $f7, $f22
	.loc	7 37 39
	sub_s	$9, $9, $f6
	.loc	7 35 46
	mul_s	$13, $13, $f23
	.loc	7 37 96
	mul_s	$f9, $f9, $f21
	FPMIN	$f16, $f5, $f12
	.loc	7 36 50
	mul_s	$10, $10, $f22
	.loc	5 8 16
	FPMIN	$f7, $f7, $f16
	.loc	7 37 50
	mul_s	$9, $9, $f21
	FPMAX	$13, $13, $f18
	.loc	5 8 16
	FPMIN	$f7, $f9, $f7
	FPMAX	$10, $10, $13
	mul_s	$f7, $f7, $f17
	FPMAX	$9, $9, $10
	.loc	7 41 23
	c_ole_s	$9, $f7
	bc1t	.trax_main.75.d
	c_olt_s	$9, $23
.trax_main.74:
	j	.trax_main.76
	move	$9, $f12
.trax_main.75:
	c_olt_s	$9, $23
.trax_main.75.d:
	movf	$9, $f12, $fcc0
	c_ole_s	$zero, $f7
	movf	$9, $f12, $fcc0
.trax_main.76:
	addiu	$10, $11, 1
	sll	$f16, $10, 3
	.loc	8 86 60
	addu	$13, $2, $f16
	.loc	7 35 75
	addu	$14, $13, $f29
	.loc	7 36 79
	addu	$26, $13, $f30
	.loc	7 35 75
	LOAD	$14, $14, 0
	.loc	7 35 29
	addu	$f9, $13, $f27
	.loc	7 37 79
	addu	$f5, $13, $f31
	.loc	7 36 79
	LOAD	$4, $26, 0
	.loc	7 36 34
	addu	$15, $13, $f26
	.loc	7 35 29
	LOAD	$f16, $f9, 0
	.loc	7 37 79
	LOAD	$f5, $f5, 0
	.loc	7 37 34
	addu	$13, $13, $f25
	.loc	7 36 34
	LOAD	$15, $15, 0
	.loc	7 37 34
	LOAD	$13, $13, 0
	.loc	7 35 81
	sub_s	$1, $14, $f2
	.loc	7 36 85
	sub_s	$f9, $4, $f4
	.loc	7 35 35
	sub_s	$24, $f16, $f2
	.loc	7 37 85
	sub_s	$f7, $f5, $f6
	.loc	7 35 92
	mul_s	$4, $1, $f23
	.loc	7 36 39
	sub_s	$14, $15, $f4
	.loc	7 36 96
	mul_s	$f5, $f9, $f22
	.loc	7 37 39
	sub_s	$13, $13, $f6
	.loc	7 35 46
	mul_s	$15, $24, $f23
	.loc	7 37 96
	mul_s	$f7, $f7, $f21
	FPMIN	$f9, $4, $f12
	.loc	7 36 50
	mul_s	$14, $14, $f22
	.loc	5 8 16
	FPMIN	$f5, $f5, $f9
	.loc	7 37 50
	mul_s	$13, $13, $f21
	FPMAX	$15, $15, $f18
	.loc	5 8 16
	FPMIN	$f5, $f7, $f5
	FPMAX	$14, $14, $15
	mul_s	$f5, $f5, $f17
	FPMAX	$13, $13, $14
	.loc	7 41 23
	c_ole_s	$13, $f5
	bc1t	.trax_main.78.d
	c_olt_s	$13, $23
.trax_main.77:
	j	.trax_main.79
	move	$13, $f12
.trax_main.78:
	c_olt_s	$13, $23
.trax_main.78.d:
	movf	$13, $f12, $fcc0
	c_ole_s	$zero, $f5
	movf	$13, $f12, $fcc0
.trax_main.79:
	.loc	8 87 17
	c_olt_s	$9, $f12
	bc1f	.trax_main.84
	.loc	8 87 23
	c_olt_s	$13, $f12
.trax_main.81:
	bc1f	.trax_main.84
	sll	$f16, $8, 2
.trax_main.83:
	.loc	8 88 23
	addu	$f16, $20, $f16
	sw	$10, 0($f16)
	addiu	$8, $8, 1
	.loc	8 89 24
	j	.trax_main.72
	move	$10, $11
.trax_main.84:
	.loc	8 92 17
	c_olt_s	$9, $f12
	bc1t	.trax_main.89
	.loc	8 92 23
	c_olt_s	$13, $f12
.trax_main.86:
	bc1f	.trax_main.109
	nop
.trax_main.89:
	c_olt_s	$9, $f12
	.loc	8 93 24
	j	.trax_main.72
	movt	$10, $11, $fcc0
.trax_main.90:
	.loc	8 97 33
	blez	$11, .trax_main.109
	.loc	8 83 27
	LOAD	$9, $9, 7
.trax_main.91:
	move	$10, $f11
.trax_main.93:
	.loc	4 60 63
	LOAD	$1, $9, 0
	.loc	4 60 95
	LOAD	$14, $9, 8
	LOAD	$26, $9, 2
	.loc	4 60 79
	LOAD	$15, $9, 7
	LOAD	$f5, $9, 1
	.loc	4 60 63
	LOAD	$24, $9, 6
	LOAD	$13, $9, 3
	.loc	4 22 104
	sub_s	$14, $14, $26
	.loc	4 22 93
	sub_s	$15, $15, $f5
	.loc	4 60 79
	LOAD	$25, $9, 4
	.loc	4 22 82
	sub_s	$24, $24, $1
	.loc	4 30 21
	mul_s	$4, $f24, $14
	.loc	4 30 33
	mul_s	$f16, $f20, $15
	.loc	4 30 44
	mul_s	$f9, $f20, $24
	.loc	4 30 56
	mul_s	$5, $f28, $14
	.loc	4 60 95
	LOAD	$f7, $9, 5
	.loc	4 22 82
	sub_s	$27, $13, $1
	.loc	4 30 33
	sub_s	$f16, $4, $f16
	.loc	4 22 93
	sub_s	$4, $25, $f5
	.loc	4 30 56
	sub_s	$f9, $f9, $5
	.loc	4 30 67
	mul_s	$13, $f28, $15
	.loc	4 30 79
	mul_s	$5, $f24, $24
	.loc	4 26 73
	mul_s	$25, $27, $f16
	.loc	4 26 85
	mul_s	$6, $4, $f9
	.loc	4 22 104
	sub_s	$f7, $f7, $26
	.loc	4 30 79
	sub_s	$13, $13, $5
	.loc	4 26 85
	add_s	$25, $25, $6
	.loc	4 26 97
	mul_s	$5, $f7, $13
	add_s	$25, $25, $5
	.loc	6 97 15
	and_m	$5, $25, $f14
	.loc	6 18 26
	c_olt_s	$5, $f13
	bc1f	.trax_main.95.d
	FPINV	$25, $25
.trax_main.94:
	j	.trax_main.104
	move	$13, $f12
.trax_main.95:
	FPINV	$25, $25
.trax_main.95.d:
	.loc	4 22 82
	sub_s	$1, $f2, $1
	.loc	4 22 93
	sub_s	$f5, $f4, $f5
	.loc	4 26 73
	mul_s	$5, $1, $f16
	.loc	4 26 85
	mul_s	$6, $f5, $f9
	.loc	4 22 104
	sub_s	$f9, $f6, $26
	.loc	4 26 85
	add_s	$26, $5, $6
	.loc	4 26 97
	mul_s	$13, $f9, $13
	add_s	$13, $26, $13
	.loc	6 101 32
	mul_s	$26, $13, $25
	.loc	6 102 13
	c_olt_s	$26, $zero
	bc1f	.trax_main.97
	move	$13, $f12
.trax_main.96:
	j	.trax_main.104.d
	.loc	5 8 16
	c_olt_s	$13, $f12
.trax_main.97:
	.loc	6 102 25
	c_olt_s	$f3, $26
	bc1f	.trax_main.99
	move	$13, $f12
.trax_main.98:
	j	.trax_main.104
	nop
.trax_main.99:
	.loc	4 30 21
	mul_s	$13, $f5, $f7
	.loc	4 30 33
	mul_s	$5, $f9, $4
	.loc	4 30 44
	mul_s	$6, $f9, $27
	.loc	4 30 56
	mul_s	$f7, $1, $f7
	.loc	4 30 33
	sub_s	$f16, $13, $5
	.loc	4 30 56
	sub_s	$f7, $6, $f7
	.loc	4 30 67
	mul_s	$13, $1, $4
	.loc	4 30 79
	mul_s	$1, $f5, $27
	.loc	4 26 73
	mul_s	$27, $f28, $f16
	.loc	4 26 85
	mul_s	$4, $f24, $f7
	.loc	4 30 79
	sub_s	$13, $13, $1
	.loc	4 26 85
	add_s	$27, $27, $4
	.loc	4 26 97
	mul_s	$1, $f20, $13
	add_s	$27, $27, $1
	.loc	6 105 35
	mul_s	$27, $27, $25
	.loc	6 106 13
	c_olt_s	$27, $zero
	bc1f	.trax_main.101.d
	.loc	6 106 25
	add_s	$26, $26, $27
.trax_main.100:
	.loc	6 106 13
	j	.trax_main.104
	move	$13, $f12
.trax_main.101:
	.loc	6 106 25
	add_s	$26, $26, $27
.trax_main.101.d:
	.loc	6 106 29
	c_olt_s	$f3, $26
	bc1f	.trax_main.103.d
	.loc	4 26 73
	mul_s	$24, $24, $f16
.trax_main.102:
	.loc	6 106 29
	j	.trax_main.104
	move	$13, $f12
.trax_main.103:
	.loc	4 26 73
	mul_s	$24, $24, $f16
.trax_main.103.d:
	.loc	4 26 85
	mul_s	$15, $15, $f7
	.loc	4 26 97
	mul_s	$13, $14, $13
	.loc	4 26 85
	add_s	$14, $24, $15
	.loc	4 26 97
	add_s	$13, $14, $13
	.loc	6 108 32
	mul_s	$14, $13, $25
	c_olt_s	$14, $23
	move	$13, $f12
	movt	$13, $14, $fcc0
	c_olt_s	$zero, $14
	movf	$13, $f12, $fcc0
.trax_main.104:
	.loc	5 8 16
	c_olt_s	$13, $f12
.trax_main.104.d:
	bc1f	.trax_main.106.d
	addiu	$10, $10, 1
.trax_main.105:
	j	.trax_main.112
	move	$11, $7
.trax_main.106:
	addiu	$10, $10, 1
.trax_main.106.d:
	.loc	8 97 33
	bne	$10, $11, .trax_main.93
	addiu	$9, $9, 11
.trax_main.109:
	.loc	8 102 19
	bnez	$8, .trax_main.111
	move	$11, $f11
.trax_main.110:
	j	.trax_main.112
	nop
.trax_main.111:
	.loc	8 104 22
	addiu	$8, $8, -1
	sll	$f16, $8, 2
	addu	$f16, $20, $f16
	j	.trax_main.72
	lw	$10, 0($f16)
.trax_main.112:
	movn	$fp, $f11, $11
.trax_main.113:
	.loc	6 33 54
	LOAD	$8, $22, 10
	lw	$9, 8($sp)
	mul_s	$11, $9, $fp
	lw	$f16, 16($sp)
	mul	$10, $8, $f16
	lw	$8, 12($sp)
	.loc	3 18 90
	addu	$10, $8, $10
	.loc	4 60 63
	LOAD	$13, $10, 4
	.loc	4 60 79
	LOAD	$14, $10, 5
	.loc	4 60 95
	LOAD	$15, $10, 6
	lw	$10, 4($sp)
	add_s	$11, $10, $11
	.loc	4 24 78
	mul_s	$4, $13, $11
	.loc	4 24 87
	mul_s	$f4, $14, $11
	.loc	4 24 96
	mul_s	$f2, $15, $11
.trax_main.114:
	FPMIN	$11, $4, $f3
	mul	$13, $12, $f10
	FPMAX	$12, $11, $zero
	lw	$f7, 0($sp)
	.loc	4 65 22
	addu	$11, $f7, $13
	FPMIN	$13, $f4, $f3
	.loc	4 66 20
	STORE	$11, $12, 0
	FPMAX	$12, $13, $zero
	FPMIN	$13, $f2, $f3
	.loc	4 67 20
	STORE	$11, $12, 1
	FPMAX	$12, $13, $zero
	.loc	4 68 20
	STORE	$11, $12, 2
	.loc	1 15 69
	ATOMIC_INC	$12, $zero
	.loc	1 15 47
	slt	$11, $12, $f0
	beqz	$11, .trax_main.117
	nop
.trax_main.115:
	sw	$f16, 16($sp)
	sw	$8, 12($sp)
	sw	$9, 8($sp)
	sw	$10, 4($sp)
	sw	$f7, 0($sp)
	move	$f30, $f1
	j	.trax_main.3
	lw	$8, 88($sp)
.trax_main.117:
	jr	$ra
	addiu	$sp, $sp, 864
.TRaX_INIT:
