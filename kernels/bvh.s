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
	ATOMIC_INC	$9, $zero
	.loc	2 91 50
	LOAD	$5, $zero, 10
	.loc	3 22 67
	LOAD	$4, $zero, 11
	.loc	2 92 49
	LOAD	$6, $zero, 12
	.loc	2 84 48
	LOAD	$2, $zero, 1
	.loc	2 85 48
	LOAD	$f1, $zero, 4
	.loc	4 60 63
	LOAD	$24, $5, 12
	sw	$24, 80($sp)
	LOAD	$26, $5, 15
	sw	$26, 84($sp)
	.loc	2 86 53
	LOAD	$3, $zero, 2
	sw	$3, 88($sp)
	.loc	4 60 63
	LOAD	$10, $5, 18
	sw	$10, 72($sp)
	.loc	2 87 53
	LOAD	$13, $zero, 5
	sw	$13, 76($sp)
	.loc	4 60 79
	LOAD	$11, $5, 13
	sw	$11, 64($sp)
	LOAD	$13, $5, 16
	sw	$13, 68($sp)
	LOAD	$14, $5, 19
	sw	$14, 60($sp)
	.loc	4 60 95
	LOAD	$14, $5, 14
	sw	$14, 52($sp)
	LOAD	$25, $5, 17
	sw	$25, 56($sp)
	LOAD	$3, $5, 20
	sw	$3, 48($sp)
	.loc	2 89 47
	LOAD	$27, $zero, 8
	.loc	4 60 95
	LOAD	$f8, $5, 2
	.loc	4 60 79
	LOAD	$f15, $5, 1
	.loc	4 60 63
	LOAD	$1, $5, 0
	LOAD	$f4, $4, 0
	sw	$f4, 32($sp)
	.loc	4 60 79
	LOAD	$f6, $4, 1
	sw	$f6, 36($sp)
	.loc	4 60 95
	LOAD	$19, $4, 2
	sw	$19, 40($sp)
	.loc	4 60 63
	LOAD	$5, $6, 0
	sw	$5, 28($sp)
	.loc	4 60 79
	LOAD	$f9, $6, 1
	sw	$f9, 24($sp)
	.loc	4 60 95
	LOAD	$14, $6, 2
	sw	$14, 20($sp)
	.loc	2 90 53
	LOAD	$f9, $zero, 9
	sw	$f9, 12($sp)
	.loc	2 88 55
	LOAD	$f7, $zero, 7
	sw	$f7, 0($sp)
	.loc	5 8 16
	LOADIMM	$7, 1
	.loc	1 15 47
	mul	$f0, $2, $f1
	sw	$2, 92($sp)
	LOADIMM	$f3, 1065353216
	LOADIMM	$f10, 3
	LOADIMM	$8, 1045220557
	sw	$8, 4($sp)
	LOADIMM	$24, 1061997773
	sw	$24, 8($sp)
	LOADIMM	$2, 25
	sw	$2, 16($sp)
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
	slt	$8, $9, $f0
	LOADIMM	$20, 1073741824
	.loc	5 25 14
	negu	$f5, $7
	sw	$f5, 44($sp)
	.loc	1 15 47
	beqz	$8, .trax_main.123
	LOADIMM	$fp, 1056964608
.trax_main.1:
	lw	$10, 92($sp)
.trax_main.3:
	.loc	1 16 46
	div	$zero, $9, $10
	sw	$10, 92($sp)
	mfhi	$8
	.loc	5 51 24
	cvt_s_w	$8, $8
	.loc	1 16 58
	mflo	$10
	add_s	$8, $8, $fp
	.loc	5 52 24
	cvt_s_w	$10, $10
	mul_s	$8, $8, $20
	add_s	$11, $10, $fp
	lw	$4, 88($sp)
	.loc	5 51 43
	mul_s	$10, $8, $4
	mul_s	$8, $11, $20
	sub_s	$10, $10, $f3
	lw	$13, 76($sp)
	.loc	5 52 43
	mul_s	$8, $8, $13
	lw	$26, 84($sp)
	.loc	4 24 78
	mul_s	$11, $26, $10
	sub_s	$8, $8, $f3
	lw	$12, 68($sp)
	.loc	4 24 87
	mul_s	$13, $12, $10
	lw	$24, 80($sp)
	.loc	4 21 82
	add_s	$11, $24, $11
	lw	$f16, 72($sp)
	.loc	4 24 78
	mul_s	$12, $f16, $8
	lw	$14, 64($sp)
	.loc	4 21 93
	add_s	$13, $14, $13
	lw	$15, 60($sp)
	.loc	4 24 87
	mul_s	$14, $15, $8
	lw	$25, 56($sp)
	.loc	4 24 96
	mul_s	$10, $25, $10
	.loc	4 21 82
	add_s	$11, $11, $12
	.loc	4 21 93
	add_s	$12, $13, $14
	lw	$14, 52($sp)
	.loc	4 21 104
	add_s	$10, $14, $10
	lw	$3, 48($sp)
	.loc	4 24 96
	mul_s	$8, $3, $8
	.loc	4 26 73
	mul_s	$13, $11, $11
	.loc	4 26 85
	mul_s	$14, $12, $12
	.loc	4 21 104
	add_s	$8, $10, $8
	.loc	4 26 85
	add_s	$10, $13, $14
	.loc	4 26 97
	mul_s	$13, $8, $8
	add_s	$10, $10, $13
	FPINVSQRT	$10, $10
	.loc	4 24 78
	mul_s	$22, $11, $10
	.loc	4 24 87
	mul_s	$23, $12, $10
	.loc	6 54 22
	and_m	$11, $22, $f14
	.loc	6 54 43
	and_m	$12, $23, $f14
	.loc	6 55 17
	c_olt_s	$12, $11
	bc1f	.trax_main.5
	nop
.trax_main.4:
	mul_s	$12, $8, $10
	and_m	$12, $12, $f14
	c_olt_s	$12, $11
	move	$f16, $18
	.loc	6 55 28
	j	.trax_main.6
	movt	$f16, $f11, $fcc0
.trax_main.5:
	.loc	4 24 96
	mul_s	$11, $8, $10
	.loc	6 54 64
	and_m	$11, $11, $f14
	c_olt_s	$11, $12
	move	$f16, $18
	movt	$f16, $7, $fcc0
.trax_main.6:
	.loc	6 49 64
	bnez	$f16, .trax_main.8
	move	$11, $22
.trax_main.7:
	j	.trax_main.9.d
	addiu	$12, $f16, 1
.trax_main.8:
	mul_s	$11, $8, $10
	xori	$12, $f16, 1
	movz	$11, $23, $12
.trax_main.9:
	addiu	$12, $f16, 1
.trax_main.9.d:
	xori	$13, $f16, 2
	movz	$12, $f11, $13
	addiu	$13, $12, 1
	xori	$14, $12, 2
	movz	$13, $f11, $14
	c_olt_s	$11, $zero
	move	$14, $12
	movt	$14, $13, $fcc0
.trax_main.12:
	c_olt_s	$11, $zero
	movt	$13, $12, $fcc0
.trax_main.15:
	mul_s	$f20, $8, $10
	FPINV	$f21, $23
	FPINV	$f22, $f20
	FPINV	$f23, $22
	c_olt_s	$f22, $zero
	move	$f26, $18
	movt	$f26, $16, $fcc0
	c_olt_s	$f21, $zero
	move	$f24, $7
	movt	$f24, $f19, $fcc0
	c_olt_s	$f23, $zero
	move	$f27, $f11
	movt	$f27, $f10, $fcc0
	c_olt_s	$f22, $zero
	move	$10, $f11
	movt	$10, $f10, $fcc0
	c_olt_s	$f21, $zero
	move	$8, $f11
	movt	$8, $f10, $fcc0
	subu	$f28, $f10, $f27
	subu	$f29, $f19, $8
	.loc	7 35 75
	addu	$8, $27, $f28
	subu	$f30, $16, $10
	.loc	7 36 79
	addu	$11, $27, $f29
	.loc	7 35 75
	LOAD	$8, $8, 0
	.loc	7 35 29
	addu	$f1, $27, $f27
	.loc	7 37 79
	addu	$26, $27, $f30
	.loc	7 36 79
	LOAD	$14, $11, 0
	.loc	7 36 34
	addu	$f5, $27, $f24
	.loc	7 35 29
	LOAD	$f2, $f1, 0
	.loc	7 37 79
	LOAD	$2, $26, 0
	.loc	7 37 34
	addu	$f16, $27, $f26
	.loc	7 36 34
	LOAD	$f9, $f5, 0
	.loc	7 37 34
	LOAD	$f16, $f16, 0
	.loc	7 35 81
	sub_s	$25, $8, $1
	.loc	7 36 85
	sub_s	$3, $14, $f15
	.loc	7 35 35
	sub_s	$11, $f2, $1
	.loc	7 37 85
	sub_s	$f1, $2, $f8
	.loc	7 35 92
	mul_s	$2, $25, $f23
	.loc	7 36 39
	sub_s	$10, $f9, $f15
	.loc	7 36 96
	mul_s	$3, $3, $f21
	.loc	7 37 39
	sub_s	$8, $f16, $f8
	.loc	7 35 46
	mul_s	$f16, $11, $f23
	.loc	7 37 96
	mul_s	$4, $f1, $f22
	FPMIN	$6, $2, $f12
	.loc	7 36 50
	mul_s	$10, $10, $f21
	.loc	5 8 16
	FPMIN	$6, $3, $6
	.loc	7 37 50
	mul_s	$8, $8, $f22
	FPMAX	$11, $f16, $f18
	.loc	5 8 16
	FPMIN	$f1, $4, $6
	FPMAX	$10, $10, $11
	mul_s	$f1, $f1, $f17
	FPMAX	$f2, $8, $10
	.loc	7 41 23
	c_ole_s	$f2, $f1
	bc1t	.trax_main.17
	move	$8, $f12
.trax_main.16:
	j	.trax_main.18.d
	.loc	5 8 16
	c_ole_s	$f12, $8
.trax_main.17:
	FPMIN	$8, $f2, $f12
	c_ole_s	$zero, $f1
	movf	$8, $f12, $fcc0
.trax_main.18:
	c_ole_s	$f12, $8
.trax_main.18.d:
	bc1f	.trax_main.20.d
	.loc	8 41 57
	addiu	$f2, $sp, 96
.trax_main.19:
	lw	$21, 44($sp)
	.loc	5 8 16
	j	.trax_main.62
	move	$f25, $f12
.trax_main.20:
	.loc	8 41 57
	addiu	$f2, $sp, 96
.trax_main.20.d:
	.loc	8 42 47
	addiu	$f4, $sp, 352
	move	$8, $f11
	move	$f6, $f11
	lw	$21, 44($sp)
	move	$f25, $f12
.trax_main.21:
	sll	$f9, $8, 3
	.loc	8 32 30
	addu	$f1, $27, $f9
	.loc	8 33 27
	LOAD	$12, $f1, 6
	.loc	8 35 21
	bgez	$12, .trax_main.38
	nop
.trax_main.22:
	LOAD	$12, $f1, 7
	sll	$f5, $12, 3
	.loc	8 36 52
	addu	$11, $27, $f5
	.loc	7 35 75
	addu	$13, $11, $f28
	.loc	7 36 79
	addu	$24, $11, $f29
	.loc	7 35 75
	LOAD	$13, $13, 0
	.loc	7 35 29
	addu	$f5, $11, $f27
	.loc	7 37 79
	addu	$3, $11, $f30
	.loc	7 36 79
	LOAD	$2, $24, 0
	.loc	7 36 34
	addu	$f9, $11, $f24
	.loc	7 35 29
	LOAD	$f5, $f5, 0
	.loc	7 37 79
	LOAD	$6, $3, 0
	.loc	7 37 34
	addu	$f16, $11, $f26
	.loc	7 36 34
	LOAD	$8, $f9, 0
	.loc	7 37 34
	LOAD	$f16, $f16, 0
	.loc	7 35 81
	sub_s	$3, $13, $1
	.loc	7 36 85
	sub_s	$f1, $2, $f15
	.loc	7 35 35
	sub_s	$11, $f5, $1
	.loc	7 37 85
	sub_s	$f5, $6, $f8
	.loc	7 35 92
	mul_s	$5, $3, $f23
	.loc	7 36 39
	sub_s	$10, $8, $f15
	.loc	7 36 96
	mul_s	$6, $f1, $f21
	.loc	7 37 39
	sub_s	$8, $f16, $f8
	.loc	7 35 46
	mul_s	$f16, $11, $f23
	.loc	7 37 96
	mul_s	$f1, $f5, $f22
	FPMIN	$f5, $5, $f12
	.loc	7 36 50
	mul_s	$10, $10, $f21
	.loc	5 8 16
	FPMIN	$f5, $6, $f5
	.loc	7 37 50
	mul_s	$8, $8, $f22
	FPMAX	$11, $f16, $f18
	.loc	5 8 16
	FPMIN	$f5, $f1, $f5
	FPMAX	$10, $10, $11
	mul_s	$f5, $f5, $f17
	FPMAX	$10, $8, $10
	.loc	7 41 23
	c_ole_s	$10, $f5
	bc1t	.trax_main.24.d
	c_olt_s	$10, $f25
.trax_main.23:
	j	.trax_main.25
	move	$10, $f12
.trax_main.24:
	c_olt_s	$10, $f25
.trax_main.24.d:
	movf	$10, $f12, $fcc0
	c_ole_s	$zero, $f5
	movf	$10, $f12, $fcc0
.trax_main.25:
	addiu	$8, $12, 1
	sll	$f16, $8, 3
	.loc	8 37 61
	addu	$11, $27, $f16
	.loc	7 35 75
	addu	$13, $11, $f28
	.loc	7 36 79
	addu	$24, $11, $f29
	.loc	7 35 75
	LOAD	$13, $13, 0
	.loc	7 35 29
	addu	$f5, $11, $f27
	.loc	7 37 79
	addu	$5, $11, $f30
	.loc	7 36 79
	LOAD	$2, $24, 0
	.loc	7 36 34
	addu	$f16, $11, $f24
	.loc	7 35 29
	LOAD	$f9, $f5, 0
	.loc	7 37 79
	LOAD	$f1, $5, 0
	.loc	7 37 34
	addu	$11, $11, $f26
	.loc	7 36 34
	LOAD	$f16, $f16, 0
	.loc	7 37 34
	LOAD	$11, $11, 0
	.loc	7 35 81
	sub_s	$26, $13, $1
	.loc	7 36 85
	sub_s	$6, $2, $f15
	.loc	7 35 35
	sub_s	$14, $f9, $1
	.loc	7 37 85
	sub_s	$f5, $f1, $f8
	.loc	7 35 92
	mul_s	$2, $26, $f23
	.loc	7 36 39
	sub_s	$13, $f16, $f15
	.loc	7 36 96
	mul_s	$3, $6, $f21
	.loc	7 37 39
	sub_s	$11, $11, $f8
	.loc	7 35 46
	mul_s	$14, $14, $f23
	.loc	7 37 96
	mul_s	$4, $f5, $f22
	FPMIN	$f1, $2, $f12
	.loc	7 36 50
	mul_s	$13, $13, $f21
	.loc	5 8 16
	FPMIN	$f1, $3, $f1
	.loc	7 37 50
	mul_s	$11, $11, $f22
	FPMAX	$14, $14, $f18
	.loc	5 8 16
	FPMIN	$f1, $4, $f1
	FPMAX	$13, $13, $14
	mul_s	$f5, $f1, $f17
	FPMAX	$f1, $11, $13
	.loc	7 41 23
	c_ole_s	$f1, $f5
	bc1t	.trax_main.27.d
	c_olt_s	$f1, $f25
.trax_main.26:
	j	.trax_main.28
	move	$f1, $f12
.trax_main.27:
	c_olt_s	$f1, $f25
.trax_main.27.d:
	movf	$f1, $f12, $fcc0
	c_ole_s	$zero, $f5
	movf	$f1, $f12, $fcc0
.trax_main.28:
	.loc	5 8 16
	c_olt_s	$10, $f12
	bc1f	.trax_main.33
	c_olt_s	$f1, $f12
.trax_main.30:
	bc1f	.trax_main.33
	c_ole_s	$10, $f1
.trax_main.32:
	sll	$f9, $f6, 2
	move	$f16, $12
	movt	$f16, $8, $fcc0
	.loc	8 41 28
	addu	$11, $f2, $f9
	sw	$f16, 0($11)
	movt	$10, $f1, $fcc0
	.loc	8 42 25
	addu	$f16, $f4, $f9
	sw	$10, 0($f16)
	movt	$8, $12, $fcc0
	.loc	8 44 24
	j	.trax_main.21
	addiu	$f6, $f6, 1
.trax_main.33:
	.loc	5 8 16
	c_olt_s	$10, $f12
	bc1f	.trax_main.35.d
	c_olt_s	$f1, $f12
.trax_main.34:
	j	.trax_main.21
	move	$8, $12
.trax_main.35:
	c_olt_s	$f1, $f12
.trax_main.35.d:
	bc1t	.trax_main.21
	nop
	j	.trax_main.57
	nop
.trax_main.38:
	.loc	6 116 25
	blez	$12, .trax_main.57
	.loc	8 34 27
	LOAD	$f1, $f1, 7
.trax_main.39:
	move	$8, $f11
.trax_main.41:
	.loc	4 60 63
	LOAD	$14, $f1, 0
	.loc	4 60 95
	LOAD	$26, $f1, 8
	LOAD	$f5, $f1, 2
	.loc	4 60 79
	LOAD	$2, $f1, 7
	LOAD	$25, $f1, 1
	.loc	4 60 63
	LOAD	$24, $f1, 6
	LOAD	$4, $f1, 3
	.loc	4 22 104
	sub_s	$10, $26, $f5
	.loc	4 22 93
	sub_s	$11, $2, $25
	.loc	4 60 79
	LOAD	$2, $f1, 4
	.loc	4 22 82
	sub_s	$13, $24, $14
	.loc	4 30 21
	mul_s	$6, $23, $10
	.loc	4 30 33
	mul_s	$f9, $f20, $11
	.loc	4 30 44
	mul_s	$f7, $f20, $13
	.loc	4 30 56
	mul_s	$f16, $22, $10
	.loc	4 60 95
	LOAD	$5, $f1, 5
	.loc	4 22 82
	sub_s	$f31, $4, $14
	.loc	4 30 33
	sub_s	$3, $6, $f9
	.loc	4 22 93
	sub_s	$24, $2, $25
	.loc	4 30 56
	sub_s	$4, $f7, $f16
	.loc	4 30 67
	mul_s	$6, $22, $11
	.loc	4 30 79
	mul_s	$f9, $23, $13
	.loc	4 26 73
	mul_s	$f7, $f31, $3
	.loc	4 26 85
	mul_s	$f16, $24, $4
	.loc	4 22 104
	sub_s	$26, $5, $f5
	.loc	4 30 79
	sub_s	$5, $6, $f9
	.loc	4 26 85
	add_s	$f7, $f7, $f16
	.loc	4 26 97
	mul_s	$f9, $26, $5
	add_s	$2, $f7, $f9
	.loc	6 97 15
	and_m	$f7, $2, $f14
	.loc	6 18 26
	c_olt_s	$f7, $f13
	bc1f	.trax_main.43.d
	FPINV	$15, $2
.trax_main.42:
	j	.trax_main.52
	move	$10, $f12
.trax_main.43:
	FPINV	$15, $2
.trax_main.43.d:
	.loc	4 22 82
	sub_s	$f7, $1, $14
	.loc	4 22 93
	sub_s	$25, $f15, $25
	.loc	4 26 73
	mul_s	$f9, $f7, $3
	.loc	4 26 85
	mul_s	$f16, $25, $4
	.loc	4 22 104
	sub_s	$4, $f8, $f5
	.loc	4 26 85
	add_s	$f5, $f9, $f16
	.loc	4 26 97
	mul_s	$f9, $4, $5
	add_s	$f5, $f5, $f9
	.loc	6 101 32
	mul_s	$14, $f5, $15
	.loc	6 102 13
	c_olt_s	$14, $zero
	bc1f	.trax_main.45.d
	.loc	6 102 25
	c_olt_s	$f3, $14
.trax_main.44:
	.loc	6 102 13
	j	.trax_main.52
	move	$10, $f12
.trax_main.45:
	.loc	6 102 25
	c_olt_s	$f3, $14
.trax_main.45.d:
	bc1f	.trax_main.47.d
	.loc	4 30 21
	mul_s	$f9, $25, $26
.trax_main.46:
	.loc	6 102 25
	j	.trax_main.52
	move	$10, $f12
.trax_main.47:
	.loc	4 30 21
	mul_s	$f9, $25, $26
.trax_main.47.d:
	.loc	4 30 33
	mul_s	$f16, $4, $24
	.loc	4 30 44
	mul_s	$f5, $4, $f31
	.loc	4 30 56
	mul_s	$2, $f7, $26
	.loc	4 30 33
	sub_s	$26, $f9, $f16
	.loc	4 30 56
	sub_s	$3, $f5, $2
	.loc	4 30 67
	mul_s	$f5, $f7, $24
	.loc	4 30 79
	mul_s	$f7, $25, $f31
	.loc	4 26 73
	mul_s	$f9, $22, $26
	.loc	4 26 85
	mul_s	$f16, $23, $3
	.loc	4 30 79
	sub_s	$2, $f5, $f7
	.loc	4 26 85
	add_s	$f5, $f9, $f16
	.loc	4 26 97
	mul_s	$f7, $f20, $2
	add_s	$f5, $f5, $f7
	.loc	6 105 35
	mul_s	$f5, $f5, $15
	.loc	6 106 13
	c_olt_s	$f5, $zero
	bc1f	.trax_main.49.d
	.loc	6 106 25
	add_s	$f5, $14, $f5
.trax_main.48:
	.loc	6 106 13
	j	.trax_main.52
	move	$10, $f12
.trax_main.49:
	.loc	6 106 25
	add_s	$f5, $14, $f5
.trax_main.49.d:
	.loc	6 106 29
	c_olt_s	$f3, $f5
	bc1f	.trax_main.51.d
	.loc	4 26 73
	mul_s	$f5, $13, $26
.trax_main.50:
	.loc	6 106 29
	j	.trax_main.52
	move	$10, $f12
.trax_main.51:
	.loc	4 26 73
	mul_s	$f5, $13, $26
.trax_main.51.d:
	.loc	4 26 85
	mul_s	$f7, $11, $3
	.loc	4 26 97
	mul_s	$f9, $10, $2
	.loc	4 26 85
	add_s	$f5, $f5, $f7
	.loc	4 26 97
	add_s	$f5, $f5, $f9
	.loc	6 108 32
	mul_s	$f5, $f5, $15
	c_olt_s	$f5, $f25
	move	$10, $f12
	movt	$10, $f5, $fcc0
	c_olt_s	$zero, $f5
	movf	$10, $f12, $fcc0
.trax_main.52:
	c_olt_s	$10, $f25
	addiu	$8, $8, 1
	FPMIN	$f25, $10, $f25
	movt	$21, $f1, $fcc0
	.loc	6 116 25
	bne	$8, $12, .trax_main.41
	addiu	$f1, $f1, 11
.trax_main.57:
	.loc	8 60 23
	beqz	$f6, .trax_main.62
	addiu	$f6, $f6, -1
.trax_main.59:
	sll	$8, $f6, 2
	.loc	8 63 25
	addu	$10, $f4, $8
	lw	$10, 0($10)
	.loc	8 63 31
	c_olt_s	$10, $f25
	bc1f	.trax_main.57
	.loc	8 66 27
	addu	$8, $f2, $8
.trax_main.61:
	j	.trax_main.21
	lw	$8, 0($8)
.trax_main.62:
	.loc	1 19 22
	bgez	$21, .trax_main.64
	nop
.trax_main.63:
	lw	$8, 4($sp)
	lw	$10, 12($sp)
	lw	$11, 16($sp)
	lw	$12, 36($sp)
	lw	$13, 32($sp)
	lw	$24, 8($sp)
	j	.trax_main.120
	lw	$f16, 40($sp)
.trax_main.64:
	.loc	4 60 79
	LOAD	$2, $21, 4
	LOAD	$24, $21, 1
	.loc	4 60 95
	LOAD	$3, $21, 8
	LOAD	$4, $21, 2
	LOAD	$5, $21, 5
	.loc	4 60 79
	LOAD	$6, $21, 7
	.loc	4 60 63
	LOAD	$26, $21, 6
	LOAD	$f1, $21, 0
	LOAD	$f2, $21, 3
	.loc	4 22 93
	sub_s	$8, $2, $24
	.loc	4 22 104
	sub_s	$25, $3, $4
	sub_s	$2, $5, $4
	.loc	4 22 93
	sub_s	$14, $6, $24
	.loc	4 22 82
	sub_s	$15, $26, $f1
	sub_s	$24, $f2, $f1
	.loc	4 30 21
	mul_s	$f1, $8, $25
	.loc	4 30 33
	mul_s	$f2, $2, $14
	.loc	4 30 44
	mul_s	$3, $2, $15
	.loc	4 30 56
	mul_s	$5, $24, $25
	.loc	4 30 33
	sub_s	$12, $f1, $f2
	.loc	4 30 56
	sub_s	$13, $3, $5
	.loc	4 30 67
	mul_s	$26, $24, $14
	.loc	4 30 79
	mul_s	$2, $8, $15
	.loc	4 26 73
	mul_s	$f1, $12, $12
	.loc	4 26 85
	mul_s	$f2, $13, $13
	.loc	4 30 79
	sub_s	$14, $26, $2
	.loc	4 26 85
	add_s	$2, $f1, $f2
	.loc	4 26 97
	mul_s	$4, $14, $14
	add_s	$3, $2, $4
	FPINVSQRT	$26, $3
	.loc	4 24 78
	mul_s	$10, $12, $26
	.loc	4 24 87
	mul_s	$12, $13, $26
	.loc	4 26 73
	mul_s	$3, $10, $22
	.loc	4 26 85
	mul_s	$5, $12, $23
	.loc	4 24 96
	mul_s	$f1, $14, $26
	.loc	4 26 85
	add_s	$2, $3, $5
	.loc	4 26 97
	mul_s	$4, $f1, $f20
	add_s	$3, $2, $4
	.loc	3 25 98
	c_olt_s	$zero, $3
	bc1f	.trax_main.67.d
	.loc	4 36 27
	mul_s	$2, $22, $f25
.trax_main.66:
	.loc	4 25 62
	neg_s	$10, $10
	.loc	4 25 68
	neg_s	$12, $12
	.loc	4 25 74
	neg_s	$f1, $f1
.trax_main.67:
	.loc	4 36 27
	mul_s	$2, $22, $f25
.trax_main.67.d:
	.loc	4 36 42
	mul_s	$26, $23, $f25
	.loc	4 36 27
	add_s	$f2, $1, $2
	.loc	4 36 42
	add_s	$8, $f15, $26
	.loc	4 36 57
	mul_s	$15, $f20, $f25
	lw	$6, 28($sp)
	.loc	4 22 82
	sub_s	$11, $6, $f2
	lw	$14, 24($sp)
	.loc	4 22 93
	sub_s	$13, $14, $8
	.loc	4 36 57
	add_s	$f6, $f8, $15
	.loc	4 26 73
	mul_s	$2, $11, $11
	.loc	4 26 85
	mul_s	$4, $13, $13
	lw	$15, 20($sp)
	.loc	4 22 104
	sub_s	$14, $15, $f6
	.loc	4 26 85
	add_s	$26, $2, $4
	.loc	4 26 97
	mul_s	$2, $14, $14
	add_s	$2, $26, $2
	FPINVSQRT	$15, $2
	.loc	4 51 71
	FPSQRT	$22, $2
	.loc	4 24 78
	mul_s	$23, $11, $15
	.loc	4 24 87
	mul_s	$f20, $13, $15
	.loc	4 26 73
	mul_s	$2, $10, $23
	.loc	4 26 85
	mul_s	$3, $12, $f20
	.loc	4 24 96
	mul_s	$f21, $14, $15
	.loc	4 26 85
	add_s	$2, $2, $3
	.loc	4 26 97
	mul_s	$3, $f1, $f21
	add_s	$f24, $2, $3
	.loc	9 60 16
	c_ole_s	$f24, $zero
	bc1f	.trax_main.69.d
	.loc	6 54 22
	and_m	$2, $23, $f14
.trax_main.68:
	.loc	9 60 16
	j	.trax_main.119
	move	$f24, $f11
.trax_main.69:
	.loc	6 54 22
	and_m	$2, $23, $f14
.trax_main.69.d:
	.loc	6 54 43
	and_m	$4, $f20, $f14
	.loc	6 55 17
	c_olt_s	$4, $2
	bc1f	.trax_main.71.d
	.loc	6 54 64
	and_m	$f4, $f21, $f14
.trax_main.70:
	and_m	$4, $f21, $f14
	c_olt_s	$4, $2
	move	$11, $18
	.loc	6 55 28
	j	.trax_main.72
	movt	$11, $f11, $fcc0
.trax_main.71:
	.loc	6 54 64
	and_m	$f4, $f21, $f14
.trax_main.71.d:
	c_olt_s	$f4, $4
	move	$11, $18
	movt	$11, $7, $fcc0
.trax_main.72:
	FPINV	$f22, $f21
	FPINV	$f23, $f20
	FPINV	$f25, $23
	.loc	3 34 29
	and_m	$f4, $f2, $f14
	.loc	3 34 41
	and_m	$f5, $8, $f14
	FPMAX	$f4, $f4, $f5
	.loc	3 34 54
	and_m	$f5, $f6, $f14
	FPMAX	$f4, $f4, $f5
	mul_s	$f4, $f4, $17
	c_olt_s	$f22, $zero
	move	$f26, $18
	movt	$f26, $16, $fcc0
	c_olt_s	$f23, $zero
	move	$f27, $7
	movt	$f27, $f19, $fcc0
	c_olt_s	$f25, $zero
	move	$f28, $f11
	movt	$f28, $f10, $fcc0
	c_olt_s	$f22, $zero
	move	$15, $f11
	movt	$15, $f10, $fcc0
	c_olt_s	$f23, $zero
	add_s	$f4, $f4, $17
	move	$13, $f11
	movt	$13, $f10, $fcc0
	subu	$f29, $f10, $f28
	subu	$f30, $f19, $13
	.loc	7 35 75
	addu	$11, $27, $f29
	.loc	4 36 27
	mul_s	$f5, $10, $f4
	subu	$f31, $16, $15
	.loc	7 36 79
	addu	$25, $27, $f30
	.loc	7 35 75
	LOAD	$14, $11, 0
	.loc	4 36 42
	mul_s	$f16, $12, $f4
	.loc	7 35 29
	addu	$10, $27, $f28
	.loc	7 37 79
	addu	$f7, $27, $f31
	.loc	7 36 79
	LOAD	$2, $25, 0
	.loc	4 36 57
	mul_s	$11, $f1, $f4
	.loc	7 36 34
	addu	$12, $27, $f27
	.loc	7 35 29
	LOAD	$10, $10, 0
	.loc	4 36 27
	add_s	$f2, $f2, $f5
	.loc	7 37 79
	LOAD	$f5, $f7, 0
	.loc	7 37 34
	addu	$13, $27, $f26
	.loc	7 36 34
	LOAD	$12, $12, 0
	.loc	4 36 42
	add_s	$f4, $8, $f16
	.loc	7 37 34
	LOAD	$8, $13, 0
	.loc	4 36 57
	add_s	$f6, $f6, $11
	.loc	7 35 81
	sub_s	$f1, $14, $f2
	.loc	7 36 85
	sub_s	$f7, $2, $f4
	.loc	7 35 35
	sub_s	$11, $10, $f2
	.loc	7 37 85
	sub_s	$f16, $f5, $f6
	.loc	7 35 92
	mul_s	$f5, $f1, $f25
	.loc	7 36 39
	sub_s	$10, $12, $f4
	.loc	7 36 96
	mul_s	$f7, $f7, $f23
	.loc	7 37 39
	sub_s	$8, $8, $f6
	.loc	7 35 46
	mul_s	$11, $11, $f25
	.loc	7 37 96
	mul_s	$f9, $f16, $f22
	FPMIN	$f16, $f5, $f12
	.loc	7 36 50
	mul_s	$10, $10, $f23
	.loc	5 8 16
	FPMIN	$f16, $f7, $f16
	.loc	7 37 50
	mul_s	$8, $8, $f22
	FPMAX	$11, $11, $f18
	.loc	5 8 16
	FPMIN	$f16, $f9, $f16
	FPMAX	$10, $10, $11
	mul_s	$f16, $f16, $f17
	FPMAX	$8, $8, $10
	.loc	7 41 23
	c_ole_s	$8, $f16
	bc1t	.trax_main.74.d
	c_olt_s	$8, $22
.trax_main.73:
	j	.trax_main.75
	move	$8, $f12
.trax_main.74:
	c_olt_s	$8, $22
.trax_main.74.d:
	movf	$8, $f12, $fcc0
	c_ole_s	$zero, $f16
	movf	$8, $f12, $fcc0
.trax_main.75:
	.loc	5 8 16
	c_ole_s	$f12, $8
	bc1f	.trax_main.77
	.loc	8 88 39
	addiu	$19, $sp, 608
.trax_main.76:
	.loc	5 8 16
	j	.trax_main.118
	move	$f1, $f11
.trax_main.77:
	move	$11, $f11
	move	$12, $f11
.trax_main.78:
	sll	$8, $11, 3
	.loc	8 81 30
	addu	$3, $27, $8
	.loc	8 82 27
	LOAD	$f1, $3, 6
	.loc	8 84 21
	bgez	$f1, .trax_main.96
	nop
.trax_main.79:
	LOAD	$f1, $3, 7
	sll	$8, $f1, 3
	.loc	8 85 51
	addu	$f5, $27, $8
	.loc	7 35 75
	addu	$f7, $f5, $f29
	.loc	7 36 79
	addu	$f9, $f5, $f30
	.loc	7 35 75
	LOAD	$f7, $f7, 0
	.loc	7 35 29
	addu	$10, $f5, $f28
	.loc	7 37 79
	addu	$13, $f5, $f31
	.loc	7 36 79
	LOAD	$f16, $f9, 0
	.loc	7 36 34
	addu	$8, $f5, $f27
	.loc	7 35 29
	LOAD	$11, $10, 0
	.loc	7 37 79
	LOAD	$13, $13, 0
	.loc	7 37 34
	addu	$14, $f5, $f26
	.loc	7 36 34
	LOAD	$10, $8, 0
	.loc	7 37 34
	LOAD	$8, $14, 0
	.loc	7 35 81
	sub_s	$14, $f7, $f2
	.loc	7 36 85
	sub_s	$15, $f16, $f4
	.loc	7 35 35
	sub_s	$11, $11, $f2
	.loc	7 37 85
	sub_s	$13, $13, $f6
	.loc	7 35 92
	mul_s	$14, $14, $f25
	.loc	7 36 39
	sub_s	$10, $10, $f4
	.loc	7 36 96
	mul_s	$15, $15, $f23
	.loc	7 37 39
	sub_s	$8, $8, $f6
	.loc	7 35 46
	mul_s	$11, $11, $f25
	.loc	7 37 96
	mul_s	$13, $13, $f22
	FPMIN	$14, $14, $f12
	.loc	7 36 50
	mul_s	$10, $10, $f23
	.loc	5 8 16
	FPMIN	$14, $15, $14
	.loc	7 37 50
	mul_s	$8, $8, $f22
	FPMAX	$11, $11, $f18
	.loc	5 8 16
	FPMIN	$13, $13, $14
	FPMAX	$11, $10, $11
	mul_s	$10, $13, $f17
	FPMAX	$8, $8, $11
	.loc	7 41 23
	c_ole_s	$8, $10
	bc1t	.trax_main.81.d
	c_olt_s	$8, $22
.trax_main.80:
	j	.trax_main.82
	move	$8, $f12
.trax_main.81:
	c_olt_s	$8, $22
.trax_main.81.d:
	movf	$8, $f12, $fcc0
	c_ole_s	$zero, $10
	movf	$8, $f12, $fcc0
.trax_main.82:
	addiu	$11, $f1, 1
	sll	$10, $11, 3
	.loc	8 86 60
	addu	$f5, $27, $10
	.loc	7 35 75
	addu	$f7, $f5, $f29
	.loc	7 36 79
	addu	$f9, $f5, $f30
	.loc	7 35 75
	LOAD	$f7, $f7, 0
	.loc	7 35 29
	addu	$13, $f5, $f28
	.loc	7 37 79
	addu	$15, $f5, $f31
	.loc	7 36 79
	LOAD	$f16, $f9, 0
	.loc	7 36 34
	addu	$10, $f5, $f27
	.loc	7 35 29
	LOAD	$14, $13, 0
	.loc	7 37 79
	LOAD	$15, $15, 0
	.loc	7 37 34
	addu	$24, $f5, $f26
	.loc	7 36 34
	LOAD	$13, $10, 0
	.loc	7 37 34
	LOAD	$10, $24, 0
	.loc	7 35 81
	sub_s	$f9, $f7, $f2
	.loc	7 36 85
	sub_s	$24, $f16, $f4
	.loc	7 35 35
	sub_s	$14, $14, $f2
	.loc	7 37 85
	sub_s	$15, $15, $f6
	.loc	7 35 92
	mul_s	$f16, $f9, $f25
	.loc	7 36 39
	sub_s	$13, $13, $f4
	.loc	7 36 96
	mul_s	$24, $24, $f23
	.loc	7 37 39
	sub_s	$10, $10, $f6
	.loc	7 35 46
	mul_s	$14, $14, $f25
	.loc	7 37 96
	mul_s	$15, $15, $f22
	FPMIN	$25, $f16, $f12
	.loc	7 36 50
	mul_s	$13, $13, $f23
	.loc	5 8 16
	FPMIN	$24, $24, $25
	.loc	7 37 50
	mul_s	$10, $10, $f22
	FPMAX	$14, $14, $f18
	.loc	5 8 16
	FPMIN	$15, $15, $24
	FPMAX	$14, $13, $14
	mul_s	$13, $15, $f17
	FPMAX	$f5, $10, $14
	.loc	7 41 23
	c_ole_s	$f5, $13
	bc1t	.trax_main.84.d
	c_olt_s	$f5, $22
.trax_main.83:
	j	.trax_main.85
	move	$f5, $f12
.trax_main.84:
	c_olt_s	$f5, $22
.trax_main.84.d:
	movf	$f5, $f12, $fcc0
	c_ole_s	$zero, $13
	movf	$f5, $f12, $fcc0
.trax_main.85:
	.loc	8 87 17
	c_olt_s	$8, $f12
	bc1f	.trax_main.90
	.loc	8 87 23
	c_olt_s	$f5, $f12
.trax_main.87:
	bc1f	.trax_main.90.d
	.loc	8 92 17
	c_olt_s	$8, $f12
.trax_main.89:
	sll	$8, $12, 2
	.loc	8 88 23
	addu	$8, $19, $8
	sw	$11, 0($8)
	addiu	$12, $12, 1
	.loc	8 89 24
	j	.trax_main.78
	move	$11, $f1
.trax_main.90:
	.loc	8 92 17
	c_olt_s	$8, $f12
.trax_main.90.d:
	bc1t	.trax_main.95
	.loc	8 92 23
	c_olt_s	$f5, $f12
.trax_main.92:
	bc1f	.trax_main.115
	nop
.trax_main.95:
	c_olt_s	$8, $f12
	.loc	8 93 24
	j	.trax_main.78
	movt	$11, $f1, $fcc0
.trax_main.96:
	.loc	8 97 33
	blez	$f1, .trax_main.115
	.loc	8 83 27
	LOAD	$8, $3, 7
.trax_main.97:
	move	$10, $f11
.trax_main.99:
	.loc	4 60 63
	LOAD	$24, $8, 0
	.loc	4 60 95
	LOAD	$11, $8, 8
	LOAD	$f16, $8, 2
	.loc	4 60 79
	LOAD	$13, $8, 7
	LOAD	$26, $8, 1
	.loc	4 60 63
	LOAD	$15, $8, 6
	LOAD	$14, $8, 3
	.loc	4 22 104
	sub_s	$11, $11, $f16
	.loc	4 22 93
	sub_s	$13, $13, $26
	.loc	4 60 79
	LOAD	$25, $8, 4
	.loc	4 22 82
	sub_s	$15, $15, $24
	.loc	4 30 21
	mul_s	$3, $f20, $11
	.loc	4 30 33
	mul_s	$4, $f21, $13
	.loc	4 30 44
	mul_s	$f5, $f21, $15
	.loc	4 30 56
	mul_s	$f9, $23, $11
	.loc	4 60 95
	LOAD	$2, $8, 5
	.loc	4 22 82
	sub_s	$f7, $14, $24
	.loc	4 30 33
	sub_s	$4, $3, $4
	.loc	4 22 93
	sub_s	$25, $25, $26
	.loc	4 30 56
	sub_s	$14, $f5, $f9
	.loc	4 30 67
	mul_s	$f5, $23, $13
	.loc	4 30 79
	mul_s	$5, $f20, $15
	.loc	4 26 73
	mul_s	$f9, $f7, $4
	.loc	4 26 85
	mul_s	$6, $25, $14
	.loc	4 22 104
	sub_s	$3, $2, $f16
	.loc	4 30 79
	sub_s	$2, $f5, $5
	.loc	4 26 85
	add_s	$5, $f9, $6
	.loc	4 26 97
	mul_s	$6, $3, $2
	add_s	$5, $5, $6
	.loc	6 97 15
	and_m	$6, $5, $f14
	.loc	6 18 26
	c_olt_s	$6, $f13
	bc1f	.trax_main.101.d
	FPINV	$f5, $5
.trax_main.100:
	j	.trax_main.110
	move	$11, $f12
.trax_main.101:
	FPINV	$f5, $5
.trax_main.101.d:
	.loc	4 22 82
	sub_s	$f9, $f2, $24
	.loc	4 22 93
	sub_s	$26, $f4, $26
	.loc	4 26 73
	mul_s	$24, $f9, $4
	.loc	4 26 85
	mul_s	$4, $26, $14
	.loc	4 22 104
	sub_s	$14, $f6, $f16
	.loc	4 26 85
	add_s	$24, $24, $4
	.loc	4 26 97
	mul_s	$2, $14, $2
	add_s	$24, $24, $2
	.loc	6 101 32
	mul_s	$24, $24, $f5
	.loc	6 102 13
	c_olt_s	$24, $zero
	bc1f	.trax_main.103.d
	.loc	6 102 25
	c_olt_s	$f3, $24
.trax_main.102:
	.loc	6 102 13
	j	.trax_main.110
	move	$11, $f12
.trax_main.103:
	.loc	6 102 25
	c_olt_s	$f3, $24
.trax_main.103.d:
	bc1f	.trax_main.105.d
	.loc	4 30 21
	mul_s	$2, $26, $3
.trax_main.104:
	.loc	6 102 25
	j	.trax_main.110
	move	$11, $f12
.trax_main.105:
	.loc	4 30 21
	mul_s	$2, $26, $3
.trax_main.105.d:
	.loc	4 30 33
	mul_s	$4, $14, $25
	.loc	4 30 44
	mul_s	$5, $14, $f7
	.loc	4 30 56
	mul_s	$3, $f9, $3
	.loc	4 30 33
	sub_s	$14, $2, $4
	.loc	4 30 56
	sub_s	$3, $5, $3
	.loc	4 30 67
	mul_s	$25, $f9, $25
	.loc	4 30 79
	mul_s	$2, $26, $f7
	.loc	4 26 73
	mul_s	$26, $23, $14
	.loc	4 26 85
	mul_s	$4, $f20, $3
	.loc	4 30 79
	sub_s	$25, $25, $2
	.loc	4 26 85
	add_s	$26, $26, $4
	.loc	4 26 97
	mul_s	$2, $f21, $25
	add_s	$26, $26, $2
	.loc	6 105 35
	mul_s	$26, $26, $f5
	.loc	6 106 13
	c_olt_s	$26, $zero
	bc1f	.trax_main.107.d
	.loc	6 106 25
	add_s	$24, $24, $26
.trax_main.106:
	.loc	6 106 13
	j	.trax_main.110
	move	$11, $f12
.trax_main.107:
	.loc	6 106 25
	add_s	$24, $24, $26
.trax_main.107.d:
	.loc	6 106 29
	c_olt_s	$f3, $24
	bc1f	.trax_main.109.d
	.loc	4 26 73
	mul_s	$14, $15, $14
.trax_main.108:
	.loc	6 106 29
	j	.trax_main.110
	move	$11, $f12
.trax_main.109:
	.loc	4 26 73
	mul_s	$14, $15, $14
.trax_main.109.d:
	.loc	4 26 85
	mul_s	$13, $13, $3
	.loc	4 26 97
	mul_s	$11, $11, $25
	.loc	4 26 85
	add_s	$13, $14, $13
	.loc	4 26 97
	add_s	$11, $13, $11
	.loc	6 108 32
	mul_s	$13, $11, $f5
	c_olt_s	$13, $22
	move	$11, $f12
	movt	$11, $13, $fcc0
	c_olt_s	$zero, $13
	movf	$11, $f12, $fcc0
.trax_main.110:
	.loc	5 8 16
	c_olt_s	$11, $f12
	bc1f	.trax_main.112.d
	addiu	$10, $10, 1
.trax_main.111:
	j	.trax_main.118
	move	$f1, $7
.trax_main.112:
	addiu	$10, $10, 1
.trax_main.112.d:
	.loc	8 97 33
	bne	$10, $f1, .trax_main.99
	addiu	$8, $8, 11
.trax_main.115:
	.loc	8 102 19
	bnez	$12, .trax_main.117
	move	$f1, $f11
.trax_main.116:
	j	.trax_main.118
	nop
.trax_main.117:
	.loc	8 104 22
	addiu	$12, $12, -1
	sll	$8, $12, 2
	addu	$8, $19, $8
	j	.trax_main.78
	lw	$11, 0($8)
.trax_main.118:
	movn	$f24, $f11, $f1
.trax_main.119:
	.loc	6 33 54
	LOAD	$13, $21, 10
	lw	$24, 8($sp)
	mul_s	$12, $24, $f24
	lw	$11, 16($sp)
	mul	$13, $13, $11
	lw	$10, 12($sp)
	.loc	3 18 90
	addu	$8, $10, $13
	.loc	4 60 63
	LOAD	$13, $8, 4
	.loc	4 60 79
	LOAD	$14, $8, 5
	.loc	4 60 95
	LOAD	$15, $8, 6
	lw	$8, 4($sp)
	add_s	$25, $8, $12
	.loc	4 24 78
	mul_s	$13, $13, $25
	.loc	4 24 87
	mul_s	$12, $14, $25
	.loc	4 24 96
	mul_s	$f16, $15, $25
.trax_main.120:
	FPMIN	$13, $13, $f3
	mul	$9, $9, $f10
	FPMAX	$13, $13, $zero
	lw	$f7, 0($sp)
	.loc	4 65 22
	addu	$9, $f7, $9
	FPMIN	$12, $12, $f3
	.loc	4 66 20
	STORE	$9, $13, 0
	FPMAX	$12, $12, $zero
	FPMIN	$13, $f16, $f3
	.loc	4 67 20
	STORE	$9, $12, 1
	FPMAX	$12, $13, $zero
	.loc	4 68 20
	STORE	$9, $12, 2
	.loc	1 15 69
	ATOMIC_INC	$9, $zero
	.loc	1 15 47
	slt	$12, $9, $f0
	beqz	$12, .trax_main.123
	nop
.trax_main.121:
	sw	$11, 16($sp)
	sw	$10, 12($sp)
	sw	$24, 8($sp)
	sw	$8, 4($sp)
	sw	$f7, 0($sp)
	j	.trax_main.3
	lw	$10, 92($sp)
.trax_main.123:
	jr	$ra
	addiu	$sp, $sp, 864
.TRaX_INIT:
