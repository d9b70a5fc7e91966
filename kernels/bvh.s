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
	ATOMIC_INC	$14, $zero
	.loc	2 91 50
	LOAD	$12, $zero, 10
	.loc	3 22 67
	LOAD	$11, $zero, 11
	.loc	2 92 49
	LOAD	$10, $zero, 12
	.loc	2 84 48
	LOAD	$8, $zero, 1
	.loc	2 85 48
	LOAD	$9, $zero, 4
	.loc	4 60 63
	LOAD	$13, $12, 12
	sw	$13, 80($sp)
	LOAD	$13, $12, 15
	sw	$13, 84($sp)
	.loc	2 86 53
	LOAD	$13, $zero, 2
	sw	$13, 88($sp)
	.loc	4 60 63
	LOAD	$15, $12, 18
	sw	$15, 72($sp)
	.loc	2 87 53
	LOAD	$13, $zero, 5
	sw	$13, 76($sp)
	.loc	4 60 79
	LOAD	$f19, $12, 13
	sw	$f19, 64($sp)
	LOAD	$24, $12, 16
	sw	$24, 68($sp)
	LOAD	$3, $12, 19
	sw	$3, 60($sp)
	.loc	4 60 95
	LOAD	$f16, $12, 14
	sw	$f16, 52($sp)
	LOAD	$f19, $12, 17
	sw	$f19, 56($sp)
	LOAD	$3, $12, 20
	sw	$3, 48($sp)
	.loc	2 89 47
	LOAD	$25, $zero, 8
	.loc	4 60 95
	LOAD	$27, $12, 2
	.loc	4 60 79
	LOAD	$7, $12, 1
	.loc	4 60 63
	LOAD	$f4, $12, 0
	LOAD	$1, $11, 0
	sw	$1, 32($sp)
	.loc	4 60 79
	LOAD	$2, $11, 1
	sw	$2, 36($sp)
	.loc	4 60 95
	LOAD	$19, $11, 2
	sw	$19, 40($sp)
	.loc	4 60 63
	LOAD	$f7, $10, 0
	sw	$f7, 28($sp)
	.loc	4 60 79
	LOAD	$f7, $10, 1
	sw	$f7, 24($sp)
	.loc	4 60 95
	LOAD	$f1, $10, 2
	sw	$f1, 20($sp)
	.loc	2 90 53
	LOAD	$5, $zero, 9
	sw	$5, 12($sp)
	.loc	2 88 55
	LOAD	$3, $zero, 7
	sw	$3, 0($sp)
	.loc	5 8 16
	LOADIMM	$4, 1
	.loc	1 15 47
	mul	$f6, $8, $9
	sw	$8, 92($sp)
	LOADIMM	$6, 1900671690
	LOADIMM	$f12, 1065353216
	LOADIMM	$f18, 3
	LOADIMM	$f0, 1045220557
	sw	$f0, 4($sp)
	LOADIMM	$f2, 1061997773
	sw	$f2, 8($sp)
	LOADIMM	$f5, 25
	sw	$f5, 16($sp)
	LOADIMM	$f3, 0
	LOADIMM	$f8, 1065353219
	LOADIMM	$f17, -246811958
	.loc	6 18 26
	LOADIMM	$f9, 730643660
	.loc	6 97 15
	LOADIMM	$f10, 2147483647
	LOADIMM	$f15, 4
	LOADIMM	$f23, 5
	LOADIMM	$16, 897988541
	LOADIMM	$17, 2
	.loc	1 15 47
	slt	$f16, $14, $f6
	LOADIMM	$18, 1073741824
	.loc	5 25 14
	negu	$9, $4
	sw	$9, 44($sp)
	.loc	1 15 47
	beqz	$f16, .trax_main.132
	LOADIMM	$20, 1056964608
.trax_main.1:
	lw	$8, 92($sp)
.trax_main.3:
	.loc	1 16 46
	div	$zero, $14, $8
	sw	$8, 92($sp)
	mfhi	$8
	.loc	5 51 24
	cvt_s_w	$8, $8
	.loc	1 16 58
	mflo	$f14
	add_s	$8, $8, $20
	.loc	5 52 24
	cvt_s_w	$f14, $f14
	mul_s	$8, $8, $18
	add_s	$f14, $f14, $20
	lw	$12, 88($sp)
	.loc	5 51 43
	mul_s	$8, $8, $12
	mul_s	$f14, $f14, $18
	sub_s	$f2, $8, $f12
	lw	$12, 76($sp)
	.loc	5 52 43
	mul_s	$f16, $f14, $12
	lw	$11, 84($sp)
	.loc	4 24 78
	mul_s	$8, $11, $f2
	sub_s	$f5, $f16, $f12
	lw	$24, 68($sp)
	.loc	4 24 87
	mul_s	$f13, $24, $f2
	lw	$10, 80($sp)
	.loc	4 21 82
	add_s	$f16, $10, $8
	lw	$15, 72($sp)
	.loc	4 24 78
	mul_s	$f19, $15, $f5
	lw	$10, 64($sp)
	.loc	4 21 93
	add_s	$f13, $10, $f13
	lw	$3, 60($sp)
	.loc	4 24 87
	mul_s	$f14, $3, $f5
	lw	$f0, 56($sp)
	.loc	4 24 96
	mul_s	$f11, $f0, $f2
	.loc	4 21 82
	add_s	$f1, $f16, $f19
	.loc	4 21 93
	add_s	$f2, $f13, $f14
	lw	$f16, 52($sp)
	.loc	4 21 104
	add_s	$f7, $f16, $f11
	lw	$3, 48($sp)
	.loc	4 24 96
	mul_s	$f11, $3, $f5
	.loc	4 26 73
	mul_s	$f19, $f1, $f1
	.loc	4 26 85
	mul_s	$8, $f2, $f2
	.loc	4 21 104
	add_s	$9, $f7, $f11
	.loc	4 26 85
	add_s	$f11, $f19, $8
	.loc	4 26 97
	mul_s	$f13, $9, $9
	add_s	$f11, $f11, $f13
	FPINVSQRT	$11, $f11
	.loc	4 24 78
	mul_s	$22, $f1, $11
	.loc	4 24 87
	mul_s	$23, $f2, $11
	.loc	6 54 22
	and_m	$f7, $22, $f10
	.loc	6 54 43
	and_m	$f11, $23, $f10
	.loc	6 55 17
	c_olt_s	$f11, $f7
	bc1f	.trax_main.5.d
	.loc	4 24 96
	mul_s	$8, $9, $11
.trax_main.4:
	mul_s	$f11, $9, $11
	and_m	$f11, $f11, $f10
	c_olt_s	$f11, $f7
	move	$f13, $17
	.loc	6 55 28
	j	.trax_main.6
	movt	$f13, $f3, $fcc0
.trax_main.5:
	.loc	4 24 96
	mul_s	$8, $9, $11
.trax_main.5.d:
	.loc	6 54 64
	and_m	$8, $8, $f10
	c_olt_s	$8, $f11
	move	$f13, $17
	movt	$f13, $4, $fcc0
.trax_main.6:
	.loc	6 49 64
	beqz	$f13, .trax_main.9
	move	$10, $22
.trax_main.8:
	mul_s	$10, $9, $11
	xori	$8, $f13, 1
	movz	$10, $23, $8
.trax_main.9:
	addiu	$f11, $f13, 1
	xori	$8, $f13, 2
	movz	$f11, $f3, $8
	addiu	$f13, $f11, 1
	xori	$8, $f11, 2
	movz	$f13, $f3, $8
	c_olt_s	$10, $zero
	move	$12, $f11
	movt	$12, $f13, $fcc0
	beqz	$12, .trax_main.12
	move	$8, $22
.trax_main.11:
	mul_s	$8, $9, $11
	xori	$12, $12, 1
	movz	$8, $23, $12
.trax_main.12:
	c_olt_s	$10, $zero
	movt	$f13, $f11, $fcc0
	beqz	$f13, .trax_main.15
	move	$10, $22
.trax_main.14:
	mul_s	$10, $9, $11
	xori	$8, $f13, 1
	movz	$10, $23, $8
.trax_main.15:
	mul_s	$f31, $9, $11
	FPINV	$fp, $23
	FPINV	$f21, $f31
	FPINV	$f22, $22
	c_olt_s	$f21, $zero
	move	$f24, $f3
	movt	$f24, $f18, $fcc0
	c_olt_s	$fp, $zero
	move	$f25, $f3
	movt	$f25, $f18, $fcc0
	c_olt_s	$f22, $zero
	move	$f26, $f3
	movt	$f26, $f18, $fcc0
	subu	$f28, $f18, $f26
	subu	$f27, $f15, $f25
	.loc	7 35 75
	addu	$f19, $25, $f28
	subu	$f29, $f23, $f24
	.loc	7 36 79
	addu	$8, $25, $f27
	.loc	7 35 75
	LOAD	$9, $f19, 0
	.loc	7 35 29
	addu	$11, $25, $f26
	.loc	7 37 79
	addu	$13, $25, $f29
	.loc	7 36 79
	LOAD	$10, $8, 0
	addu	$8, $25, $f25
	.loc	7 35 29
	LOAD	$12, $11, 0
	.loc	7 37 79
	LOAD	$15, $13, 0
	addu	$13, $25, $f24
	.loc	7 36 34
	LOAD	$11, $8, 1
	.loc	7 37 34
	LOAD	$13, $13, 2
	.loc	7 35 81
	sub_s	$8, $9, $f4
	.loc	7 36 85
	sub_s	$24, $10, $7
	.loc	7 35 35
	sub_s	$9, $12, $f4
	.loc	7 37 85
	sub_s	$10, $15, $27
	.loc	7 35 92
	mul_s	$12, $8, $f22
	.loc	7 36 39
	sub_s	$15, $11, $7
	.loc	7 36 96
	mul_s	$11, $24, $fp
	.loc	7 37 39
	sub_s	$1, $13, $27
	.loc	7 35 46
	mul_s	$24, $9, $f22
	.loc	7 37 96
	mul_s	$9, $10, $f21
	FPMIN	$8, $12, $6
	.loc	7 36 50
	mul_s	$15, $15, $fp
	.loc	5 8 16
	FPMIN	$8, $11, $8
	.loc	7 37 50
	mul_s	$26, $1, $f21
	FPMAX	$1, $24, $f17
	.loc	5 8 16
	FPMIN	$8, $9, $8
	FPMAX	$1, $15, $1
	mul_s	$9, $8, $f8
	FPMAX	$8, $26, $1
	.loc	7 41 23
	c_ole_s	$8, $9
	bc1t	.trax_main.17.d
	.loc	7 41 41
	c_ole_s	$zero, $9
.trax_main.16:
	lw	$21, 44($sp)
	.loc	7 41 23
	j	.trax_main.64
	move	$f20, $6
.trax_main.17:
	.loc	7 41 41
	c_ole_s	$zero, $9
.trax_main.17.d:
	bc1t	.trax_main.19.d
	.loc	7 41 58
	c_olt_s	$8, $6
.trax_main.18:
	lw	$21, 44($sp)
	.loc	7 41 41
	j	.trax_main.64
	move	$f20, $6
.trax_main.19:
	.loc	7 41 58
	c_olt_s	$8, $6
.trax_main.19.d:
	bc1t	.trax_main.21.d
	.loc	5 8 16
	c_ole_s	$6, $8
.trax_main.20:
	lw	$21, 44($sp)
	.loc	7 41 58
	j	.trax_main.64
	move	$f20, $6
.trax_main.21:
	.loc	5 8 16
	c_ole_s	$6, $8
.trax_main.21.d:
	bc1f	.trax_main.23.d
	.loc	8 41 57
	addiu	$26, $sp, 96
.trax_main.22:
	lw	$21, 44($sp)
	.loc	5 8 16
	j	.trax_main.64
	move	$f20, $6
.trax_main.23:
	.loc	8 41 57
	addiu	$26, $sp, 96
.trax_main.23.d:
	.loc	8 42 47
	addiu	$1, $sp, 352
	move	$10, $f3
	move	$2, $f3
	lw	$21, 44($sp)
	move	$f20, $6
.trax_main.24:
	sll	$13, $10, 3
	.loc	8 32 30
	addu	$8, $25, $13
	.loc	8 33 27
	LOAD	$9, $8, 6
	.loc	8 35 21
	bgez	$9, .trax_main.41
	nop
.trax_main.25:
	LOAD	$9, $8, 7
	sll	$10, $9, 3
	.loc	8 36 52
	addu	$12, $25, $10
	.loc	7 35 75
	addu	$f19, $12, $f28
	.loc	7 36 79
	addu	$f16, $12, $f27
	.loc	7 35 75
	LOAD	$15, $f19, 0
	.loc	7 35 29
	addu	$10, $12, $f26
	.loc	7 37 79
	addu	$11, $12, $f29
	.loc	7 36 79
	LOAD	$24, $f16, 0
	addu	$13, $12, $f25
	.loc	7 35 29
	LOAD	$f0, $10, 0
	.loc	7 37 79
	LOAD	$f1, $11, 0
	addu	$12, $12, $f24
	.loc	7 36 34
	LOAD	$5, $13, 1
	.loc	7 37 34
	LOAD	$3, $12, 2
	.loc	7 35 81
	sub_s	$8, $15, $f4
	.loc	7 36 85
	sub_s	$f2, $24, $7
	.loc	7 35 35
	sub_s	$24, $f0, $f4
	.loc	7 37 85
	sub_s	$15, $f1, $27
	.loc	7 35 92
	mul_s	$f1, $8, $f22
	.loc	7 36 39
	sub_s	$5, $5, $7
	.loc	7 36 96
	mul_s	$f2, $f2, $fp
	.loc	7 37 39
	sub_s	$f0, $3, $27
	.loc	7 35 46
	mul_s	$3, $24, $f22
	.loc	7 37 96
	mul_s	$15, $15, $f21
	FPMIN	$8, $f1, $6
	.loc	7 36 50
	mul_s	$5, $5, $fp
	.loc	5 8 16
	FPMIN	$8, $f2, $8
	.loc	7 37 50
	mul_s	$f0, $f0, $f21
	FPMAX	$f1, $3, $f17
	.loc	5 8 16
	FPMIN	$8, $15, $8
	FPMAX	$f1, $5, $f1
	mul_s	$15, $8, $f8
	FPMAX	$f13, $f0, $f1
	.loc	7 41 23
	c_ole_s	$f13, $15
	bc1t	.trax_main.27.d
	c_olt_s	$f13, $f20
.trax_main.26:
	j	.trax_main.28
	move	$f13, $6
.trax_main.27:
	c_olt_s	$f13, $f20
.trax_main.27.d:
	movf	$f13, $6, $fcc0
	c_ole_s	$zero, $15
	movf	$f13, $6, $fcc0
.trax_main.28:
	.loc	7 35 75
	LOAD	$5, $f19, 8
	.loc	7 36 79
	LOAD	$24, $f16, 8
	.loc	7 35 29
	LOAD	$10, $10, 8
	.loc	7 37 79
	LOAD	$11, $11, 8
	.loc	7 36 34
	LOAD	$15, $13, 9
	.loc	7 37 34
	LOAD	$3, $12, 10
	.loc	7 35 81
	sub_s	$8, $5, $f4
	.loc	7 36 85
	sub_s	$12, $24, $7
	.loc	7 35 35
	sub_s	$24, $10, $f4
	.loc	7 37 85
	sub_s	$10, $11, $27
	.loc	7 35 92
	mul_s	$11, $8, $f22
	.loc	7 36 39
	sub_s	$5, $15, $7
	.loc	7 36 96
	mul_s	$12, $12, $fp
	.loc	7 37 39
	sub_s	$f0, $3, $27
	.loc	7 35 46
	mul_s	$3, $24, $f22
	.loc	7 37 96
	mul_s	$10, $10, $f21
	FPMIN	$8, $11, $6
	.loc	7 36 50
	mul_s	$f1, $5, $fp
	.loc	5 8 16
	FPMIN	$8, $12, $8
	.loc	7 37 50
	mul_s	$5, $f0, $f21
	FPMAX	$f0, $3, $f17
	.loc	5 8 16
	FPMIN	$8, $10, $8
	FPMAX	$f0, $f1, $f0
	mul_s	$11, $8, $f8
	FPMAX	$3, $5, $f0
	.loc	7 41 23
	c_ole_s	$3, $11
	bc1t	.trax_main.30
	addiu	$10, $9, 1
.trax_main.29:
	j	.trax_main.31
	move	$3, $6
.trax_main.30:
	c_olt_s	$3, $f20
	movf	$3, $6, $fcc0
	c_ole_s	$zero, $11
	movf	$3, $6, $fcc0
.trax_main.31:
	.loc	5 8 16
	c_olt_s	$f13, $6
	bc1f	.trax_main.36
	c_olt_s	$3, $6
.trax_main.33:
	bc1f	.trax_main.36
	c_ole_s	$f13, $3
.trax_main.35:
	sll	$15, $2, 2
	move	$24, $9
	movt	$24, $10, $fcc0
	.loc	8 41 28
	addu	$5, $26, $15
	sw	$24, 0($5)
	movt	$f13, $3, $fcc0
	.loc	8 42 25
	addu	$3, $1, $15
	sw	$f13, 0($3)
	movt	$10, $9, $fcc0
	.loc	8 44 24
	j	.trax_main.24
	addiu	$2, $2, 1
.trax_main.36:
	.loc	5 8 16
	c_olt_s	$f13, $6
	bc1f	.trax_main.38.d
	c_olt_s	$3, $6
.trax_main.37:
	j	.trax_main.24
	move	$10, $9
.trax_main.38:
	c_olt_s	$3, $6
.trax_main.38.d:
	bc1t	.trax_main.24
	nop
	j	.trax_main.59
	nop
.trax_main.41:
	.loc	6 116 25
	blez	$9, .trax_main.59
	.loc	8 34 27
	LOAD	$f13, $8, 7
.trax_main.42:
	move	$f16, $f3
.trax_main.44:
	.loc	4 60 63
	LOAD	$15, $f13, 0
	.loc	4 60 95
	LOAD	$10, $f13, 8
	LOAD	$13, $f13, 2
	.loc	4 60 79
	LOAD	$11, $f13, 7
	LOAD	$f11, $f13, 1
	.loc	4 60 63
	LOAD	$3, $f13, 6
	LOAD	$12, $f13, 3
	.loc	4 22 104
	sub_s	$f19, $10, $13
	.loc	4 22 93
	sub_s	$10, $11, $f11
	.loc	4 60 79
	LOAD	$24, $f13, 4
	.loc	4 22 82
	sub_s	$11, $3, $15
	.loc	4 30 21
	mul_s	$3, $23, $f19
	.loc	4 30 33
	mul_s	$f1, $f31, $10
	.loc	4 30 44
	mul_s	$f0, $f31, $11
	.loc	4 30 56
	mul_s	$f2, $22, $f19
	.loc	4 60 95
	LOAD	$5, $f13, 5
	.loc	4 22 82
	sub_s	$19, $12, $15
	.loc	4 30 33
	sub_s	$3, $3, $f1
	.loc	4 22 93
	sub_s	$f14, $24, $f11
	.loc	4 30 56
	sub_s	$f0, $f0, $f2
	.loc	4 30 67
	mul_s	$12, $22, $10
	.loc	4 30 79
	mul_s	$f1, $23, $11
	.loc	4 26 73
	mul_s	$8, $19, $3
	.loc	4 26 85
	mul_s	$f2, $f14, $f0
	.loc	4 22 104
	sub_s	$24, $5, $13
	.loc	4 30 79
	sub_s	$f1, $12, $f1
	.loc	4 26 85
	add_s	$8, $8, $f2
	.loc	4 26 97
	mul_s	$12, $24, $f1
	add_s	$8, $8, $12
	.loc	6 97 15
	and_m	$12, $8, $f10
	.loc	6 18 26
	c_olt_s	$12, $f9
	bc1f	.trax_main.46.d
	FPINV	$12, $8
.trax_main.45:
	j	.trax_main.55
	move	$10, $6
.trax_main.46:
	FPINV	$12, $8
.trax_main.46.d:
	.loc	4 22 82
	sub_s	$15, $f4, $15
	.loc	4 22 93
	sub_s	$5, $7, $f11
	.loc	4 26 73
	mul_s	$8, $15, $3
	.loc	4 26 85
	mul_s	$f0, $5, $f0
	.loc	4 22 104
	sub_s	$3, $27, $13
	.loc	4 26 85
	add_s	$8, $8, $f0
	.loc	4 26 97
	mul_s	$13, $3, $f1
	add_s	$8, $8, $13
	.loc	6 101 32
	mul_s	$13, $8, $12
	.loc	6 102 13
	c_olt_s	$13, $zero
	bc1f	.trax_main.48.d
	.loc	6 102 25
	c_olt_s	$f12, $13
.trax_main.47:
	.loc	6 102 13
	j	.trax_main.55
	move	$10, $6
.trax_main.48:
	.loc	6 102 25
	c_olt_s	$f12, $13
.trax_main.48.d:
	bc1f	.trax_main.50.d
	.loc	4 30 21
	mul_s	$8, $5, $24
.trax_main.49:
	.loc	6 102 25
	j	.trax_main.55
	move	$10, $6
.trax_main.50:
	.loc	4 30 21
	mul_s	$8, $5, $24
.trax_main.50.d:
	.loc	4 30 33
	mul_s	$f0, $3, $f14
	.loc	4 30 44
	mul_s	$3, $3, $19
	.loc	4 30 56
	mul_s	$f1, $15, $24
	.loc	4 30 33
	sub_s	$24, $8, $f0
	.loc	4 30 56
	sub_s	$3, $3, $f1
	.loc	4 30 67
	mul_s	$8, $15, $f14
	.loc	4 30 79
	mul_s	$15, $5, $19
	.loc	4 26 73
	mul_s	$5, $22, $24
	.loc	4 26 85
	mul_s	$f0, $23, $3
	.loc	4 30 79
	sub_s	$15, $8, $15
	.loc	4 26 85
	add_s	$8, $5, $f0
	.loc	4 26 97
	mul_s	$5, $f31, $15
	add_s	$8, $8, $5
	.loc	6 105 35
	mul_s	$8, $8, $12
	.loc	6 106 13
	c_olt_s	$8, $zero
	bc1f	.trax_main.52.d
	.loc	6 106 25
	add_s	$8, $13, $8
.trax_main.51:
	.loc	6 106 13
	j	.trax_main.55
	move	$10, $6
.trax_main.52:
	.loc	6 106 25
	add_s	$8, $13, $8
.trax_main.52.d:
	.loc	6 106 29
	c_olt_s	$f12, $8
	bc1f	.trax_main.54.d
	.loc	4 26 73
	mul_s	$8, $11, $24
.trax_main.53:
	.loc	6 106 29
	j	.trax_main.55
	move	$10, $6
.trax_main.54:
	.loc	4 26 73
	mul_s	$8, $11, $24
.trax_main.54.d:
	.loc	4 26 85
	mul_s	$10, $10, $3
	.loc	4 26 97
	mul_s	$11, $f19, $15
	.loc	4 26 85
	add_s	$8, $8, $10
	.loc	4 26 97
	add_s	$8, $8, $11
	.loc	6 108 32
	mul_s	$8, $8, $12
	c_olt_s	$8, $f20
	move	$10, $6
	movt	$10, $8, $fcc0
	c_olt_s	$zero, $8
	movf	$10, $6, $fcc0
.trax_main.55:
	c_olt_s	$10, $f20
	addiu	$f16, $f16, 1
	FPMIN	$f20, $10, $f20
	movt	$21, $f13, $fcc0
	.loc	6 116 25
	bne	$f16, $9, .trax_main.44
	addiu	$f13, $f13, 11
.trax_main.59:
	.loc	8 60 23
	beqz	$2, .trax_main.64
	sll	$f16, $2, 2
.trax_main.61:
	addu	$8, $1, $f16
	.loc	8 63 25
	lw	$8, -4($8)
	.loc	8 63 31
	c_olt_s	$8, $f20
	bc1f	.trax_main.63
	addu	$f19, $26, $f16
.trax_main.62:
	.loc	8 66 27
	lw	$10, -4($f19)
	j	.trax_main.24
	addiu	$2, $2, -1
.trax_main.63:
	.loc	8 63 31
	j	.trax_main.59
	addiu	$2, $2, -1
.trax_main.64:
	.loc	1 19 22
	bgez	$21, .trax_main.66
	nop
.trax_main.65:
	lw	$15, 12($sp)
	lw	$26, 32($sp)
	lw	$1, 8($sp)
	lw	$2, 4($sp)
	lw	$3, 16($sp)
	lw	$5, 40($sp)
	j	.trax_main.129
	lw	$f2, 36($sp)
.trax_main.66:
	.loc	4 60 79
	LOAD	$9, $21, 4
	LOAD	$10, $21, 1
	.loc	4 60 95
	LOAD	$11, $21, 8
	LOAD	$12, $21, 2
	LOAD	$13, $21, 5
	.loc	4 60 79
	LOAD	$15, $21, 7
	.loc	4 60 63
	LOAD	$24, $21, 6
	LOAD	$26, $21, 0
	LOAD	$2, $21, 3
	.loc	4 22 93
	sub_s	$9, $9, $10
	.loc	4 22 104
	sub_s	$11, $11, $12
	sub_s	$1, $13, $12
	.loc	4 22 93
	sub_s	$12, $15, $10
	.loc	4 22 82
	sub_s	$13, $24, $26
	sub_s	$15, $2, $26
	.loc	4 30 21
	mul_s	$8, $9, $11
	.loc	4 30 33
	mul_s	$10, $1, $12
	.loc	4 30 44
	mul_s	$24, $1, $13
	.loc	4 30 56
	mul_s	$11, $15, $11
	.loc	4 30 33
	sub_s	$10, $8, $10
	.loc	4 30 56
	sub_s	$11, $24, $11
	.loc	4 30 67
	mul_s	$8, $15, $12
	.loc	4 30 79
	mul_s	$9, $9, $13
	.loc	4 26 73
	mul_s	$12, $10, $10
	.loc	4 26 85
	mul_s	$13, $11, $11
	.loc	4 30 79
	sub_s	$9, $8, $9
	.loc	4 26 85
	add_s	$8, $12, $13
	.loc	4 26 97
	mul_s	$12, $9, $9
	add_s	$8, $8, $12
	FPINVSQRT	$12, $8
	.loc	4 24 78
	mul_s	$1, $10, $12
	.loc	4 24 87
	mul_s	$26, $11, $12
	.loc	4 26 73
	mul_s	$8, $1, $22
	.loc	4 26 85
	mul_s	$10, $26, $23
	.loc	4 24 96
	mul_s	$9, $9, $12
	.loc	4 26 85
	add_s	$8, $8, $10
	.loc	4 26 97
	mul_s	$10, $9, $f31
	add_s	$8, $8, $10
	.loc	3 25 98
	c_olt_s	$zero, $8
	bc1f	.trax_main.69.d
	.loc	4 36 27
	mul_s	$8, $22, $f20
.trax_main.68:
	.loc	4 25 62
	neg_s	$1, $1
	.loc	4 25 68
	neg_s	$26, $26
	.loc	4 25 74
	neg_s	$9, $9
.trax_main.69:
	.loc	4 36 27
	mul_s	$8, $22, $f20
.trax_main.69.d:
	.loc	4 36 42
	mul_s	$10, $23, $f20
	.loc	4 36 27
	add_s	$f16, $f4, $8
	.loc	4 36 42
	add_s	$2, $7, $10
	.loc	4 36 57
	mul_s	$8, $f31, $f20
	lw	$11, 28($sp)
	.loc	4 22 82
	sub_s	$10, $11, $f16
	lw	$f1, 24($sp)
	.loc	4 22 93
	sub_s	$11, $f1, $2
	.loc	4 36 57
	add_s	$f13, $27, $8
	.loc	4 26 73
	mul_s	$8, $10, $10
	.loc	4 26 85
	mul_s	$13, $11, $11
	lw	$f19, 20($sp)
	.loc	4 22 104
	sub_s	$12, $f19, $f13
	.loc	4 26 85
	add_s	$8, $8, $13
	.loc	4 26 97
	mul_s	$13, $12, $12
	add_s	$8, $8, $13
	FPINVSQRT	$13, $8
	.loc	4 51 71
	FPSQRT	$23, $8
	.loc	4 24 78
	mul_s	$fp, $10, $13
	.loc	4 24 87
	mul_s	$f20, $11, $13
	.loc	4 26 73
	mul_s	$8, $1, $fp
	.loc	4 26 85
	mul_s	$10, $26, $f20
	.loc	4 24 96
	mul_s	$f21, $12, $13
	.loc	4 26 85
	add_s	$8, $8, $10
	.loc	4 26 97
	mul_s	$10, $9, $f21
	add_s	$22, $8, $10
	.loc	9 60 16
	c_ole_s	$22, $zero
	bc1f	.trax_main.71.d
	.loc	6 54 22
	and_m	$8, $fp, $f10
.trax_main.70:
	.loc	9 60 16
	j	.trax_main.128
	move	$22, $f3
.trax_main.71:
	.loc	6 54 22
	and_m	$8, $fp, $f10
.trax_main.71.d:
	.loc	6 54 43
	and_m	$10, $f20, $f10
	.loc	6 55 17
	c_olt_s	$10, $8
	bc1f	.trax_main.73
	nop
.trax_main.72:
	and_m	$10, $f21, $f10
	c_olt_s	$10, $8
	move	$8, $17
	.loc	6 55 28
	j	.trax_main.74
	movt	$8, $f3, $fcc0
.trax_main.73:
	.loc	6 54 64
	and_m	$8, $f21, $f10
	c_olt_s	$8, $10
	move	$8, $17
	movt	$8, $4, $fcc0
.trax_main.74:
	FPINV	$f22, $f21
	FPINV	$f24, $f20
	FPINV	$f25, $fp
	.loc	3 34 29
	and_m	$8, $f16, $f10
	.loc	3 34 41
	and_m	$10, $2, $f10
	FPMAX	$8, $8, $10
	.loc	3 34 54
	and_m	$10, $f13, $f10
	FPMAX	$8, $8, $10
	mul_s	$10, $8, $16
	c_olt_s	$f22, $zero
	move	$f26, $f3
	movt	$f26, $f18, $fcc0
	c_olt_s	$f24, $zero
	move	$f27, $f3
	movt	$f27, $f18, $fcc0
	c_olt_s	$f25, $zero
	move	$f28, $f3
	movt	$f28, $f18, $fcc0
	add_s	$11, $10, $16
	subu	$f31, $f18, $f28
	subu	$f29, $f15, $f27
	.loc	7 35 75
	addu	$8, $25, $f31
	.loc	4 36 27
	mul_s	$13, $1, $11
	subu	$f30, $f23, $f26
	.loc	7 36 79
	addu	$12, $25, $f29
	.loc	7 35 75
	LOAD	$10, $8, 0
	.loc	4 36 42
	mul_s	$15, $26, $11
	.loc	7 35 29
	addu	$24, $25, $f28
	.loc	7 37 79
	addu	$1, $25, $f30
	.loc	7 36 79
	LOAD	$12, $12, 0
	.loc	4 36 57
	mul_s	$5, $9, $11
	addu	$3, $25, $f27
	.loc	7 35 29
	LOAD	$24, $24, 0
	.loc	4 36 27
	add_s	$26, $f16, $13
	.loc	7 37 79
	LOAD	$9, $1, 0
	addu	$f11, $25, $f26
	.loc	7 36 34
	LOAD	$f0, $3, 1
	.loc	4 36 42
	add_s	$1, $2, $15
	.loc	7 37 34
	LOAD	$f5, $f11, 2
	.loc	4 36 57
	add_s	$2, $f13, $5
	.loc	7 35 81
	sub_s	$8, $10, $26
	.loc	7 36 85
	sub_s	$10, $12, $1
	.loc	7 35 35
	sub_s	$3, $24, $26
	.loc	7 37 85
	sub_s	$15, $9, $2
	.loc	7 35 92
	mul_s	$9, $8, $f25
	.loc	7 36 39
	sub_s	$f13, $f0, $1
	.loc	7 36 96
	mul_s	$10, $10, $f24
	.loc	7 37 39
	sub_s	$f11, $f5, $2
	.loc	7 35 46
	mul_s	$f0, $3, $f25
	.loc	7 37 96
	mul_s	$11, $15, $f22
	FPMIN	$12, $9, $6
	.loc	7 36 50
	mul_s	$f2, $f13, $f24
	.loc	5 8 16
	FPMIN	$12, $10, $12
	.loc	7 37 50
	mul_s	$f5, $f11, $f22
	FPMAX	$f7, $f0, $f17
	.loc	5 8 16
	FPMIN	$13, $11, $12
	FPMAX	$f7, $f2, $f7
	mul_s	$24, $13, $f8
	FPMAX	$15, $f5, $f7
	.loc	7 41 23
	c_ole_s	$15, $24
	bc1f	.trax_main.127
	move	$8, $f3
.trax_main.76:
	.loc	7 41 41
	c_ole_s	$zero, $24
	bc1f	.trax_main.127
	move	$8, $f3
.trax_main.78:
	.loc	7 41 58
	c_olt_s	$15, $23
	bc1f	.trax_main.127
	move	$8, $f3
.trax_main.80:
	.loc	8 88 39
	addiu	$19, $sp, 608
	.loc	5 8 16
	c_ole_s	$6, $15
	bc1t	.trax_main.127
	move	$8, $f3
.trax_main.82:
	move	$9, $f3
	move	$10, $f3
.trax_main.83:
	sll	$5, $10, 3
	.loc	8 81 30
	addu	$15, $25, $5
	.loc	8 82 27
	LOAD	$f13, $15, 6
	.loc	8 84 21
	bgez	$f13, .trax_main.101
	nop
.trax_main.84:
	LOAD	$f13, $15, 7
	sll	$3, $f13, 3
	.loc	8 85 51
	addu	$15, $25, $3
	.loc	7 35 75
	addu	$10, $15, $f31
	.loc	7 36 79
	addu	$f19, $15, $f29
	.loc	7 35 75
	LOAD	$24, $10, 0
	.loc	7 35 29
	addu	$11, $15, $f28
	.loc	7 37 79
	addu	$13, $15, $f30
	.loc	7 36 79
	LOAD	$3, $f19, 0
	addu	$12, $15, $f27
	.loc	7 35 29
	LOAD	$f0, $11, 0
	.loc	7 37 79
	LOAD	$f5, $13, 0
	addu	$15, $15, $f26
	.loc	7 36 34
	LOAD	$5, $12, 1
	.loc	7 37 34
	LOAD	$f2, $15, 2
	.loc	7 35 81
	sub_s	$8, $24, $26
	.loc	7 36 85
	sub_s	$f11, $3, $1
	.loc	7 35 35
	sub_s	$f0, $f0, $26
	.loc	7 37 85
	sub_s	$3, $f5, $2
	.loc	7 35 92
	mul_s	$24, $8, $f25
	.loc	7 36 39
	sub_s	$f5, $5, $1
	.loc	7 36 96
	mul_s	$5, $f11, $f24
	.loc	7 37 39
	sub_s	$f11, $f2, $2
	.loc	7 35 46
	mul_s	$f2, $f0, $f25
	.loc	7 37 96
	mul_s	$3, $3, $f22
	FPMIN	$24, $24, $6
	.loc	7 36 50
	mul_s	$f5, $f5, $f24
	.loc	5 8 16
	FPMIN	$24, $5, $24
	.loc	7 37 50
	mul_s	$f11, $f11, $f22
	FPMAX	$f7, $f2, $f17
	.loc	5 8 16
	FPMIN	$24, $3, $24
	FPMAX	$f7, $f5, $f7
	mul_s	$24, $24, $f8
	FPMAX	$f16, $f11, $f7
	.loc	7 41 23
	c_ole_s	$f16, $24
	bc1t	.trax_main.86.d
	c_olt_s	$f16, $23
.trax_main.85:
	j	.trax_main.87
	move	$f16, $6
.trax_main.86:
	c_olt_s	$f16, $23
.trax_main.86.d:
	movf	$f16, $6, $fcc0
	c_ole_s	$zero, $24
	movf	$f16, $6, $fcc0
.trax_main.87:
	.loc	7 35 75
	LOAD	$f2, $10, 8
	.loc	7 36 79
	LOAD	$24, $f19, 8
	.loc	7 35 29
	LOAD	$5, $11, 8
	.loc	7 37 79
	LOAD	$10, $13, 8
	.loc	7 36 34
	LOAD	$3, $12, 9
	.loc	7 37 34
	LOAD	$f0, $15, 10
	.loc	7 35 81
	sub_s	$11, $f2, $26
	.loc	7 36 85
	sub_s	$8, $24, $1
	.loc	7 35 35
	sub_s	$5, $5, $26
	.loc	7 37 85
	sub_s	$12, $10, $2
	.loc	7 35 92
	mul_s	$10, $11, $f25
	.loc	7 36 39
	sub_s	$f2, $3, $1
	.loc	7 36 96
	mul_s	$11, $8, $f24
	.loc	7 37 39
	sub_s	$f11, $f0, $2
	.loc	7 35 46
	mul_s	$f0, $5, $f25
	.loc	7 37 96
	mul_s	$12, $12, $f22
	FPMIN	$8, $10, $6
	.loc	7 36 50
	mul_s	$f5, $f2, $f24
	.loc	5 8 16
	FPMIN	$8, $11, $8
	.loc	7 37 50
	mul_s	$f2, $f11, $f22
	FPMAX	$f7, $f0, $f17
	.loc	5 8 16
	FPMIN	$8, $12, $8
	FPMAX	$f5, $f5, $f7
	mul_s	$12, $8, $f8
	FPMAX	$11, $f2, $f5
	.loc	7 41 23
	c_ole_s	$11, $12
	bc1t	.trax_main.89
	addiu	$10, $f13, 1
.trax_main.88:
	j	.trax_main.90
	move	$11, $6
.trax_main.89:
	c_olt_s	$11, $23
	movf	$11, $6, $fcc0
	c_ole_s	$zero, $12
	movf	$11, $6, $fcc0
.trax_main.90:
	.loc	8 87 17
	c_olt_s	$f16, $6
	bc1f	.trax_main.95
	.loc	8 87 23
	c_olt_s	$11, $6
.trax_main.92:
	bc1f	.trax_main.95
	sll	$3, $9, 2
.trax_main.94:
	.loc	8 88 23
	addu	$3, $19, $3
	sw	$10, 0($3)
	addiu	$9, $9, 1
	.loc	8 89 24
	j	.trax_main.83
	move	$10, $f13
.trax_main.95:
	.loc	8 92 17
	c_olt_s	$f16, $6
	bc1t	.trax_main.100
	.loc	8 92 23
	c_olt_s	$11, $6
.trax_main.97:
	bc1f	.trax_main.124
	nop
.trax_main.100:
	c_olt_s	$f16, $6
	.loc	8 93 24
	j	.trax_main.83
	movt	$10, $f13, $fcc0
.trax_main.101:
	.loc	8 97 33
	blez	$f13, .trax_main.124
	.loc	8 83 27
	LOAD	$f16, $15, 7
.trax_main.102:
	move	$f19, $f3
.trax_main.104:
	.loc	4 60 63
	LOAD	$f14, $f16, 0
	.loc	4 60 95
	LOAD	$10, $f16, 8
	LOAD	$15, $f16, 2
	.loc	4 60 79
	LOAD	$11, $f16, 7
	LOAD	$3, $f16, 1
	.loc	4 60 63
	LOAD	$13, $f16, 6
	LOAD	$12, $f16, 3
	.loc	4 22 104
	sub_s	$10, $10, $15
	.loc	4 22 93
	sub_s	$11, $11, $3
	.loc	4 60 79
	LOAD	$5, $f16, 4
	.loc	4 22 82
	sub_s	$13, $13, $f14
	.loc	4 30 21
	mul_s	$f0, $f20, $10
	.loc	4 30 33
	mul_s	$f11, $f21, $11
	.loc	4 30 44
	mul_s	$f2, $f21, $13
	.loc	4 30 56
	mul_s	$8, $fp, $10
	.loc	4 60 95
	LOAD	$f5, $f16, 5
	.loc	4 22 82
	sub_s	$24, $12, $f14
	.loc	4 30 33
	sub_s	$f0, $f0, $f11
	.loc	4 22 93
	sub_s	$f11, $5, $3
	.loc	4 30 56
	sub_s	$f2, $f2, $8
	.loc	4 30 67
	mul_s	$8, $fp, $11
	.loc	4 30 79
	mul_s	$f7, $f20, $13
	.loc	4 26 73
	mul_s	$12, $24, $f0
	.loc	4 26 85
	mul_s	$f1, $f11, $f2
	.loc	4 22 104
	sub_s	$5, $f5, $15
	.loc	4 30 79
	sub_s	$f5, $8, $f7
	.loc	4 26 85
	add_s	$8, $12, $f1
	.loc	4 26 97
	mul_s	$12, $5, $f5
	add_s	$8, $8, $12
	.loc	6 97 15
	and_m	$12, $8, $f10
	.loc	6 18 26
	c_olt_s	$12, $f9
	bc1t	.trax_main.121
	FPINV	$12, $8
.trax_main.106:
	.loc	4 22 82
	sub_s	$f14, $26, $f14
	.loc	4 22 93
	sub_s	$3, $1, $3
	.loc	4 26 73
	mul_s	$8, $f14, $f0
	.loc	4 26 85
	mul_s	$f1, $3, $f2
	.loc	4 22 104
	sub_s	$f0, $2, $15
	.loc	4 26 85
	add_s	$8, $8, $f1
	.loc	4 26 97
	mul_s	$15, $f0, $f5
	add_s	$8, $8, $15
	.loc	6 101 32
	mul_s	$15, $8, $12
	.loc	6 102 13
	c_olt_s	$15, $zero
	bc1t	.trax_main.121
	.loc	6 102 25
	c_olt_s	$f12, $15
.trax_main.108:
	bc1t	.trax_main.121
	.loc	4 30 21
	mul_s	$f2, $3, $5
.trax_main.110:
	.loc	4 30 33
	mul_s	$f1, $f0, $f11
	.loc	4 30 44
	mul_s	$8, $f0, $24
	.loc	4 30 56
	mul_s	$f0, $f14, $5
	.loc	4 30 33
	sub_s	$5, $f2, $f1
	.loc	4 30 56
	sub_s	$f0, $8, $f0
	.loc	4 30 67
	mul_s	$8, $f14, $f11
	.loc	4 30 79
	mul_s	$24, $3, $24
	.loc	4 26 73
	mul_s	$3, $fp, $5
	.loc	4 26 85
	mul_s	$f1, $f20, $f0
	.loc	4 30 79
	sub_s	$24, $8, $24
	.loc	4 26 85
	add_s	$8, $3, $f1
	.loc	4 26 97
	mul_s	$3, $f21, $24
	add_s	$8, $8, $3
	.loc	6 105 35
	mul_s	$8, $8, $12
	.loc	6 106 13
	c_olt_s	$8, $zero
	bc1t	.trax_main.121
	.loc	6 106 25
	add_s	$8, $15, $8
.trax_main.112:
	.loc	6 106 29
	c_olt_s	$f12, $8
	bc1t	.trax_main.121
	.loc	4 26 73
	mul_s	$8, $13, $5
.trax_main.114:
	.loc	4 26 85
	mul_s	$11, $11, $f0
	.loc	4 26 97
	mul_s	$10, $10, $24
	.loc	4 26 85
	add_s	$8, $8, $11
	.loc	4 26 97
	add_s	$8, $8, $10
	.loc	6 108 32
	mul_s	$8, $8, $12
	.loc	6 109 17
	c_olt_s	$zero, $8
	bc1f	.trax_main.121
	.loc	6 109 28
	c_olt_s	$8, $23
.trax_main.116:
	bc1f	.trax_main.121
	.loc	5 8 16
	c_olt_s	$8, $6
.trax_main.118:
	bc1t	.trax_main.127
	move	$8, $4
.trax_main.121:
	addiu	$f19, $f19, 1
	.loc	8 97 33
	bne	$f19, $f13, .trax_main.104
	addiu	$f16, $f16, 11
.trax_main.124:
	.loc	8 102 19
	beqz	$9, .trax_main.127
	move	$8, $f3
.trax_main.126:
	sll	$3, $9, 2
	addu	$3, $19, $3
	.loc	8 104 22
	lw	$10, -4($3)
	j	.trax_main.83
	addiu	$9, $9, -1
.trax_main.127:
	movn	$22, $f3, $8
.trax_main.128:
	.loc	6 33 54
	LOAD	$8, $21, 10
	lw	$1, 8($sp)
	mul_s	$9, $1, $22
	lw	$3, 16($sp)
	mul	$8, $8, $3
	lw	$15, 12($sp)
	.loc	3 18 90
	addu	$11, $15, $8
	.loc	4 60 63
	LOAD	$8, $11, 4
	.loc	4 60 79
	LOAD	$10, $11, 5
	.loc	4 60 95
	LOAD	$11, $11, 6
	lw	$2, 4($sp)
	add_s	$9, $2, $9
	.loc	4 24 78
	mul_s	$26, $8, $9
	.loc	4 24 87
	mul_s	$f2, $10, $9
	.loc	4 24 96
	mul_s	$5, $11, $9
.trax_main.129:
	FPMIN	$8, $26, $f12
	mul	$9, $14, $f18
	FPMAX	$8, $8, $zero
	lw	$f0, 0($sp)
	.loc	4 65 22
	addu	$9, $f0, $9
	FPMIN	$10, $f2, $f12
	.loc	4 66 20
	STORE	$9, $8, 0
	FPMAX	$8, $10, $zero
	FPMIN	$10, $5, $f12
	.loc	4 67 20
	STORE	$9, $8, 1
	FPMAX	$8, $10, $zero
	.loc	4 68 20
	STORE	$9, $8, 2
	.loc	1 15 69
	ATOMIC_INC	$14, $zero
	.loc	1 15 47
	slt	$8, $14, $f6
	beqz	$8, .trax_main.132
	nop
.trax_main.130:
	lw	$8, 92($sp)
	sw	$f0, 0($sp)
	sw	$2, 4($sp)
	sw	$1, 8($sp)
	sw	$15, 12($sp)
	j	.trax_main.3
	sw	$3, 16($sp)
.trax_main.132:
	jr	$ra
	addiu	$sp, $sp, 864
.TRaX_INIT:
