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
	.file	5 "runtime/box.h"
	.file	6 "runtime/ray.h"
	.file	7 "runtime/triangle.h"
	.file	8 "runtime/bvh.h"
	.file	9 "runtime/fmath.h"
	.file	10 "runtime/scene.h"
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -960
	.loc	1 15 30
	ATOMIC_INC	$f4, $zero
	sw	$f4, 0($sp)
	.loc	2 91 50
	LOAD	$1, $zero, 10
	.loc	3 32 67
	LOAD	$27, $zero, 11
	.loc	2 92 49
	LOAD	$26, $zero, 12
	.loc	2 84 48
	LOAD	$f2, $zero, 1
	.loc	4 53 63
	LOAD	$f9, $1, 0
	.loc	4 53 79
	LOAD	$f12, $1, 1
	.loc	4 53 95
	LOAD	$f14, $1, 2
	.loc	2 85 48
	LOAD	$f3, $zero, 4
	.loc	5 31 26
	sub_s	$f4, $f9, $f9
	.loc	5 31 48
	sub_s	$f5, $f12, $f12
	.loc	4 53 63
	LOAD	$15, $1, 12
	sw	$15, 176($sp)
	LOAD	$25, $1, 15
	sw	$25, 180($sp)
	.loc	2 86 53
	LOAD	$6, $zero, 2
	sw	$6, 184($sp)
	.loc	4 53 63
	LOAD	$13, $1, 18
	sw	$13, 164($sp)
	.loc	2 87 53
	LOAD	$14, $zero, 5
	sw	$14, 168($sp)
	.loc	4 53 79
	LOAD	$13, $1, 13
	sw	$13, 156($sp)
	LOAD	$10, $1, 16
	sw	$10, 160($sp)
	LOAD	$8, $1, 19
	sw	$8, 152($sp)
	.loc	4 53 95
	LOAD	$25, $1, 14
	sw	$25, 144($sp)
	LOAD	$8, $1, 17
	sw	$8, 148($sp)
	LOAD	$2, $1, 20
	sw	$2, 140($sp)
	.loc	5 31 48
	add_s	$f13, $f4, $f5
	.loc	5 31 70
	sub_s	$f15, $f14, $f14
	.loc	2 89 47
	LOAD	$1, $zero, 8
	.loc	4 53 63
	LOAD	$4, $27, 0
	sw	$4, 116($sp)
	.loc	4 53 79
	LOAD	$5, $27, 1
	sw	$5, 120($sp)
	.loc	4 53 95
	LOAD	$f23, $27, 2
	sw	$f23, 124($sp)
	.loc	4 53 63
	LOAD	$f17, $26, 0
	sw	$f17, 84($sp)
	.loc	4 53 79
	LOAD	$24, $26, 1
	sw	$24, 80($sp)
	.loc	4 53 95
	LOAD	$f16, $26, 2
	sw	$f16, 76($sp)
	.loc	2 90 53
	LOAD	$7, $zero, 9
	sw	$7, 32($sp)
	.loc	2 88 55
	LOAD	$8, $zero, 7
	sw	$8, 16($sp)
	LOADIMM	$f0, 2139095040
	.loc	6 10 25
	LOADIMM	$16, 1
	sw	$16, 48($sp)
	.loc	1 15 47
	mul	$f27, $f2, $f3
	sw	$f2, 188($sp)
	.loc	5 31 70
	add_s	$f6, $f13, $f15
	sw	$f6, 136($sp)
	.loc	5 44 36
	c_ole_s	$zero, $f0
	LOADIMM	$23, 1065353216
	sw	$23, 12($sp)
	LOADIMM	$f18, 3
	sw	$f18, 20($sp)
	LOADIMM	$f7, 1045220557
	sw	$f7, 24($sp)
	LOADIMM	$f8, 1061997773
	sw	$f8, 28($sp)
	LOADIMM	$f15, 25
	sw	$f15, 36($sp)
	LOADIMM	$f19, 0
	sw	$f19, 40($sp)
	LOADIMM	$f11, 1065353219
	.loc	7 227 108
	LOADIMM	$f13, 2147483647
	LOADIMM	$17, 1077936128
	sw	$17, 52($sp)
	LOADIMM	$f19, 876609538
	LOADIMM	$f10, 1073741824
	sw	$f10, 56($sp)
	LOADIMM	$21, 882900995
	LOADIMM	$fp, 872415233
	sw	$fp, 60($sp)
	LOADIMM	$18, 1166018560
	LOADIMM	$20, 4
	sw	$20, 64($sp)
	LOADIMM	$22, 5
	sw	$22, 68($sp)
	LOADIMM	$f24, 2
	lw	$f4, 0($sp)
	sw	$f24, 72($sp)
	.loc	1 15 47
	slt	$8, $f4, $f27
	sw	$f27, 8($sp)
	LOADIMM	$f20, 528482304
	sw	$f20, 88($sp)
	LOADIMM	$f1, 864026625
	sw	$f1, 92($sp)
	LOADIMM	$f21, 1602224128
	sw	$f21, 96($sp)
	.loc	3 47 13
	LOADIMM	$f22, 226492416
	sw	$f22, 100($sp)
	.loc	3 45 13
	LOADIMM	$f5, 16777216
	sw	$f5, 104($sp)
	LOADIMM	$9, 887095302
	sw	$9, 108($sp)
	LOADIMM	$20, 1056964608
	sw	$20, 172($sp)
	move	$9, $16
	.loc	5 44 36
	movf	$9, $zero, $fcc0
	sw	$9, 132($sp)
	.loc	6 27 14
	negu	$f28, $16
	.loc	1 15 47
	beqz	$8, .trax_main.253
	sw	$f28, 128($sp)
.trax_main.1:
	lw	$f2, 188($sp)
	lw	$f4, 0($sp)
.trax_main.3:
	.loc	1 16 23
	div	$zero, $f4, $f2
	sw	$f2, 188($sp)
	mfhi	$25
	.loc	6 53 24
	cvt_s_w	$25, $25
	.loc	1 16 39
	mflo	$10
	lw	$20, 172($sp)
	add_s	$26, $25, $20
	.loc	6 54 24
	cvt_s_w	$10, $10
	lw	$f10, 56($sp)
	mul_s	$26, $26, $f10
	add_s	$11, $10, $20
	lw	$6, 184($sp)
	.loc	6 53 43
	mul_s	$27, $26, $6
	mul_s	$11, $11, $f10
	lw	$23, 12($sp)
	sub_s	$8, $27, $23
	lw	$14, 168($sp)
	.loc	6 54 43
	mul_s	$12, $11, $14
	lw	$26, 180($sp)
	.loc	4 25 78
	mul_s	$2, $26, $8
	sub_s	$10, $12, $23
	lw	$9, 160($sp)
	.loc	4 25 87
	mul_s	$11, $9, $8
	lw	$15, 176($sp)
	.loc	4 22 82
	add_s	$13, $15, $2
	lw	$9, 164($sp)
	.loc	4 25 78
	mul_s	$15, $9, $10
	lw	$12, 156($sp)
	.loc	4 22 93
	add_s	$9, $12, $11
	lw	$12, 152($sp)
	.loc	4 25 87
	mul_s	$11, $12, $10
	lw	$27, 148($sp)
	.loc	4 25 96
	mul_s	$12, $27, $8
	.loc	4 22 82
	add_s	$8, $13, $15
	.loc	4 22 93
	add_s	$9, $9, $11
	lw	$25, 144($sp)
	.loc	4 22 104
	add_s	$11, $25, $12
	lw	$2, 140($sp)
	.loc	4 25 96
	mul_s	$10, $2, $10
	.loc	4 27 73
	mul_s	$14, $8, $8
	.loc	4 27 85
	mul_s	$24, $9, $9
	.loc	4 22 104
	add_s	$f15, $11, $10
	.loc	4 27 85
	add_s	$10, $14, $24
	.loc	4 27 97
	mul_s	$11, $f15, $f15
	add_s	$10, $10, $11
	FPINVSQRT	$f18, $10
	.loc	4 25 78
	mul_s	$f26, $8, $f18
	.loc	4 25 87
	mul_s	$f29, $9, $f18
	.loc	7 94 22
	and_m	$f30, $f26, $f13
	.loc	7 94 43
	and_m	$27, $f29, $f13
	.loc	7 95 18
	c_ole_s	$27, $f30
	bc1t	.trax_main.5
	sw	$f30, 112($sp)
.trax_main.4:
	j	.trax_main.8
	sw	$f30, 112($sp)
.trax_main.5:
	.loc	4 25 96
	mul_s	$13, $f15, $f18
	.loc	7 94 64
	and_m	$13, $13, $f13
	.loc	7 95 30
	c_ole_s	$13, $f30
	bc1f	.trax_main.8
	sw	$f30, 112($sp)
.trax_main.6:
	j	.trax_main.9
	lw	$8, 40($sp)
.trax_main.8:
	mul_s	$24, $f15, $f18
	and_m	$24, $24, $f13
	c_ole_s	$24, $27
	lw	$16, 48($sp)
	lw	$f24, 72($sp)
	move	$8, $f24
	movt	$8, $16, $fcc0
.trax_main.9:
	.loc	7 89 64
	beqz	$8, .trax_main.12
	move	$9, $f26
.trax_main.11:
	mul_s	$9, $f15, $f18
	xori	$2, $8, 1
	movz	$9, $f29, $2
.trax_main.12:
	addiu	$14, $8, 1
	xori	$3, $8, 2
	lw	$10, 40($sp)
	movz	$14, $10, $3
	addiu	$13, $14, 1
	xori	$4, $14, 2
	lw	$15, 40($sp)
	movz	$13, $15, $4
	c_olt_s	$9, $zero
	move	$5, $14
	movt	$5, $13, $fcc0
	beqz	$5, .trax_main.15
	move	$6, $f26
.trax_main.14:
	mul_s	$6, $f15, $f18
	xori	$f1, $5, 1
	movz	$6, $f29, $f1
.trax_main.15:
	c_olt_s	$9, $zero
	movt	$13, $14, $fcc0
	beqz	$13, .trax_main.18
	move	$7, $f26
.trax_main.17:
	mul_s	$7, $f15, $f18
	xori	$f4, $13, 1
	movz	$7, $f29, $f4
.trax_main.18:
	.loc	5 31 92
	sub_s	$f4, $f26, $f26
	.loc	5 31 114
	sub_s	$f3, $f29, $f29
	lw	$f6, 136($sp)
	.loc	5 31 92
	add_s	$f4, $f6, $f4
	mul_s	$4, $f15, $f18
	.loc	5 31 114
	add_s	$f1, $f4, $f3
	.loc	5 31 136
	sub_s	$f3, $4, $4
	add_s	$f2, $f1, $f3
	.loc	5 32 17
	c_eq_s	$f2, $zero
	bc1t	.trax_main.20
	nop
.trax_main.19:
	lw	$10, 40($sp)
	lw	$11, 132($sp)
	lw	$f17, 40($sp)
	j	.trax_main.21
	sw	$27, 4($sp)
.trax_main.20:
	lw	$f30, 112($sp)
	.loc	5 32 48
	add_s	$f3, $f30, $27
	sw	$27, 4($sp)
	and_m	$f5, $4, $f13
	.loc	5 32 65
	add_s	$f4, $f3, $f5
	c_olt_s	$zero, $f4
	lw	$16, 48($sp)
	move	$f17, $16
	movf	$f17, $zero, $fcc0
	lw	$10, 40($sp)
	lw	$11, 132($sp)
.trax_main.21:
	lw	$10, 40($sp)
	move	$f5, $11
	movz	$f5, $10, $f17
	.loc	8 30 34
	bnez	$f5, .trax_main.23
	sw	$11, 132($sp)
.trax_main.22:
	move	$f8, $f0
	j	.trax_main.84
	lw	$f25, 128($sp)
.trax_main.23:
	FPINV	$10, $4
	FPINV	$11, $f29
	FPINV	$26, $f26
	c_olt_s	$10, $zero
	lw	$12, 40($sp)
	lw	$f18, 20($sp)
	movt	$12, $f18, $fcc0
	c_olt_s	$11, $zero
	lw	$14, 40($sp)
	movt	$14, $f18, $fcc0
	c_olt_s	$26, $zero
	lw	$15, 40($sp)
	movt	$15, $f18, $fcc0
	subu	$25, $f18, $15
	lw	$20, 64($sp)
	subu	$27, $20, $14
	.loc	5 71 75
	addu	$f1, $1, $25
	lw	$22, 68($sp)
	subu	$2, $22, $12
	.loc	5 72 79
	addu	$f3, $1, $27
	.loc	5 71 75
	LOAD	$f2, $f1, 0
	.loc	5 71 29
	addu	$f16, $1, $15
	.loc	5 73 79
	addu	$f10, $1, $2
	.loc	5 72 79
	LOAD	$f5, $f3, 0
	addu	$24, $1, $14
	.loc	5 71 29
	LOAD	$f3, $f16, 0
	.loc	5 73 79
	LOAD	$f15, $f10, 0
	addu	$3, $1, $12
	.loc	5 72 34
	LOAD	$f1, $24, 1
	.loc	5 73 34
	LOAD	$24, $3, 2
	.loc	5 71 81
	sub_s	$f7, $f2, $f9
	.loc	5 72 85
	sub_s	$f16, $f5, $f12
	.loc	5 71 35
	sub_s	$f2, $f3, $f9
	.loc	5 73 85
	sub_s	$f18, $f15, $f14
	.loc	5 71 92
	mul_s	$f10, $f7, $26
	.loc	5 72 39
	sub_s	$f1, $f1, $f12
	.loc	5 72 96
	mul_s	$f16, $f16, $11
	.loc	5 73 39
	sub_s	$24, $24, $f14
	.loc	5 71 46
	mul_s	$f2, $f2, $26
	.loc	5 73 96
	mul_s	$f3, $f18, $10
	mul_s	$f15, $f10, $f11
	.loc	5 72 50
	mul_s	$f1, $f1, $11
	mul_s	$f16, $f16, $f11
	.loc	5 73 50
	mul_s	$24, $24, $10
	FPMAX	$3, $f2, $zero
	mul_s	$f17, $f3, $f11
	FPMIN	$f2, $f15, $f0
	.loc	5 75 36
	FPMAX	$3, $f1, $3
	.loc	5 76 36
	FPMIN	$f1, $f16, $f2
	.loc	5 75 36
	FPMAX	$f18, $24, $3
	.loc	5 76 36
	FPMIN	$24, $f17, $f1
	.loc	5 87 12
	c_ole_s	$f18, $24
	bc1t	.trax_main.25
	move	$f8, $f0
.trax_main.24:
	j	.trax_main.84
	lw	$f25, 128($sp)
.trax_main.25:
	.loc	6 10 25
	c_ole_s	$f0, $f18
	bc1f	.trax_main.27
	move	$f8, $f0
.trax_main.26:
	j	.trax_main.84
	lw	$f25, 128($sp)
.trax_main.27:
	.loc	9 48 16
	div_s	$6, $6, $9
	div_s	$7, $7, $9
	FPINV	$f3, $9
	xori	$9, $5, 1
	xori	$24, $8, 1
	xori	$3, $13, 1
	move	$f6, $f14
	movz	$f6, $f12, $9
	move	$f7, $f14
	movz	$f7, $f12, $24
	move	$f23, $f14
	movz	$f23, $f12, $3
	movz	$f6, $f9, $5
	movz	$f7, $f9, $8
	movz	$f23, $f9, $13
	.loc	8 42 57
	addiu	$f28, $sp, 192
	.loc	8 43 47
	addiu	$f31, $sp, 448
	lw	$9, 40($sp)
	move	$f8, $f0
	lw	$f15, 40($sp)
	lw	$f25, 128($sp)
.trax_main.28:
	sll	$9, $9, 3
	.loc	8 33 30
	addu	$9, $1, $9
	.loc	8 34 27
	LOAD	$24, $9, 6
	.loc	8 36 21
	bgez	$24, .trax_main.39
	nop
.trax_main.29:
	LOAD	$9, $9, 7
	sll	$24, $9, 3
	.loc	8 37 52
	addu	$f17, $1, $24
	.loc	5 71 75
	addu	$f2, $f17, $25
	.loc	5 72 79
	addu	$f5, $f17, $27
	.loc	5 71 75
	LOAD	$f18, $f2, 0
	.loc	5 71 29
	addu	$24, $f17, $15
	.loc	5 73 79
	addu	$f16, $f17, $2
	.loc	5 72 79
	LOAD	$f10, $f5, 0
	addu	$f4, $f17, $14
	.loc	5 71 29
	LOAD	$f24, $24, 0
	.loc	5 73 79
	LOAD	$22, $f16, 0
	addu	$f17, $f17, $12
	.loc	5 72 34
	LOAD	$16, $f4, 1
	.loc	5 73 34
	LOAD	$f1, $f17, 2
	.loc	5 71 81
	sub_s	$17, $f18, $f9
	.loc	5 72 85
	sub_s	$3, $f10, $f12
	.loc	5 71 35
	sub_s	$f18, $f24, $f9
	.loc	5 73 85
	sub_s	$f22, $22, $f14
	.loc	5 71 92
	mul_s	$19, $17, $26
	.loc	5 72 39
	sub_s	$f10, $16, $f12
	.loc	5 72 96
	mul_s	$f20, $3, $11
	.loc	5 73 39
	sub_s	$f1, $f1, $f14
	.loc	5 71 46
	mul_s	$f18, $f18, $26
	.loc	5 73 96
	mul_s	$f27, $f22, $10
	mul_s	$23, $19, $f11
	.loc	5 72 50
	mul_s	$f10, $f10, $11
	mul_s	$fp, $f20, $f11
	.loc	5 73 50
	mul_s	$f1, $f1, $10
	FPMAX	$f18, $f18, $zero
	mul_s	$3, $f27, $f11
	.loc	5 76 36
	FPMIN	$f24, $23, $f8
	.loc	5 75 36
	FPMAX	$f10, $f10, $f18
	.loc	5 76 36
	FPMIN	$f24, $fp, $f24
	.loc	5 75 36
	FPMAX	$f18, $f1, $f10
	.loc	5 76 36
	FPMIN	$3, $3, $f24
	c_ole_s	$f18, $3
	movf	$f18, $f0, $fcc0
	.loc	6 10 25
	c_olt_s	$f18, $f0
	bc1f	.trax_main.34.d
	c_olt_s	$f18, $f0
.trax_main.31:
	.loc	5 71 75
	LOAD	$16, $f2, 8
	.loc	5 72 79
	LOAD	$19, $f5, 8
	.loc	5 71 29
	LOAD	$f24, $24, 8
	.loc	5 73 79
	LOAD	$23, $f16, 8
	.loc	5 72 34
	LOAD	$f10, $f4, 9
	.loc	5 73 34
	LOAD	$f1, $f17, 10
	.loc	5 71 81
	sub_s	$20, $16, $f9
	.loc	5 72 85
	sub_s	$3, $19, $f12
	.loc	5 71 35
	sub_s	$16, $f24, $f9
	.loc	5 73 85
	sub_s	$f24, $23, $f14
	.loc	5 71 92
	mul_s	$22, $20, $26
	.loc	5 72 39
	sub_s	$f10, $f10, $f12
	.loc	5 72 96
	mul_s	$f22, $3, $11
	.loc	5 73 39
	sub_s	$f1, $f1, $f14
	.loc	5 71 46
	mul_s	$16, $16, $26
	.loc	5 73 96
	mul_s	$17, $f24, $10
	mul_s	$f24, $22, $f11
	.loc	5 72 50
	mul_s	$f10, $f10, $11
	mul_s	$f22, $f22, $f11
	.loc	5 73 50
	mul_s	$f1, $f1, $10
	FPMAX	$16, $16, $zero
	mul_s	$3, $17, $f11
	.loc	5 76 36
	FPMIN	$f27, $f24, $f8
	.loc	5 75 36
	FPMAX	$f10, $f10, $16
	.loc	5 76 36
	FPMIN	$f27, $f22, $f27
	.loc	5 75 36
	FPMAX	$f20, $f1, $f10
	.loc	5 76 36
	FPMIN	$3, $3, $f27
	c_ole_s	$f20, $3
	movf	$f20, $f0, $fcc0
	.loc	6 10 25
	c_olt_s	$f20, $f0
	bc1f	.trax_main.34
	addiu	$fp, $9, 1
.trax_main.33:
	c_ole_s	$f18, $f20
	sll	$24, $f15, 2
	move	$3, $9
	movt	$3, $fp, $fcc0
	.loc	8 42 28
	addu	$f1, $f28, $24
	sw	$3, 0($f1)
	movt	$f18, $f20, $fcc0
	.loc	8 43 25
	addu	$24, $f31, $24
	sw	$f18, 0($24)
	movt	$fp, $9, $fcc0
	addiu	$f15, $f15, 1
	.loc	8 45 24
	j	.trax_main.28
	move	$9, $fp
.trax_main.34:
	.loc	6 10 25
	c_olt_s	$f18, $f0
.trax_main.34.d:
	bc1t	.trax_main.28
	nop
.trax_main.36:
	LOAD	$f18, $f2, 8
	LOAD	$f10, $f5, 8
	LOAD	$f2, $24, 8
	LOAD	$f5, $f16, 8
	LOAD	$f1, $f4, 9
	LOAD	$24, $f17, 10
	sub_s	$f16, $f18, $f9
	sub_s	$3, $f10, $f12
	sub_s	$f4, $f2, $f9
	sub_s	$f5, $f5, $f14
	mul_s	$f16, $f16, $26
	sub_s	$f2, $f1, $f12
	mul_s	$f10, $3, $11
	sub_s	$f1, $24, $f14
	mul_s	$24, $f4, $26
	mul_s	$f4, $f5, $10
	mul_s	$f5, $f16, $f11
	mul_s	$f2, $f2, $11
	mul_s	$f10, $f10, $f11
	mul_s	$f1, $f1, $10
	FPMAX	$3, $24, $zero
	mul_s	$24, $f4, $f11
	FPMIN	$f4, $f5, $f8
	FPMAX	$3, $f2, $3
	FPMIN	$f2, $f10, $f4
	FPMAX	$3, $f1, $3
	FPMIN	$24, $24, $f2
	c_ole_s	$3, $24
	movf	$3, $f0, $fcc0
	c_olt_s	$3, $f0
	bc1t	.trax_main.28
	addiu	$9, $9, 1
	j	.trax_main.79
	nop
.trax_main.39:
	.loc	7 262 25
	blez	$24, .trax_main.79
	.loc	8 35 27
	LOAD	$f2, $9, 7
.trax_main.40:
	lw	$f16, 40($sp)
.trax_main.42:
	.loc	7 184 50
	addu	$9, $f2, $8
	.loc	7 187 63
	LOAD	$f4, $9, 6
	.loc	7 186 63
	LOAD	$f5, $9, 3
	.loc	7 184 18
	addu	$22, $f2, $5
	.loc	7 184 34
	addu	$f27, $f2, $13
	.loc	7 187 23
	LOAD	$f24, $22, 6
	.loc	7 186 43
	LOAD	$f18, $f27, 3
	.loc	7 187 43
	LOAD	$f10, $f27, 6
	.loc	7 186 23
	LOAD	$f1, $22, 3
	.loc	7 197 58
	sub_s	$f17, $f4, $f7
	.loc	7 196 58
	sub_s	$19, $f5, $f7
	.loc	7 197 22
	sub_s	$f4, $f24, $f6
	.loc	7 200 29
	mul_s	$f5, $6, $f17
	.loc	7 196 40
	sub_s	$f24, $f18, $f23
	.loc	7 199 51
	mul_s	$16, $7, $19
	.loc	7 197 40
	sub_s	$f10, $f10, $f23
	.loc	7 200 51
	mul_s	$17, $7, $f17
	.loc	7 196 22
	sub_s	$f1, $f1, $f6
	.loc	7 199 29
	mul_s	$3, $6, $19
	.loc	7 200 29
	sub_s	$f18, $f4, $f5
	.loc	7 199 51
	sub_s	$f4, $f24, $16
	.loc	7 200 51
	sub_s	$23, $f10, $17
	.loc	7 199 29
	sub_s	$f5, $f1, $3
	.loc	7 143 19
	mul_s	$f21, $f18, $f4
	.loc	7 143 27
	mul_s	$17, $23, $f5
	sub_s	$20, $f21, $17
	.loc	7 144 23
	c_eq_s	$20, $zero
	bc1f	.trax_main.45
	mul_s	$f1, $18, $f18
.trax_main.44:
	mul_s	$f10, $18, $f4
	mul_s	$fp, $18, $23
	mul_s	$f20, $18, $f5
	.loc	7 134 27
	sub_s	$3, $f1, $f18
	.loc	7 134 47
	sub_s	$16, $f10, $f4
	.loc	7 134 27
	sub_s	$f22, $fp, $23
	.loc	7 134 47
	sub_s	$f24, $f20, $f5
	.loc	7 134 27
	sub_s	$20, $f1, $3
	.loc	7 134 47
	sub_s	$16, $f10, $16
	.loc	7 134 27
	sub_s	$fp, $fp, $f22
	.loc	7 134 47
	sub_s	$f1, $f20, $f24
	.loc	7 135 20
	sub_s	$f20, $f18, $20
	.loc	7 136 34
	mul_s	$f10, $20, $16
	.loc	7 135 20
	sub_s	$f22, $23, $fp
	.loc	7 136 34
	mul_s	$3, $fp, $f1
	.loc	7 135 33
	sub_s	$f24, $f4, $16
	.loc	7 136 34
	sub_s	$f10, $f21, $f10
	.loc	7 136 45
	mul_s	$f21, $f20, $16
	.loc	7 135 33
	sub_s	$16, $f5, $f1
	.loc	7 136 34
	sub_s	$3, $17, $3
	.loc	7 136 45
	mul_s	$f30, $f22, $f1
	sub_s	$f1, $f10, $f21
	.loc	7 136 56
	mul_s	$f10, $20, $f24
	.loc	7 136 45
	sub_s	$3, $3, $f30
	.loc	7 136 56
	mul_s	$f30, $fp, $16
	.loc	7 136 17
	mul_s	$17, $f20, $f24
	.loc	7 136 56
	sub_s	$f1, $f1, $f10
	.loc	7 136 17
	mul_s	$f10, $f22, $16
	.loc	7 136 56
	sub_s	$3, $3, $f30
	sub_s	$f1, $17, $f1
	sub_s	$3, $f10, $3
	.loc	7 145 60
	sub_s	$20, $f1, $3
.trax_main.45:
	.loc	7 185 63
	LOAD	$9, $9, 0
	.loc	7 185 23
	LOAD	$3, $22, 0
	.loc	7 185 43
	LOAD	$f1, $f27, 0
	.loc	7 195 58
	sub_s	$9, $9, $f7
	.loc	7 195 22
	sub_s	$3, $3, $f6
	.loc	7 198 29
	mul_s	$f10, $6, $9
	.loc	7 195 40
	sub_s	$f1, $f1, $f23
	.loc	7 198 51
	mul_s	$f27, $7, $9
	.loc	7 198 29
	sub_s	$f24, $3, $f10
	.loc	7 198 51
	sub_s	$f20, $f1, $f27
	.loc	7 143 19
	mul_s	$fp, $f24, $23
	.loc	7 143 27
	mul_s	$17, $f20, $f18
	sub_s	$22, $fp, $17
	.loc	7 144 23
	c_eq_s	$22, $zero
	bc1f	.trax_main.48
	mul_s	$f1, $18, $f24
.trax_main.47:
	mul_s	$f10, $18, $23
	mul_s	$22, $18, $f20
	mul_s	$f21, $18, $f18
	.loc	7 134 27
	sub_s	$3, $f1, $f24
	sub_s	$16, $f10, $23
	sub_s	$f22, $22, $f20
	sub_s	$f30, $f21, $f18
	sub_s	$f27, $f1, $3
	sub_s	$f10, $f10, $16
	sub_s	$22, $22, $f22
	sub_s	$16, $f21, $f30
	.loc	7 135 20
	sub_s	$f21, $f24, $f27
	.loc	7 136 34
	mul_s	$3, $f27, $f10
	.loc	7 135 20
	sub_s	$f22, $f20, $22
	.loc	7 136 34
	mul_s	$f30, $22, $16
	sub_s	$f1, $23, $f10
	sub_s	$3, $fp, $3
	.loc	7 136 45
	mul_s	$23, $f21, $f10
	sub_s	$f10, $f18, $16
	.loc	7 136 34
	sub_s	$f18, $17, $f30
	.loc	7 136 45
	mul_s	$f30, $f22, $16
	sub_s	$3, $3, $23
	.loc	7 136 56
	mul_s	$16, $f27, $f1
	.loc	7 136 45
	sub_s	$f18, $f18, $f30
	.loc	7 136 56
	mul_s	$f27, $22, $f10
	.loc	7 136 17
	mul_s	$f1, $f21, $f1
	.loc	7 136 56
	sub_s	$3, $3, $16
	.loc	7 136 17
	mul_s	$f10, $f22, $f10
	.loc	7 136 56
	sub_s	$f18, $f18, $f27
	sub_s	$3, $f1, $3
	sub_s	$f1, $f10, $f18
	.loc	7 145 60
	sub_s	$22, $3, $f1
.trax_main.48:
	.loc	7 143 19
	mul_s	$23, $f5, $f20
	.loc	7 143 27
	mul_s	$17, $f4, $f24
	sub_s	$f18, $23, $17
	.loc	7 144 23
	c_eq_s	$f18, $zero
	bc1f	.trax_main.51
	mul_s	$f1, $18, $f5
.trax_main.50:
	mul_s	$f10, $18, $f20
	mul_s	$fp, $18, $f4
	mul_s	$16, $18, $f24
	sub_s	$3, $f1, $f5
	sub_s	$f21, $f10, $f20
	sub_s	$f22, $fp, $f4
	sub_s	$f27, $16, $f24
	sub_s	$f18, $f1, $3
	sub_s	$f10, $f10, $f21
	sub_s	$fp, $fp, $f22
	sub_s	$f21, $16, $f27
	sub_s	$f5, $f5, $f18
	.loc	7 136 34
	mul_s	$3, $f18, $f10
	sub_s	$f4, $f4, $fp
	mul_s	$f22, $fp, $f21
	sub_s	$f1, $f20, $f10
	sub_s	$3, $23, $3
	.loc	7 136 45
	mul_s	$16, $f5, $f10
	sub_s	$f10, $f24, $f21
	.loc	7 136 34
	sub_s	$f22, $17, $f22
	.loc	7 136 45
	mul_s	$f24, $f4, $f21
	sub_s	$3, $3, $16
	.loc	7 136 56
	mul_s	$16, $f18, $f1
	.loc	7 136 45
	sub_s	$f18, $f22, $f24
	.loc	7 136 56
	mul_s	$f24, $fp, $f10
	.loc	7 136 17
	mul_s	$f1, $f5, $f1
	.loc	7 136 56
	sub_s	$3, $3, $16
	.loc	7 136 17
	mul_s	$f4, $f4, $f10
	.loc	7 136 56
	sub_s	$f5, $f18, $f24
	sub_s	$3, $f1, $3
	sub_s	$f1, $f4, $f5
	.loc	7 145 60
	sub_s	$f18, $3, $f1
.trax_main.51:
	.loc	7 204 14
	c_olt_s	$20, $zero
	bc1t	.trax_main.58
	.loc	7 204 26
	c_olt_s	$22, $zero
.trax_main.53:
	bc1t	.trax_main.58
	.loc	7 204 38
	c_olt_s	$f18, $zero
.trax_main.55:
	bc1f	.trax_main.65.d
	.loc	7 206 21
	add_s	$3, $20, $22
.trax_main.58:
	.loc	7 204 52
	c_olt_s	$zero, $20
	bc1f	.trax_main.60.d
	.loc	7 204 64
	c_olt_s	$zero, $22
.trax_main.59:
	lw	$3, 40($sp)
	move	$f1, $f0
	lw	$f4, 40($sp)
	.loc	7 204 52
	j	.trax_main.75
	lw	$f5, 40($sp)
.trax_main.60:
	.loc	7 204 64
	c_olt_s	$zero, $22
.trax_main.60.d:
	bc1f	.trax_main.62.d
	.loc	7 204 76
	c_olt_s	$zero, $f18
.trax_main.61:
	lw	$3, 40($sp)
	move	$f1, $f0
	lw	$f4, 40($sp)
	.loc	7 204 64
	j	.trax_main.75
	lw	$f5, 40($sp)
.trax_main.62:
	.loc	7 204 76
	c_olt_s	$zero, $f18
.trax_main.62.d:
	bc1f	.trax_main.65.d
	.loc	7 206 21
	add_s	$3, $20, $22
.trax_main.63:
	lw	$3, 40($sp)
	move	$f1, $f0
	lw	$f4, 40($sp)
	.loc	7 204 76
	j	.trax_main.75
	lw	$f5, 40($sp)
.trax_main.65:
	.loc	7 206 21
	add_s	$3, $20, $22
.trax_main.65.d:
	.loc	7 206 25
	add_s	$f4, $3, $f18
	.loc	7 207 17
	and_m	$3, $f4, $f13
	.loc	7 207 24
	c_olt_s	$zero, $3
	bc1t	.trax_main.67.d
	.loc	7 211 22
	c_olt_s	$f4, $zero
.trax_main.66:
	lw	$3, 40($sp)
	move	$f1, $f0
	lw	$f4, 40($sp)
	.loc	7 207 24
	j	.trax_main.75
	lw	$f5, 40($sp)
.trax_main.67:
	.loc	7 211 22
	c_olt_s	$f4, $zero
.trax_main.67.d:
	bc1f	.trax_main.69
	mul_s	$3, $f3, $9
.trax_main.68:
	mul_s	$f1, $f3, $19
	mul_s	$3, $20, $3
	mul_s	$f1, $22, $f1
	mul_s	$f5, $f3, $f17
	add_s	$3, $3, $f1
	mul_s	$f1, $f18, $f5
	add_s	$3, $3, $f1
	.loc	7 211 30
	j	.trax_main.70
	neg_s	$f1, $3
.trax_main.69:
	.loc	7 209 24
	mul_s	$f1, $f3, $9
	.loc	7 209 41
	mul_s	$f5, $f3, $19
	.loc	7 210 26
	mul_s	$f1, $20, $f1
	.loc	7 210 35
	mul_s	$f5, $22, $f5
	.loc	7 209 58
	mul_s	$f10, $f3, $f17
	.loc	7 210 35
	add_s	$f1, $f1, $f5
	.loc	7 210 44
	mul_s	$f5, $f18, $f10
	add_s	$f1, $f1, $f5
.trax_main.70:
	.loc	7 212 30
	neg_s	$3, $f4
	c_olt_s	$f4, $zero
	movf	$3, $f4, $fcc0
	mul_s	$f5, $zero, $3
	.loc	7 213 23
	c_olt_s	$f5, $f1
	bc1t	.trax_main.72.d
	.loc	7 213 42
	mul_s	$3, $f8, $3
.trax_main.71:
	lw	$3, 40($sp)
	move	$f1, $f0
	lw	$f4, 40($sp)
	.loc	7 213 23
	j	.trax_main.75
	lw	$f5, 40($sp)
.trax_main.72:
	.loc	7 213 42
	mul_s	$3, $f8, $3
.trax_main.72.d:
	c_ole_s	$f1, $3
	bc1t	.trax_main.74.d
	FPINV	$f4, $f4
.trax_main.73:
	lw	$3, 40($sp)
	move	$f1, $f0
	lw	$f4, 40($sp)
	j	.trax_main.75
	lw	$f5, 40($sp)
.trax_main.74:
	FPINV	$f4, $f4
.trax_main.74.d:
	mul_s	$f1, $f3, $9
	mul_s	$f5, $f3, $19
	mul_s	$3, $20, $f1
	mul_s	$f1, $22, $f5
	mul_s	$f5, $f3, $f17
	add_s	$3, $3, $f1
	mul_s	$f1, $f18, $f5
	add_s	$3, $3, $f1
	.loc	7 216 26
	mul_s	$f1, $3, $f4
	.loc	7 232 16
	mul_s	$3, $20, $f4
	.loc	7 233 16
	mul_s	$f5, $22, $f4
	.loc	7 234 16
	mul_s	$f4, $f18, $f4
.trax_main.75:
	c_olt_s	$f1, $f8
	addiu	$f16, $f16, 1
	FPMIN	$f8, $f1, $f8
	movt	$f25, $f2, $fcc0
	.loc	7 262 25
	bne	$f16, $24, .trax_main.42
	addiu	$f2, $f2, 11
.trax_main.79:
	.loc	8 61 23
	beqz	$f15, .trax_main.84
	sll	$3, $f15, 2
.trax_main.81:
	addu	$f1, $f31, $3
	.loc	8 64 25
	lw	$f1, -4($f1)
	.loc	8 64 31
	c_olt_s	$f1, $f8
	bc1f	.trax_main.83
	addu	$3, $f28, $3
.trax_main.82:
	.loc	8 67 27
	lw	$9, -4($3)
	j	.trax_main.28
	addiu	$f15, $f15, -1
.trax_main.83:
	.loc	8 64 31
	j	.trax_main.79
	addiu	$f15, $f15, -1
.trax_main.84:
	.loc	1 20 22
	bgez	$f25, .trax_main.86
	nop
.trax_main.85:
	lw	$9, 60($sp)
	lw	$7, 32($sp)
	lw	$f5, 92($sp)
	lw	$f7, 24($sp)
	lw	$f8, 28($sp)
	lw	$f10, 116($sp)
	lw	$f15, 36($sp)
	lw	$f16, 124($sp)
	lw	$f17, 120($sp)
	lw	$17, 52($sp)
	j	.trax_main.250
	lw	$23, 12($sp)
.trax_main.86:
	.loc	4 53 79
	LOAD	$11, $f25, 4
	LOAD	$12, $f25, 1
	.loc	4 53 95
	LOAD	$6, $f25, 8
	LOAD	$f3, $f25, 2
	LOAD	$f6, $f25, 5
	.loc	4 53 79
	LOAD	$f15, $f25, 7
	.loc	4 53 63
	LOAD	$13, $f25, 6
	LOAD	$14, $f25, 0
	LOAD	$15, $f25, 3
	.loc	4 23 93
	sub_s	$8, $11, $12
	.loc	4 23 104
	sub_s	$9, $6, $f3
	sub_s	$24, $f6, $f3
	.loc	4 23 93
	sub_s	$10, $f15, $12
	.loc	4 23 82
	sub_s	$25, $13, $14
	sub_s	$26, $15, $14
	.loc	4 31 21
	mul_s	$27, $8, $9
	.loc	4 31 33
	mul_s	$2, $24, $10
	.loc	4 31 44
	mul_s	$24, $24, $25
	.loc	4 31 56
	mul_s	$3, $26, $9
	.loc	4 31 33
	sub_s	$9, $27, $2
	.loc	4 31 56
	sub_s	$24, $24, $3
	.loc	4 31 67
	mul_s	$10, $26, $10
	.loc	4 31 79
	mul_s	$8, $8, $25
	.loc	4 27 73
	mul_s	$25, $9, $9
	.loc	4 27 85
	mul_s	$26, $24, $24
	.loc	4 31 79
	sub_s	$8, $10, $8
	.loc	4 27 85
	add_s	$10, $25, $26
	.loc	4 27 97
	mul_s	$25, $8, $8
	add_s	$10, $10, $25
	FPINVSQRT	$25, $10
	.loc	4 25 78
	mul_s	$10, $9, $25
	.loc	4 25 87
	mul_s	$5, $24, $25
	.loc	4 27 73
	mul_s	$9, $10, $f26
	.loc	4 27 85
	mul_s	$24, $5, $f29
	.loc	4 25 96
	mul_s	$8, $8, $25
	.loc	4 27 85
	add_s	$9, $9, $24
	.loc	4 27 97
	mul_s	$24, $8, $4
	add_s	$9, $9, $24
	.loc	3 35 98
	c_olt_s	$zero, $9
	bc1t	.trax_main.88
	nop
.trax_main.87:
	lw	$27, 4($sp)
	j	.trax_main.89
	lw	$f30, 112($sp)
.trax_main.88:
	.loc	4 26 62
	neg_s	$10, $10
	.loc	4 26 68
	neg_s	$5, $5
	.loc	4 26 74
	neg_s	$8, $8
	lw	$27, 4($sp)
	lw	$f30, 112($sp)
.trax_main.89:
	lw	$f30, 112($sp)
	.loc	7 95 18
	c_ole_s	$27, $f30
	bc1f	.trax_main.94
	and_m	$9, $4, $f13
.trax_main.91:
	lw	$f30, 112($sp)
	.loc	7 95 30
	c_ole_s	$9, $f30
	bc1f	.trax_main.94.d
	and_m	$9, $4, $f13
.trax_main.92:
	j	.trax_main.95
	lw	$9, 40($sp)
.trax_main.94:
	and_m	$9, $4, $f13
.trax_main.94.d:
	c_ole_s	$9, $27
	lw	$16, 48($sp)
	lw	$f24, 72($sp)
	move	$9, $f24
	movt	$9, $16, $fcc0
.trax_main.95:
	xori	$26, $9, 1
	addiu	$25, $9, 1
	xori	$27, $9, 2
	move	$24, $4
	movz	$24, $f29, $26
	lw	$f7, 40($sp)
	movz	$25, $f7, $27
	movz	$24, $f26, $9
	addiu	$f16, $25, 1
	xori	$26, $25, 2
	lw	$f17, 40($sp)
	movz	$f16, $f17, $26
	c_olt_s	$24, $zero
	move	$27, $25
	movt	$27, $f16, $fcc0
	movt	$f16, $25, $fcc0
	xori	$26, $27, 1
	xori	$2, $f16, 1
	move	$25, $4
	movz	$25, $f29, $26
	movz	$4, $f29, $2
	movz	$25, $f26, $27
	movz	$4, $f26, $f16
	.loc	9 48 16
	div_s	$26, $25, $24
	div_s	$25, $4, $24
	.loc	7 184 50
	addu	$2, $f25, $9
	.loc	7 187 63
	LOAD	$4, $2, 6
	.loc	7 186 63
	LOAD	$f2, $2, 3
	.loc	7 184 18
	addu	$7, $f25, $27
	xori	$3, $9, 1
	.loc	7 184 34
	addu	$f5, $f25, $f16
	.loc	7 187 23
	LOAD	$f18, $7, 6
	move	$f7, $f14
	movz	$f7, $f12, $3
	.loc	7 186 43
	LOAD	$17, $f5, 3
	.loc	7 187 43
	LOAD	$f4, $f5, 6
	.loc	7 186 23
	LOAD	$3, $7, 3
	xori	$f1, $27, 1
	movz	$f7, $f9, $9
	xori	$f10, $f16, 1
	move	$f8, $f14
	movz	$f8, $f12, $f1
	.loc	7 197 58
	sub_s	$4, $4, $f7
	move	$f17, $f14
	movz	$f17, $f12, $f10
	.loc	7 196 58
	sub_s	$f2, $f2, $f7
	movz	$f8, $f9, $27
	movz	$f17, $f9, $f16
	.loc	7 197 22
	sub_s	$f1, $f18, $f8
	.loc	7 200 29
	mul_s	$f10, $26, $4
	.loc	7 196 40
	sub_s	$9, $17, $f17
	.loc	7 199 51
	mul_s	$f16, $25, $f2
	.loc	7 197 40
	sub_s	$f18, $f4, $f17
	.loc	7 200 51
	mul_s	$16, $25, $4
	.loc	7 196 22
	sub_s	$17, $3, $f8
	.loc	7 199 29
	mul_s	$19, $26, $f2
	.loc	7 200 29
	sub_s	$27, $f1, $f10
	.loc	7 199 51
	sub_s	$f4, $9, $f16
	.loc	7 200 51
	sub_s	$3, $f18, $16
	.loc	7 199 29
	sub_s	$9, $17, $19
	.loc	7 143 19
	mul_s	$17, $27, $f4
	.loc	7 143 27
	mul_s	$f18, $3, $9
	sub_s	$f16, $17, $f18
	.loc	7 144 23
	c_eq_s	$f16, $zero
	bc1f	.trax_main.98
	.loc	7 133 26
	mul_s	$f1, $18, $27
.trax_main.97:
	.loc	7 133 44
	mul_s	$f10, $18, $f4
	.loc	7 133 26
	mul_s	$f28, $18, $3
	.loc	7 133 44
	mul_s	$f27, $18, $9
	.loc	7 134 27
	sub_s	$f16, $f1, $27
	.loc	7 134 47
	sub_s	$16, $f10, $f4
	.loc	7 134 27
	sub_s	$19, $f28, $3
	.loc	7 134 47
	sub_s	$20, $f27, $9
	.loc	7 134 27
	sub_s	$f16, $f1, $f16
	.loc	7 134 47
	sub_s	$f10, $f10, $16
	.loc	7 134 27
	sub_s	$f26, $f28, $19
	.loc	7 134 47
	sub_s	$16, $f27, $20
	.loc	7 135 20
	sub_s	$19, $27, $f16
	.loc	7 136 34
	mul_s	$23, $f16, $f10
	.loc	7 135 20
	sub_s	$20, $3, $f26
	.loc	7 136 34
	mul_s	$22, $f26, $16
	.loc	7 135 33
	sub_s	$f1, $f4, $f10
	.loc	7 136 34
	sub_s	$17, $17, $23
	.loc	7 136 45
	mul_s	$23, $19, $f10
	.loc	7 135 33
	sub_s	$f10, $9, $16
	.loc	7 136 34
	sub_s	$22, $f18, $22
	.loc	7 136 45
	mul_s	$fp, $20, $16
	sub_s	$f18, $17, $23
	.loc	7 136 56
	mul_s	$16, $f16, $f1
	.loc	7 136 45
	sub_s	$f16, $22, $fp
	.loc	7 136 56
	mul_s	$17, $f26, $f10
	.loc	7 136 17
	mul_s	$f1, $19, $f1
	.loc	7 136 56
	sub_s	$f18, $f18, $16
	.loc	7 136 17
	mul_s	$f10, $20, $f10
	.loc	7 136 56
	sub_s	$f16, $f16, $17
	sub_s	$f1, $f1, $f18
	sub_s	$f10, $f10, $f16
	.loc	7 145 60
	sub_s	$f16, $f1, $f10
.trax_main.98:
	.loc	7 185 63
	LOAD	$f10, $2, 0
	.loc	7 185 23
	LOAD	$2, $7, 0
	.loc	7 185 43
	LOAD	$f1, $f5, 0
	.loc	7 195 58
	sub_s	$7, $f10, $f7
	.loc	7 195 22
	sub_s	$2, $2, $f8
	.loc	7 198 29
	mul_s	$26, $26, $7
	.loc	7 195 40
	sub_s	$f1, $f1, $f17
	.loc	7 198 51
	mul_s	$f5, $25, $7
	.loc	7 198 29
	sub_s	$25, $2, $26
	.loc	7 198 51
	sub_s	$f7, $f1, $f5
	.loc	7 143 19
	mul_s	$2, $25, $3
	.loc	7 143 27
	mul_s	$26, $f7, $27
	sub_s	$f5, $2, $26
	.loc	7 144 23
	c_eq_s	$f5, $zero
	bc1f	.trax_main.101
	.loc	7 133 26
	mul_s	$f1, $18, $25
.trax_main.100:
	mul_s	$f8, $18, $3
	mul_s	$f17, $18, $f7
	mul_s	$f18, $18, $27
	.loc	7 134 27
	sub_s	$f5, $f1, $25
	sub_s	$f10, $f8, $3
	sub_s	$f30, $f17, $f7
	sub_s	$f29, $f18, $27
	sub_s	$f5, $f1, $f5
	sub_s	$f10, $f8, $f10
	sub_s	$f8, $f17, $f30
	sub_s	$f1, $f18, $f29
	.loc	7 135 20
	sub_s	$f17, $25, $f5
	.loc	7 136 34
	mul_s	$17, $f5, $f10
	.loc	7 135 20
	sub_s	$f18, $f7, $f8
	.loc	7 136 34
	mul_s	$16, $f8, $f1
	sub_s	$3, $3, $f10
	sub_s	$2, $2, $17
	.loc	7 136 45
	mul_s	$f10, $f17, $f10
	sub_s	$27, $27, $f1
	.loc	7 136 34
	sub_s	$26, $26, $16
	.loc	7 136 45
	mul_s	$16, $f18, $f1
	sub_s	$f1, $2, $f10
	.loc	7 136 56
	mul_s	$f5, $f5, $3
	.loc	7 136 45
	sub_s	$26, $26, $16
	.loc	7 136 56
	mul_s	$2, $f8, $27
	.loc	7 136 17
	mul_s	$f8, $f17, $3
	.loc	7 136 56
	sub_s	$f1, $f1, $f5
	.loc	7 136 17
	mul_s	$27, $f18, $27
	.loc	7 136 56
	sub_s	$26, $26, $2
	sub_s	$2, $f8, $f1
	sub_s	$26, $27, $26
	.loc	7 145 60
	sub_s	$f5, $2, $26
.trax_main.101:
	.loc	7 143 19
	mul_s	$2, $9, $f7
	.loc	7 143 27
	mul_s	$27, $f4, $25
	sub_s	$26, $2, $27
	.loc	7 144 23
	c_eq_s	$26, $zero
	bc1f	.trax_main.104.d
	.loc	7 204 14
	c_olt_s	$f16, $zero
.trax_main.103:
	mul_s	$26, $18, $9
	mul_s	$3, $18, $f7
	mul_s	$f1, $18, $f4
	mul_s	$f8, $18, $25
	sub_s	$f10, $26, $9
	sub_s	$f17, $3, $f7
	sub_s	$f18, $f1, $f4
	sub_s	$f28, $f8, $25
	sub_s	$26, $26, $f10
	sub_s	$f10, $3, $f17
	sub_s	$3, $f1, $f18
	sub_s	$f17, $f8, $f28
	sub_s	$f8, $9, $26
	.loc	7 136 34
	mul_s	$f18, $26, $f10
	sub_s	$9, $f4, $3
	mul_s	$f4, $3, $f17
	sub_s	$f1, $f7, $f10
	sub_s	$2, $2, $f18
	.loc	7 136 45
	mul_s	$f7, $f8, $f10
	sub_s	$25, $25, $f17
	.loc	7 136 34
	sub_s	$27, $27, $f4
	.loc	7 136 45
	mul_s	$f10, $9, $f17
	sub_s	$f4, $2, $f7
	.loc	7 136 56
	mul_s	$f7, $26, $f1
	.loc	7 136 45
	sub_s	$26, $27, $f10
	.loc	7 136 56
	mul_s	$27, $3, $25
	.loc	7 136 17
	mul_s	$f1, $f8, $f1
	.loc	7 136 56
	sub_s	$f4, $f4, $f7
	.loc	7 136 17
	mul_s	$9, $9, $25
	.loc	7 136 56
	sub_s	$25, $26, $27
	sub_s	$26, $f1, $f4
	sub_s	$25, $9, $25
	.loc	7 145 60
	sub_s	$26, $26, $25
.trax_main.104:
	.loc	7 204 14
	c_olt_s	$f16, $zero
.trax_main.104.d:
	bc1t	.trax_main.111
	.loc	7 204 26
	c_olt_s	$f5, $zero
.trax_main.106:
	bc1t	.trax_main.111
	.loc	7 204 38
	c_olt_s	$26, $zero
.trax_main.108:
	bc1f	.trax_main.118.d
	.loc	7 206 21
	add_s	$f1, $f16, $f5
.trax_main.111:
	.loc	7 204 52
	c_olt_s	$zero, $f16
	bc1f	.trax_main.113.d
	.loc	7 204 64
	c_olt_s	$zero, $f5
.trax_main.112:
	lw	$25, 40($sp)
	lw	$27, 40($sp)
	move	$f16, $f0
	.loc	7 204 52
	j	.trax_main.128
	lw	$f18, 40($sp)
.trax_main.113:
	.loc	7 204 64
	c_olt_s	$zero, $f5
.trax_main.113.d:
	bc1f	.trax_main.115.d
	.loc	7 204 76
	c_olt_s	$zero, $26
.trax_main.114:
	lw	$25, 40($sp)
	lw	$27, 40($sp)
	move	$f16, $f0
	.loc	7 204 64
	j	.trax_main.128
	lw	$f18, 40($sp)
.trax_main.115:
	.loc	7 204 76
	c_olt_s	$zero, $26
.trax_main.115.d:
	bc1f	.trax_main.118.d
	.loc	7 206 21
	add_s	$f1, $f16, $f5
.trax_main.116:
	lw	$25, 40($sp)
	lw	$27, 40($sp)
	move	$f16, $f0
	.loc	7 204 76
	j	.trax_main.128
	lw	$f18, 40($sp)
.trax_main.118:
	.loc	7 206 21
	add_s	$f1, $f16, $f5
.trax_main.118.d:
	.loc	7 206 25
	add_s	$9, $f1, $26
	.loc	7 207 17
	and_m	$f1, $9, $f13
	.loc	7 207 24
	c_olt_s	$zero, $f1
	bc1t	.trax_main.120.d
	.loc	7 211 22
	c_olt_s	$9, $zero
.trax_main.119:
	lw	$25, 40($sp)
	lw	$27, 40($sp)
	move	$f16, $f0
	.loc	7 207 24
	j	.trax_main.128
	lw	$f18, 40($sp)
.trax_main.120:
	.loc	7 211 22
	c_olt_s	$9, $zero
.trax_main.120.d:
	bc1f	.trax_main.122
	FPINV	$25, $24
.trax_main.121:
	mul_s	$2, $25, $7
	mul_s	$3, $25, $f2
	mul_s	$27, $f16, $2
	mul_s	$2, $f5, $3
	mul_s	$3, $25, $4
	add_s	$27, $27, $2
	mul_s	$2, $26, $3
	add_s	$27, $27, $2
	.loc	7 211 30
	j	.trax_main.123
	neg_s	$25, $27
.trax_main.122:
	FPINV	$f8, $24
	.loc	7 209 24
	mul_s	$f17, $f8, $7
	.loc	7 209 41
	mul_s	$f18, $f8, $f2
	.loc	7 210 26
	mul_s	$f17, $f16, $f17
	.loc	7 210 35
	mul_s	$f18, $f5, $f18
	.loc	7 209 58
	mul_s	$25, $f8, $4
	.loc	7 210 35
	add_s	$f17, $f17, $f18
	.loc	7 210 44
	mul_s	$f18, $26, $25
	add_s	$25, $f17, $f18
.trax_main.123:
	.loc	7 212 30
	neg_s	$f1, $9
	c_olt_s	$9, $zero
	movf	$f1, $9, $fcc0
	mul_s	$f7, $zero, $f1
	.loc	7 213 23
	c_olt_s	$f7, $25
	bc1t	.trax_main.125.d
	mul_s	$f7, $f0, $f1
.trax_main.124:
	lw	$25, 40($sp)
	lw	$27, 40($sp)
	move	$f16, $f0
	j	.trax_main.128
	lw	$f18, 40($sp)
.trax_main.125:
	mul_s	$f7, $f0, $f1
.trax_main.125.d:
	.loc	7 213 42
	c_ole_s	$25, $f7
	bc1t	.trax_main.127.d
	FPINV	$f1, $24
.trax_main.126:
	lw	$25, 40($sp)
	lw	$27, 40($sp)
	move	$f16, $f0
	j	.trax_main.128
	lw	$f18, 40($sp)
.trax_main.127:
	FPINV	$f1, $24
.trax_main.127.d:
	FPINV	$3, $9
	mul_s	$f8, $f1, $7
	mul_s	$f10, $f1, $f2
	mul_s	$f7, $f16, $f8
	mul_s	$f8, $f5, $f10
	mul_s	$f10, $f1, $4
	add_s	$f4, $f7, $f8
	mul_s	$f7, $26, $f10
	.loc	7 232 16
	mul_s	$f18, $f16, $3
	add_s	$f7, $f4, $f7
	.loc	7 233 16
	mul_s	$27, $f5, $3
	.loc	7 216 26
	mul_s	$f16, $f7, $3
	.loc	7 234 16
	mul_s	$25, $26, $3
.trax_main.128:
	.loc	4 25 78
	mul_s	$f16, $14, $f18
	mul_s	$f17, $15, $27
	.loc	4 25 87
	mul_s	$14, $12, $f18
	mul_s	$15, $11, $27
	.loc	3 81 37
	and_m	$f5, $f16, $f13
	.loc	3 81 51
	and_m	$f7, $f17, $f13
	.loc	4 25 78
	mul_s	$13, $13, $25
	.loc	3 82 37
	and_m	$7, $14, $f13
	.loc	3 82 51
	and_m	$f1, $15, $f13
	.loc	4 25 87
	mul_s	$24, $f15, $25
	.loc	4 25 96
	mul_s	$9, $f3, $f18
	mul_s	$11, $f6, $27
	.loc	3 81 51
	add_s	$f10, $f5, $f7
	.loc	3 82 51
	add_s	$f1, $7, $f1
	.loc	3 81 65
	and_m	$f15, $13, $f13
	.loc	3 82 65
	and_m	$f4, $24, $f13
	.loc	3 83 37
	and_m	$3, $9, $f13
	.loc	3 83 51
	and_m	$7, $11, $f13
	.loc	4 25 96
	mul_s	$12, $6, $25
	.loc	3 81 65
	add_s	$f18, $f10, $f15
	.loc	3 82 65
	add_s	$f7, $f1, $f4
	.loc	3 83 51
	add_s	$6, $3, $7
	.loc	3 83 65
	and_m	$7, $12, $f13
	lw	$23, 108($sp)
	mul_s	$25, $23, $f18
	mul_s	$f10, $23, $f7
	add_s	$f1, $6, $7
	.loc	3 84 21
	and_m	$26, $10, $f13
	.loc	3 84 39
	and_m	$f18, $5, $f13
	.loc	3 84 28
	mul_s	$f15, $26, $25
	.loc	3 84 46
	mul_s	$f18, $f18, $f10
	mul_s	$f3, $23, $f1
	.loc	3 84 57
	and_m	$f4, $8, $f13
	.loc	3 84 46
	add_s	$f2, $f15, $f18
	.loc	3 84 64
	mul_s	$f4, $f4, $f3
	add_s	$f2, $f2, $f4
	.loc	3 85 37
	mul_s	$25, $f2, $10
	.loc	3 60 18
	c_olt_s	$zero, $25
	bc1f	.trax_main.134
	add_s	$26, $f16, $f17
.trax_main.129:
	add_s	$13, $26, $13
	add_s	$13, $13, $25
	.loc	3 44 21
	and_m	$25, $13, $f13
	lw	$f20, 104($sp)
	.loc	3 45 13
	c_olt_s	$25, $f20
	bc1f	.trax_main.131
	nop
.trax_main.130:
	lw	$16, 48($sp)
	sw	$f20, 104($sp)
	add_s	$f26, $13, $16
	.loc	3 46 20
	j	.trax_main.142
	lw	$f5, 92($sp)
.trax_main.131:
	lw	$f1, 100($sp)
	.loc	3 47 13
	c_olt_s	$25, $f1
	bc1f	.trax_main.133
	sw	$f20, 104($sp)
.trax_main.132:
	lw	$f22, 96($sp)
	sw	$f1, 100($sp)
	mul_s	$13, $13, $f22
	.loc	3 49 27
	and_m	$25, $13, $f13
	lw	$f5, 92($sp)
	mul_s	$25, $25, $f5
	.loc	3 49 32
	add_s	$25, $13, $25
	lw	$f21, 88($sp)
	.loc	3 49 50
	j	.trax_main.142
	mul_s	$f26, $25, $f21
.trax_main.133:
	lw	$f5, 92($sp)
	sw	$f1, 100($sp)
	mul_s	$4, $25, $f5
	.loc	3 51 20
	j	.trax_main.142
	add_s	$f26, $13, $4
.trax_main.134:
	.loc	3 60 51
	c_olt_s	$25, $zero
	bc1f	.trax_main.141
	lw	$f5, 92($sp)
.trax_main.135:
	add_s	$26, $f16, $f17
	add_s	$13, $26, $13
	add_s	$13, $13, $25
	.loc	3 54 71
	neg_s	$f15, $13
	.loc	3 44 21
	and_m	$13, $f15, $f13
	lw	$f20, 104($sp)
	.loc	3 45 13
	c_olt_s	$13, $f20
	bc1f	.trax_main.137
	nop
.trax_main.136:
	lw	$16, 48($sp)
	.loc	3 46 20
	j	.trax_main.140
	add_s	$13, $f15, $16
.trax_main.137:
	lw	$f1, 100($sp)
	.loc	3 47 13
	c_olt_s	$13, $f1
	bc1f	.trax_main.139.d
	mul_s	$13, $13, $f5
.trax_main.138:
	lw	$f22, 96($sp)
	mul_s	$13, $f15, $f22
	.loc	3 49 27
	and_m	$25, $13, $f13
	mul_s	$25, $25, $f5
	.loc	3 49 32
	add_s	$13, $13, $25
	lw	$f21, 88($sp)
	.loc	3 49 50
	j	.trax_main.140
	mul_s	$13, $13, $f21
.trax_main.139:
	mul_s	$13, $13, $f5
.trax_main.139.d:
	.loc	3 51 20
	add_s	$13, $f15, $13
.trax_main.140:
	.loc	3 60 74
	j	.trax_main.142
	.loc	3 54 71
	neg_s	$f26, $13
.trax_main.141:
	.loc	4 22 82
	add_s	$26, $f16, $f17
	add_s	$13, $26, $13
	.loc	3 59 19
	add_s	$f26, $13, $25
.trax_main.142:
	.loc	3 85 65
	mul_s	$2, $f2, $5
	.loc	3 60 18
	c_olt_s	$zero, $2
	bc1f	.trax_main.148
	add_s	$6, $14, $15
.trax_main.143:
	add_s	$4, $6, $24
	add_s	$15, $4, $2
	.loc	3 44 21
	and_m	$6, $15, $f13
	lw	$f20, 104($sp)
	.loc	3 45 13
	c_olt_s	$6, $f20
	bc1f	.trax_main.145
	nop
.trax_main.144:
	lw	$16, 48($sp)
	.loc	3 46 20
	j	.trax_main.156
	add_s	$f29, $15, $16
.trax_main.145:
	lw	$f1, 100($sp)
	.loc	3 47 13
	c_olt_s	$6, $f1
	bc1f	.trax_main.147.d
	mul_s	$f7, $6, $f5
.trax_main.146:
	lw	$f22, 96($sp)
	mul_s	$6, $15, $f22
	.loc	3 49 27
	and_m	$f1, $6, $f13
	mul_s	$f1, $f1, $f5
	.loc	3 49 32
	add_s	$7, $6, $f1
	lw	$f21, 88($sp)
	.loc	3 49 50
	j	.trax_main.156
	mul_s	$f29, $7, $f21
.trax_main.147:
	mul_s	$f7, $6, $f5
.trax_main.147.d:
	.loc	3 51 20
	j	.trax_main.156
	add_s	$f29, $15, $f7
.trax_main.148:
	.loc	3 60 51
	c_olt_s	$2, $zero
	bc1f	.trax_main.155
	add_s	$13, $14, $15
.trax_main.149:
	add_s	$13, $13, $24
	add_s	$13, $13, $2
	.loc	3 54 71
	neg_s	$13, $13
	.loc	3 44 21
	and_m	$14, $13, $f13
	lw	$f20, 104($sp)
	.loc	3 45 13
	c_olt_s	$14, $f20
	bc1f	.trax_main.151
	nop
.trax_main.150:
	lw	$16, 48($sp)
	.loc	3 46 20
	j	.trax_main.154
	add_s	$f4, $13, $16
.trax_main.151:
	lw	$f1, 100($sp)
	.loc	3 47 13
	c_olt_s	$14, $f1
	bc1f	.trax_main.153.d
	mul_s	$14, $14, $f5
.trax_main.152:
	lw	$f22, 96($sp)
	mul_s	$13, $13, $f22
	.loc	3 49 27
	and_m	$14, $13, $f13
	mul_s	$14, $14, $f5
	.loc	3 49 32
	add_s	$13, $13, $14
	lw	$f21, 88($sp)
	.loc	3 49 50
	j	.trax_main.154
	mul_s	$f4, $13, $f21
.trax_main.153:
	mul_s	$14, $14, $f5
.trax_main.153.d:
	.loc	3 51 20
	add_s	$f4, $13, $14
.trax_main.154:
	.loc	3 60 74
	j	.trax_main.156
	.loc	3 54 71
	neg_s	$f29, $f4
.trax_main.155:
	.loc	4 22 93
	add_s	$27, $14, $15
	add_s	$27, $27, $24
	.loc	3 59 19
	add_s	$f29, $27, $2
.trax_main.156:
	.loc	3 85 93
	mul_s	$f4, $f2, $8
	.loc	3 60 18
	c_olt_s	$zero, $f4
	bc1f	.trax_main.162
	add_s	$f7, $9, $11
.trax_main.157:
	add_s	$f6, $f7, $12
	add_s	$2, $f6, $f4
	.loc	3 44 21
	and_m	$f6, $2, $f13
	lw	$f20, 104($sp)
	.loc	3 45 13
	c_olt_s	$f6, $f20
	bc1f	.trax_main.159
	nop
.trax_main.158:
	lw	$16, 48($sp)
	add_s	$f30, $2, $16
	.loc	3 46 20
	j	.trax_main.170
	lw	$f27, 84($sp)
.trax_main.159:
	lw	$f1, 100($sp)
	.loc	3 47 13
	c_olt_s	$f6, $f1
	bc1f	.trax_main.161.d
	mul_s	$f15, $f6, $f5
.trax_main.160:
	lw	$f22, 96($sp)
	mul_s	$f3, $2, $f22
	.loc	3 49 27
	and_m	$f6, $f3, $f13
	mul_s	$f6, $f6, $f5
	.loc	3 49 32
	add_s	$f4, $f3, $f6
	lw	$f21, 88($sp)
	mul_s	$f30, $f4, $f21
	.loc	3 49 50
	j	.trax_main.170
	lw	$f27, 84($sp)
.trax_main.161:
	mul_s	$f15, $f6, $f5
.trax_main.161.d:
	.loc	3 51 20
	add_s	$f30, $2, $f15
	j	.trax_main.170
	lw	$f27, 84($sp)
.trax_main.162:
	.loc	3 60 51
	c_olt_s	$f4, $zero
	bc1f	.trax_main.169.d
	.loc	4 22 104
	add_s	$f2, $9, $11
.trax_main.163:
	add_s	$9, $9, $11
	add_s	$9, $9, $12
	add_s	$9, $9, $f4
	.loc	3 54 71
	neg_s	$9, $9
	.loc	3 44 21
	and_m	$11, $9, $f13
	lw	$f20, 104($sp)
	.loc	3 45 13
	c_olt_s	$11, $f20
	bc1f	.trax_main.165
	nop
.trax_main.164:
	lw	$16, 48($sp)
	.loc	3 46 20
	j	.trax_main.168
	add_s	$14, $9, $16
.trax_main.165:
	lw	$f1, 100($sp)
	.loc	3 47 13
	c_olt_s	$11, $f1
	bc1f	.trax_main.167.d
	mul_s	$25, $11, $f5
.trax_main.166:
	lw	$f22, 96($sp)
	mul_s	$9, $9, $f22
	.loc	3 49 27
	and_m	$11, $9, $f13
	mul_s	$11, $11, $f5
	.loc	3 49 32
	add_s	$9, $9, $11
	lw	$f21, 88($sp)
	.loc	3 49 50
	j	.trax_main.168
	mul_s	$14, $9, $f21
.trax_main.167:
	mul_s	$25, $11, $f5
.trax_main.167.d:
	.loc	3 51 20
	add_s	$14, $9, $25
.trax_main.168:
	.loc	3 54 71
	neg_s	$f30, $14
	.loc	3 60 74
	j	.trax_main.170
	lw	$f27, 84($sp)
.trax_main.169:
	.loc	4 22 104
	add_s	$f2, $9, $11
.trax_main.169.d:
	add_s	$f2, $f2, $12
	.loc	3 59 19
	add_s	$f30, $f2, $f4
	lw	$f27, 84($sp)
.trax_main.170:
	.loc	4 23 82
	sub_s	$9, $f27, $f26
	lw	$f8, 80($sp)
	sw	$f27, 84($sp)
	.loc	4 23 93
	sub_s	$11, $f8, $f29
	.loc	4 27 73
	mul_s	$13, $9, $9
	.loc	4 27 85
	mul_s	$14, $11, $11
	lw	$f17, 76($sp)
	.loc	4 23 104
	sub_s	$12, $f17, $f30
	.loc	4 27 85
	add_s	$13, $13, $14
	.loc	4 27 97
	mul_s	$14, $12, $12
	add_s	$14, $13, $14
	FPINVSQRT	$13, $14
	.loc	4 25 78
	mul_s	$f15, $9, $13
	.loc	4 25 87
	mul_s	$f16, $11, $13
	.loc	4 27 73
	mul_s	$9, $10, $f15
	.loc	4 27 85
	mul_s	$10, $5, $f16
	.loc	4 25 96
	mul_s	$f17, $12, $13
	.loc	4 27 85
	add_s	$9, $9, $10
	.loc	4 27 97
	mul_s	$8, $8, $f17
	add_s	$13, $9, $8
	.loc	10 75 16
	c_ole_s	$13, $zero
	bc1f	.trax_main.172
	.loc	9 58 18
	FPSQRT	$f31, $14
.trax_main.171:
	lw	$9, 60($sp)
	lw	$13, 40($sp)
	.loc	10 75 16
	j	.trax_main.249
	lw	$17, 52($sp)
.trax_main.172:
	.loc	7 94 22
	and_m	$8, $f15, $f13
	.loc	7 94 43
	and_m	$9, $f16, $f13
	.loc	7 95 18
	c_ole_s	$9, $8
	bc1f	.trax_main.177
	sw	$13, 4($sp)
.trax_main.174:
	.loc	7 94 64
	and_m	$10, $f17, $f13
	.loc	7 95 30
	c_ole_s	$10, $8
	bc1f	.trax_main.177.d
	and_m	$10, $f17, $f13
.trax_main.175:
	j	.trax_main.178
	lw	$4, 40($sp)
.trax_main.177:
	and_m	$10, $f17, $f13
.trax_main.177.d:
	c_ole_s	$10, $9
	lw	$16, 48($sp)
	lw	$f24, 72($sp)
	move	$4, $f24
	movt	$4, $16, $fcc0
.trax_main.178:
	.loc	5 31 26
	sub_s	$10, $f26, $f26
	.loc	5 31 48
	sub_s	$12, $f29, $f29
	.loc	5 31 70
	sub_s	$11, $f30, $f30
	.loc	5 31 48
	add_s	$12, $10, $12
	.loc	5 31 92
	sub_s	$10, $f15, $f15
	.loc	5 31 70
	add_s	$12, $12, $11
	.loc	5 31 114
	sub_s	$11, $f16, $f16
	.loc	5 31 92
	add_s	$10, $12, $10
	.loc	5 31 136
	sub_s	$12, $f17, $f17
	.loc	5 31 114
	add_s	$10, $10, $11
	.loc	5 31 136
	add_s	$10, $10, $12
	.loc	5 32 17
	c_eq_s	$10, $zero
	bc1t	.trax_main.180.d
	.loc	5 32 48
	add_s	$8, $8, $9
.trax_main.179:
	.loc	5 32 17
	j	.trax_main.181
	lw	$2, 40($sp)
.trax_main.180:
	.loc	5 32 48
	add_s	$8, $8, $9
.trax_main.180.d:
	and_m	$9, $f17, $f13
	.loc	5 32 65
	add_s	$8, $8, $9
	c_olt_s	$zero, $8
	lw	$16, 48($sp)
	move	$2, $16
	movf	$2, $zero, $fcc0
.trax_main.181:
	c_ole_s	$zero, $f31
	lw	$16, 48($sp)
	move	$9, $16
	movf	$9, $zero, $fcc0
	lw	$8, 40($sp)
	movz	$9, $8, $2
	.loc	8 79 34
	bnez	$9, .trax_main.183.d
	FPINV	$5, $f17
.trax_main.182:
	lw	$8, 40($sp)
	lw	$9, 60($sp)
	lw	$13, 4($sp)
	lw	$6, 40($sp)
	j	.trax_main.248
	lw	$17, 52($sp)
.trax_main.183:
	FPINV	$5, $f17
.trax_main.183.d:
	FPINV	$f23, $f16
	FPINV	$f28, $f15
	c_olt_s	$5, $zero
	lw	$8, 40($sp)
	lw	$f18, 20($sp)
	move	$12, $8
	movt	$12, $f18, $fcc0
	c_olt_s	$f23, $zero
	move	$11, $8
	movt	$11, $f18, $fcc0
	c_olt_s	$f28, $zero
	move	$10, $8
	movt	$10, $f18, $fcc0
	subu	$13, $f18, $10
	lw	$22, 64($sp)
	sw	$13, 44($sp)
	subu	$13, $22, $11
	lw	$6, 44($sp)
	.loc	5 71 75
	addu	$8, $1, $6
	lw	$19, 68($sp)
	subu	$14, $19, $12
	.loc	5 72 79
	addu	$15, $1, $13
	.loc	5 71 75
	LOAD	$9, $8, 0
	.loc	5 71 29
	addu	$2, $1, $10
	.loc	5 73 79
	addu	$24, $1, $14
	.loc	5 72 79
	LOAD	$15, $15, 0
	addu	$f1, $1, $11
	.loc	5 71 29
	LOAD	$6, $2, 0
	.loc	5 73 79
	LOAD	$24, $24, 0
	addu	$f6, $1, $12
	.loc	5 72 34
	LOAD	$f3, $f1, 1
	.loc	5 73 34
	LOAD	$f7, $f6, 2
	.loc	5 71 81
	sub_s	$26, $9, $f26
	.loc	5 72 85
	sub_s	$25, $15, $f29
	.loc	5 71 35
	sub_s	$f4, $6, $f26
	.loc	5 73 85
	sub_s	$6, $24, $f30
	.loc	5 71 92
	mul_s	$15, $26, $f28
	.loc	5 72 39
	sub_s	$f10, $f3, $f29
	.loc	5 72 96
	mul_s	$27, $25, $f23
	.loc	5 73 39
	sub_s	$f18, $f7, $f30
	.loc	5 71 46
	mul_s	$f8, $f4, $f28
	.loc	5 73 96
	mul_s	$f1, $6, $5
	mul_s	$26, $15, $f11
	.loc	5 72 50
	mul_s	$f10, $f10, $f23
	mul_s	$27, $27, $f11
	.loc	5 73 50
	mul_s	$f18, $f18, $5
	FPMAX	$8, $f8, $zero
	mul_s	$2, $f1, $f11
	.loc	5 76 36
	FPMIN	$6, $26, $f31
	.loc	5 75 36
	FPMAX	$8, $f10, $8
	.loc	5 76 36
	FPMIN	$6, $27, $6
	.loc	5 75 36
	FPMAX	$3, $f18, $8
	.loc	5 76 36
	FPMIN	$6, $2, $6
	.loc	5 87 12
	c_ole_s	$3, $6
	bc1t	.trax_main.185.d
	.loc	6 10 25
	c_ole_s	$f0, $3
.trax_main.184:
	lw	$8, 40($sp)
	lw	$9, 60($sp)
	lw	$13, 4($sp)
	lw	$6, 40($sp)
	.loc	5 87 12
	j	.trax_main.248
	lw	$17, 52($sp)
.trax_main.185:
	.loc	6 10 25
	c_ole_s	$f0, $3
.trax_main.185.d:
	bc1f	.trax_main.187.d
	xori	$7, $4, 1
.trax_main.186:
	lw	$8, 40($sp)
	lw	$9, 60($sp)
	lw	$13, 4($sp)
	lw	$6, 40($sp)
	j	.trax_main.248
	lw	$17, 52($sp)
.trax_main.187:
	xori	$7, $4, 1
.trax_main.187.d:
	addiu	$15, $4, 1
	xori	$f1, $4, 2
	move	$9, $f17
	movz	$9, $f16, $7
	lw	$8, 40($sp)
	movz	$15, $8, $f1
	movz	$9, $f15, $4
	addiu	$6, $15, 1
	xori	$f2, $15, 2
	movz	$6, $8, $f2
	c_olt_s	$9, $zero
	move	$25, $6
	movt	$25, $15, $fcc0
	movt	$15, $6, $fcc0
	xori	$f2, $15, 1
	xori	$3, $25, 1
	move	$f1, $f17
	movz	$f1, $f16, $f2
	movz	$f17, $f16, $3
	movz	$f1, $f15, $15
	movz	$f17, $f15, $25
	.loc	9 48 16
	div_s	$26, $f1, $9
	div_s	$27, $f17, $9
	FPINV	$2, $9
	xori	$f15, $15, 1
	xori	$f8, $4, 1
	xori	$f7, $25, 1
	move	$6, $f30
	movz	$6, $f29, $f15
	move	$7, $f30
	movz	$7, $f29, $f8
	move	$f3, $f30
	movz	$f3, $f29, $f7
	movz	$6, $f26, $15
	movz	$7, $f26, $4
	movz	$f3, $f26, $25
	.loc	8 89 39
	addiu	$f6, $sp, 704
	lw	$f1, 40($sp)
	lw	$f7, 40($sp)
.trax_main.188:
	sll	$f8, $f1, 3
	.loc	8 82 30
	addu	$f4, $1, $f8
	.loc	8 83 27
	LOAD	$f15, $f4, 6
	.loc	8 85 21
	bgez	$f15, .trax_main.200
	nop
.trax_main.189:
	LOAD	$24, $f4, 7
	sll	$f8, $24, 3
	.loc	8 86 51
	addu	$9, $1, $f8
	lw	$f15, 44($sp)
	.loc	5 71 75
	addu	$f4, $9, $f15
	.loc	5 72 79
	addu	$f2, $9, $13
	.loc	5 71 75
	LOAD	$f1, $f4, 0
	.loc	5 71 29
	addu	$f8, $9, $10
	.loc	5 73 79
	addu	$f15, $9, $14
	.loc	5 72 79
	LOAD	$f10, $f2, 0
	addu	$f16, $9, $11
	.loc	5 71 29
	LOAD	$16, $f8, 0
	.loc	5 73 79
	LOAD	$17, $f15, 0
	addu	$f17, $9, $12
	.loc	5 72 34
	LOAD	$9, $f16, 1
	.loc	5 73 34
	LOAD	$f18, $f17, 2
	.loc	5 71 81
	sub_s	$f1, $f1, $f26
	.loc	5 72 85
	sub_s	$3, $f10, $f29
	.loc	5 71 35
	sub_s	$f10, $16, $f26
	.loc	5 73 85
	sub_s	$16, $17, $f30
	.loc	5 71 92
	mul_s	$19, $f1, $f28
	.loc	5 72 39
	sub_s	$f1, $9, $f29
	.loc	5 72 96
	mul_s	$17, $3, $f23
	.loc	5 73 39
	sub_s	$9, $f18, $f30
	.loc	5 71 46
	mul_s	$f18, $f10, $f28
	.loc	5 73 96
	mul_s	$f10, $16, $5
	mul_s	$16, $19, $f11
	.loc	5 72 50
	mul_s	$f1, $f1, $f23
	mul_s	$17, $17, $f11
	.loc	5 73 50
	mul_s	$9, $9, $5
	FPMAX	$8, $f18, $zero
	mul_s	$f10, $f10, $f11
	.loc	5 76 36
	FPMIN	$f18, $16, $f31
	.loc	5 75 36
	FPMAX	$8, $f1, $8
	.loc	5 76 36
	FPMIN	$f18, $17, $f18
	.loc	5 75 36
	FPMAX	$9, $9, $8
	.loc	5 76 36
	FPMIN	$f10, $f10, $f18
	c_ole_s	$9, $f10
	movf	$9, $f0, $fcc0
	.loc	8 88 17
	c_olt_s	$9, $f0
	bc1f	.trax_main.194.d
	.loc	8 93 17
	c_olt_s	$9, $f0
.trax_main.191:
	.loc	5 71 75
	LOAD	$19, $f4, 8
	.loc	5 72 79
	LOAD	$16, $f2, 8
	.loc	5 71 29
	LOAD	$f10, $f8, 8
	.loc	5 73 79
	LOAD	$17, $f15, 8
	.loc	5 72 34
	LOAD	$f1, $f16, 9
	.loc	5 73 34
	LOAD	$f18, $f17, 10
	.loc	5 71 81
	sub_s	$8, $19, $f26
	.loc	5 72 85
	sub_s	$3, $16, $f29
	.loc	5 71 35
	sub_s	$16, $f10, $f26
	.loc	5 73 85
	sub_s	$17, $17, $f30
	.loc	5 71 92
	mul_s	$20, $8, $f28
	.loc	5 72 39
	sub_s	$f10, $f1, $f29
	.loc	5 72 96
	mul_s	$19, $3, $f23
	.loc	5 73 39
	sub_s	$f1, $f18, $f30
	.loc	5 71 46
	mul_s	$f18, $16, $f28
	.loc	5 73 96
	mul_s	$16, $17, $5
	mul_s	$17, $20, $f11
	.loc	5 72 50
	mul_s	$f10, $f10, $f23
	mul_s	$19, $19, $f11
	.loc	5 73 50
	mul_s	$f1, $f1, $5
	FPMAX	$8, $f18, $zero
	mul_s	$f18, $16, $f11
	.loc	5 76 36
	FPMIN	$3, $17, $f31
	.loc	5 75 36
	FPMAX	$8, $f10, $8
	.loc	5 76 36
	FPMIN	$3, $19, $3
	.loc	5 75 36
	FPMAX	$f10, $f1, $8
	.loc	5 76 36
	FPMIN	$f18, $f18, $3
	c_ole_s	$f10, $f18
	movf	$f10, $f0, $fcc0
	.loc	8 88 23
	c_olt_s	$f10, $f0
	bc1f	.trax_main.194
	addiu	$f18, $24, 1
.trax_main.193:
	sll	$f15, $f7, 2
	.loc	8 89 23
	addu	$f15, $f6, $f15
	sw	$f18, 0($f15)
	addiu	$f7, $f7, 1
	.loc	8 90 24
	j	.trax_main.188
	move	$f1, $24
.trax_main.194:
	.loc	8 93 17
	c_olt_s	$9, $f0
.trax_main.194.d:
	bc1t	.trax_main.199.d
	addiu	$f1, $24, 1
.trax_main.196:
	LOAD	$f10, $f4, 8
	LOAD	$f2, $f2, 8
	LOAD	$f18, $f8, 8
	LOAD	$f4, $f15, 8
	LOAD	$f16, $f16, 9
	LOAD	$f1, $f17, 10
	sub_s	$3, $f10, $f26
	sub_s	$f10, $f2, $f29
	sub_s	$f17, $f18, $f26
	sub_s	$f8, $f4, $f30
	mul_s	$f18, $3, $f28
	sub_s	$f2, $f16, $f29
	mul_s	$f10, $f10, $f23
	sub_s	$f1, $f1, $f30
	mul_s	$f4, $f17, $f28
	mul_s	$f15, $f8, $5
	mul_s	$f8, $f18, $f11
	mul_s	$f2, $f2, $f23
	mul_s	$f10, $f10, $f11
	mul_s	$f1, $f1, $5
	FPMAX	$8, $f4, $zero
	mul_s	$f4, $f15, $f11
	FPMIN	$f8, $f8, $f31
	FPMAX	$8, $f2, $8
	FPMIN	$f10, $f10, $f8
	FPMAX	$f8, $f1, $8
	FPMIN	$f10, $f4, $f10
	c_ole_s	$f8, $f10
	movf	$f8, $f0, $fcc0
	.loc	8 93 23
	c_olt_s	$f8, $f0
	bc1t	.trax_main.199.d
	addiu	$f1, $24, 1
.trax_main.198:
	lw	$9, 60($sp)
	j	.trax_main.245
	lw	$17, 52($sp)
.trax_main.199:
	addiu	$f1, $24, 1
.trax_main.199.d:
	c_olt_s	$9, $f0
	.loc	8 94 24
	j	.trax_main.188
	movt	$f1, $24, $fcc0
.trax_main.200:
	.loc	8 98 33
	blez	$f15, .trax_main.202
	.loc	8 84 27
	LOAD	$f16, $f4, 7
.trax_main.201:
	.loc	8 98 33
	j	.trax_main.203
	lw	$f2, 40($sp)
.trax_main.202:
	lw	$9, 60($sp)
	j	.trax_main.245
	lw	$17, 52($sp)
.trax_main.203:
	.loc	7 184 34
	addu	$f10, $f16, $25
	.loc	7 184 50
	addu	$f8, $f16, $4
	.loc	7 184 18
	addu	$f1, $f16, $15
	.loc	7 187 43
	LOAD	$24, $f10, 6
	.loc	7 185 43
	LOAD	$f18, $f10, 0
	.loc	7 186 63
	LOAD	$f17, $f8, 3
	.loc	7 185 63
	LOAD	$f4, $f8, 0
	.loc	7 187 63
	LOAD	$f8, $f8, 6
	.loc	7 186 43
	LOAD	$19, $f10, 3
	.loc	7 186 23
	LOAD	$17, $f1, 3
	.loc	7 185 23
	LOAD	$9, $f1, 0
	.loc	7 187 23
	LOAD	$20, $f1, 6
	.loc	7 191 54
	sub_s	$22, $24, $f18
	.loc	7 191 102
	sub_s	$16, $f17, $f4
	.loc	7 191 65
	sub_s	$fp, $f8, $f4
	.loc	7 191 91
	sub_s	$f10, $19, $f18
	.loc	7 191 80
	sub_s	$f1, $17, $9
	.loc	7 191 43
	sub_s	$23, $20, $9
	.loc	4 31 21
	mul_s	$3, $22, $16
	.loc	4 31 33
	mul_s	$8, $fp, $f10
	.loc	4 31 44
	mul_s	$fp, $fp, $f1
	.loc	4 31 56
	mul_s	$16, $23, $16
	.loc	4 31 33
	sub_s	$3, $3, $8
	.loc	4 31 56
	sub_s	$16, $fp, $16
	.loc	4 31 67
	mul_s	$f10, $23, $f10
	.loc	4 31 79
	mul_s	$f1, $22, $f1
	.loc	4 27 73
	mul_s	$8, $3, $3
	.loc	4 27 85
	mul_s	$3, $16, $16
	.loc	4 31 79
	sub_s	$f10, $f10, $f1
	.loc	4 27 85
	add_s	$8, $8, $3
	.loc	4 27 97
	mul_s	$f10, $f10, $f10
	add_s	$f10, $8, $f10
	.loc	7 192 29
	c_eq_s	$f10, $zero
	bc1f	.trax_main.205.d
	.loc	7 197 58
	sub_s	$f8, $f8, $7
.trax_main.204:
	lw	$9, 60($sp)
	.loc	7 192 29
	j	.trax_main.242
	lw	$17, 52($sp)
.trax_main.205:
	.loc	7 197 58
	sub_s	$f8, $f8, $7
.trax_main.205.d:
	.loc	7 196 58
	sub_s	$f17, $f17, $7
	.loc	7 197 22
	sub_s	$f10, $20, $6
	.loc	7 200 29
	mul_s	$f1, $26, $f8
	.loc	7 196 40
	sub_s	$16, $19, $f3
	.loc	7 199 51
	mul_s	$19, $27, $f17
	.loc	7 197 40
	sub_s	$20, $24, $f3
	.loc	7 200 51
	mul_s	$22, $27, $f8
	.loc	7 196 22
	sub_s	$17, $17, $6
	.loc	7 199 29
	mul_s	$3, $26, $f17
	.loc	7 200 29
	sub_s	$24, $f10, $f1
	.loc	7 199 51
	sub_s	$19, $16, $19
	.loc	7 200 51
	sub_s	$20, $20, $22
	.loc	7 199 29
	sub_s	$f27, $17, $3
	.loc	7 143 19
	mul_s	$23, $24, $19
	.loc	7 143 27
	mul_s	$17, $20, $f27
	sub_s	$22, $23, $17
	.loc	7 144 23
	c_eq_s	$22, $zero
	bc1f	.trax_main.208
	.loc	7 133 26
	mul_s	$f1, $18, $24
.trax_main.207:
	.loc	7 133 44
	mul_s	$f10, $18, $19
	.loc	7 133 26
	mul_s	$16, $18, $20
	.loc	7 133 44
	mul_s	$f20, $18, $f27
	.loc	7 134 27
	sub_s	$3, $f1, $24
	.loc	7 134 47
	sub_s	$fp, $f10, $19
	.loc	7 134 27
	sub_s	$f21, $16, $20
	.loc	7 134 47
	sub_s	$f22, $f20, $f27
	.loc	7 134 27
	sub_s	$22, $f1, $3
	.loc	7 134 47
	sub_s	$f10, $f10, $fp
	.loc	7 134 27
	sub_s	$fp, $16, $f21
	.loc	7 134 47
	sub_s	$16, $f20, $f22
	.loc	7 135 20
	sub_s	$f20, $24, $22
	.loc	7 136 34
	mul_s	$3, $22, $f10
	.loc	7 135 20
	sub_s	$f24, $20, $fp
	.loc	7 136 34
	mul_s	$f21, $fp, $16
	.loc	7 135 33
	sub_s	$f1, $19, $f10
	.loc	7 136 34
	sub_s	$23, $23, $3
	.loc	7 136 45
	mul_s	$3, $f20, $f10
	.loc	7 135 33
	sub_s	$f10, $f27, $16
	.loc	7 136 34
	sub_s	$17, $17, $f21
	.loc	7 136 45
	mul_s	$8, $f24, $16
	sub_s	$23, $23, $3
	.loc	7 136 56
	mul_s	$3, $22, $f1
	.loc	7 136 45
	sub_s	$16, $17, $8
	.loc	7 136 56
	mul_s	$17, $fp, $f10
	.loc	7 136 17
	mul_s	$f1, $f20, $f1
	.loc	7 136 56
	sub_s	$8, $23, $3
	.loc	7 136 17
	mul_s	$3, $f24, $f10
	.loc	7 136 56
	sub_s	$f10, $16, $17
	sub_s	$8, $f1, $8
	sub_s	$3, $3, $f10
	.loc	7 145 60
	sub_s	$22, $8, $3
.trax_main.208:
	.loc	7 195 58
	sub_s	$f4, $f4, $7
	.loc	7 195 22
	sub_s	$f10, $9, $6
	.loc	7 198 29
	mul_s	$8, $26, $f4
	.loc	7 195 40
	sub_s	$f18, $f18, $f3
	.loc	7 198 51
	mul_s	$9, $27, $f4
	.loc	7 198 29
	sub_s	$f24, $f10, $8
	.loc	7 198 51
	sub_s	$9, $f18, $9
	.loc	7 143 19
	mul_s	$17, $f24, $20
	.loc	7 143 27
	mul_s	$f18, $9, $24
	sub_s	$23, $17, $f18
	.loc	7 144 23
	c_eq_s	$23, $zero
	bc1f	.trax_main.211
	.loc	7 133 26
	mul_s	$f1, $18, $f24
.trax_main.210:
	mul_s	$f10, $18, $20
	mul_s	$16, $18, $9
	mul_s	$f20, $18, $24
	.loc	7 134 27
	sub_s	$3, $f1, $f24
	sub_s	$fp, $f10, $20
	sub_s	$f21, $16, $9
	sub_s	$f22, $f20, $24
	sub_s	$23, $f1, $3
	sub_s	$f10, $f10, $fp
	sub_s	$fp, $16, $f21
	sub_s	$16, $f20, $f22
	.loc	7 135 20
	sub_s	$f20, $f24, $23
	.loc	7 136 34
	mul_s	$3, $23, $f10
	.loc	7 135 20
	sub_s	$f21, $9, $fp
	.loc	7 136 34
	mul_s	$f22, $fp, $16
	sub_s	$f1, $20, $f10
	sub_s	$17, $17, $3
	.loc	7 136 45
	mul_s	$3, $f20, $f10
	sub_s	$f10, $24, $16
	.loc	7 136 34
	sub_s	$f22, $f18, $f22
	.loc	7 136 45
	mul_s	$8, $f21, $16
	sub_s	$f18, $17, $3
	.loc	7 136 56
	mul_s	$3, $23, $f1
	.loc	7 136 45
	sub_s	$16, $f22, $8
	.loc	7 136 56
	mul_s	$17, $fp, $f10
	.loc	7 136 17
	mul_s	$f1, $f20, $f1
	.loc	7 136 56
	sub_s	$8, $f18, $3
	.loc	7 136 17
	mul_s	$f10, $f21, $f10
	.loc	7 136 56
	sub_s	$f18, $16, $17
	sub_s	$8, $f1, $8
	sub_s	$f18, $f10, $f18
	.loc	7 145 60
	sub_s	$23, $8, $f18
.trax_main.211:
	.loc	7 143 19
	mul_s	$fp, $f27, $9
	.loc	7 143 27
	mul_s	$17, $19, $f24
	sub_s	$f18, $fp, $17
	.loc	7 144 23
	c_eq_s	$f18, $zero
	bc1f	.trax_main.214.d
	.loc	7 204 14
	c_olt_s	$22, $zero
.trax_main.213:
	mul_s	$f18, $18, $f27
	mul_s	$f1, $18, $9
	mul_s	$16, $18, $19
	mul_s	$f21, $18, $f24
	sub_s	$3, $f18, $f27
	sub_s	$f10, $f1, $9
	sub_s	$8, $16, $19
	sub_s	$f22, $f21, $f24
	sub_s	$f18, $f18, $3
	sub_s	$f10, $f1, $f10
	sub_s	$f20, $16, $8
	sub_s	$16, $f21, $f22
	sub_s	$f21, $f27, $f18
	.loc	7 136 34
	mul_s	$8, $f18, $f10
	sub_s	$f22, $19, $f20
	mul_s	$3, $f20, $16
	sub_s	$f1, $9, $f10
	sub_s	$fp, $fp, $8
	.loc	7 136 45
	mul_s	$8, $f21, $f10
	sub_s	$f10, $f24, $16
	.loc	7 136 34
	sub_s	$3, $17, $3
	.loc	7 136 45
	mul_s	$16, $f22, $16
	sub_s	$fp, $fp, $8
	.loc	7 136 56
	mul_s	$8, $f18, $f1
	.loc	7 136 45
	sub_s	$f18, $3, $16
	.loc	7 136 56
	mul_s	$16, $f20, $f10
	.loc	7 136 17
	mul_s	$3, $f21, $f1
	.loc	7 136 56
	sub_s	$8, $fp, $8
	.loc	7 136 17
	mul_s	$f1, $f22, $f10
	.loc	7 136 56
	sub_s	$f18, $f18, $16
	sub_s	$8, $3, $8
	sub_s	$f18, $f1, $f18
	.loc	7 145 60
	sub_s	$f18, $8, $f18
.trax_main.214:
	.loc	7 204 14
	c_olt_s	$22, $zero
.trax_main.214.d:
	bc1t	.trax_main.221
	.loc	7 204 26
	c_olt_s	$23, $zero
.trax_main.216:
	bc1t	.trax_main.221
	.loc	7 204 38
	c_olt_s	$f18, $zero
.trax_main.218:
	bc1f	.trax_main.228.d
	.loc	7 206 21
	add_s	$8, $22, $23
.trax_main.221:
	.loc	7 204 52
	c_olt_s	$zero, $22
	bc1f	.trax_main.223.d
	.loc	7 204 64
	c_olt_s	$zero, $23
.trax_main.222:
	lw	$9, 60($sp)
	.loc	7 204 52
	j	.trax_main.242
	lw	$17, 52($sp)
.trax_main.223:
	.loc	7 204 64
	c_olt_s	$zero, $23
.trax_main.223.d:
	bc1f	.trax_main.225.d
	.loc	7 204 76
	c_olt_s	$zero, $f18
.trax_main.224:
	lw	$9, 60($sp)
	.loc	7 204 64
	j	.trax_main.242
	lw	$17, 52($sp)
.trax_main.225:
	.loc	7 204 76
	c_olt_s	$zero, $f18
.trax_main.225.d:
	bc1f	.trax_main.228.d
	.loc	7 206 21
	add_s	$8, $22, $23
.trax_main.226:
	lw	$9, 60($sp)
	.loc	7 204 76
	j	.trax_main.242
	lw	$17, 52($sp)
.trax_main.228:
	.loc	7 206 21
	add_s	$8, $22, $23
.trax_main.228.d:
	.loc	7 206 25
	add_s	$17, $8, $f18
	.loc	7 207 17
	and_m	$8, $17, $f13
	.loc	7 207 24
	c_olt_s	$zero, $8
	bc1t	.trax_main.230.d
	.loc	7 211 22
	c_olt_s	$17, $zero
.trax_main.229:
	lw	$9, 60($sp)
	.loc	7 207 24
	j	.trax_main.242
	lw	$17, 52($sp)
.trax_main.230:
	.loc	7 211 22
	c_olt_s	$17, $zero
.trax_main.230.d:
	bc1f	.trax_main.232
	mul_s	$8, $2, $f4
.trax_main.231:
	mul_s	$3, $2, $f17
	mul_s	$8, $22, $8
	mul_s	$3, $23, $3
	mul_s	$f1, $2, $f8
	add_s	$8, $8, $3
	mul_s	$3, $f18, $f1
	add_s	$8, $8, $3
	.loc	7 211 30
	j	.trax_main.233
	neg_s	$f1, $8
.trax_main.232:
	.loc	7 209 24
	mul_s	$8, $2, $f4
	.loc	7 209 41
	mul_s	$3, $2, $f17
	.loc	7 210 26
	mul_s	$8, $22, $8
	.loc	7 210 35
	mul_s	$3, $23, $3
	.loc	7 209 58
	mul_s	$f1, $2, $f8
	.loc	7 210 35
	add_s	$8, $8, $3
	.loc	7 210 44
	mul_s	$3, $f18, $f1
	add_s	$f1, $8, $3
.trax_main.233:
	.loc	7 212 30
	neg_s	$3, $17
	c_olt_s	$17, $zero
	movf	$3, $17, $fcc0
	mul_s	$8, $zero, $3
	.loc	7 213 23
	c_olt_s	$8, $f1
	bc1t	.trax_main.235.d
	.loc	7 213 42
	mul_s	$8, $f31, $3
.trax_main.234:
	lw	$9, 60($sp)
	.loc	7 213 23
	j	.trax_main.242
	lw	$17, 52($sp)
.trax_main.235:
	.loc	7 213 42
	mul_s	$8, $f31, $3
.trax_main.235.d:
	c_ole_s	$f1, $8
	bc1t	.trax_main.237.d
	mul_s	$fp, $2, $f4
.trax_main.236:
	lw	$9, 60($sp)
	j	.trax_main.242
	lw	$17, 52($sp)
.trax_main.237:
	mul_s	$fp, $2, $f4
.trax_main.237.d:
	mul_s	$f17, $2, $f17
	mul_s	$f4, $2, $f8
	.loc	7 219 38
	and_m	$8, $fp, $f13
	.loc	7 219 49
	and_m	$3, $f17, $f13
	.loc	7 221 38
	and_m	$9, $9, $f13
	.loc	7 221 49
	and_m	$f8, $19, $f13
	.loc	7 219 49
	FPMAX	$8, $8, $3
	.loc	7 219 61
	and_m	$f1, $f4, $f13
	.loc	7 221 49
	FPMAX	$9, $9, $f8
	.loc	7 221 61
	and_m	$3, $20, $f13
	.loc	7 219 61
	FPMAX	$f8, $8, $f1
	.loc	7 220 38
	and_m	$8, $f24, $f13
	.loc	7 220 49
	and_m	$f1, $f27, $f13
	.loc	7 221 61
	FPMAX	$19, $9, $3
	.loc	7 220 49
	FPMAX	$8, $8, $f1
	.loc	7 220 61
	and_m	$9, $24, $f13
	.loc	7 224 49
	add_s	$24, $19, $f8
	.loc	7 220 61
	FPMAX	$f1, $8, $9
	lw	$9, 60($sp)
	mul_s	$8, $9, $f1
	mul_s	$3, $21, $24
	.loc	7 223 49
	add_s	$f10, $f1, $f8
	FPINV	$24, $17
	.loc	7 225 56
	mul_s	$8, $8, $19
	.loc	7 225 75
	mul_s	$3, $3, $f1
	mul_s	$f10, $21, $f10
	add_s	$f1, $8, $3
	.loc	7 225 94
	mul_s	$3, $f10, $19
	.loc	7 226 37
	and_m	$f10, $22, $f13
	.loc	7 226 47
	and_m	$8, $23, $f13
	FPMAX	$f10, $f10, $8
	.loc	7 226 58
	and_m	$16, $f18, $f13
	.loc	7 225 94
	add_s	$8, $f1, $3
	.loc	7 226 58
	FPMAX	$f1, $f10, $16
	mul_s	$3, $f19, $f1
	lw	$f10, 56($sp)
	mul_s	$8, $f10, $8
	.loc	7 227 55
	mul_s	$3, $3, $f8
	.loc	7 227 74
	mul_s	$f10, $8, $f8
	mul_s	$f8, $f19, $f8
	mul_s	$8, $22, $fp
	mul_s	$f17, $23, $f17
	add_s	$3, $3, $f10
	.loc	7 227 93
	mul_s	$f1, $f8, $f1
	add_s	$f17, $8, $f17
	mul_s	$f18, $f18, $f4
	add_s	$8, $3, $f1
	add_s	$f17, $f17, $f18
	lw	$17, 52($sp)
	mul_s	$8, $17, $8
	.loc	7 227 108
	and_m	$3, $24, $f13
	.loc	7 216 26
	mul_s	$24, $f17, $24
	.loc	7 227 108
	mul_s	$8, $8, $3
	.loc	7 228 19
	c_olt_s	$8, $24
	bc1f	.trax_main.242
	.loc	6 10 25
	c_olt_s	$24, $f0
.trax_main.239:
	bc1f	.trax_main.242.d
	addiu	$f2, $f2, 1
.trax_main.240:
	lw	$8, 40($sp)
	lw	$13, 4($sp)
	j	.trax_main.248
	lw	$6, 48($sp)
.trax_main.242:
	addiu	$f2, $f2, 1
.trax_main.242.d:
	.loc	8 98 33
	beq	$f2, $f15, .trax_main.245
	addiu	$f16, $f16, 11
.trax_main.243:
	sw	$17, 52($sp)
	j	.trax_main.203
	sw	$9, 60($sp)
.trax_main.245:
	.loc	8 103 19
	bnez	$f7, .trax_main.247.d
	sll	$f16, $f7, 2
.trax_main.246:
	lw	$8, 40($sp)
	lw	$13, 4($sp)
	j	.trax_main.248
	lw	$6, 40($sp)
.trax_main.247:
	sll	$f16, $f7, 2
.trax_main.247.d:
	addu	$f15, $f6, $f16
	.loc	8 105 22
	lw	$f1, -4($f15)
	addiu	$f7, $f7, -1
	sw	$17, 52($sp)
	j	.trax_main.188
	sw	$9, 60($sp)
.trax_main.248:
	lw	$8, 40($sp)
	movn	$13, $8, $6
.trax_main.249:
	.loc	7 70 54
	LOAD	$15, $f25, 10
	lw	$f8, 28($sp)
	mul_s	$12, $f8, $13
	lw	$f15, 36($sp)
	mul	$24, $15, $f15
	lw	$7, 32($sp)
	.loc	3 28 90
	addu	$10, $7, $24
	.loc	4 53 63
	LOAD	$13, $10, 4
	.loc	4 53 79
	LOAD	$14, $10, 5
	.loc	4 53 95
	LOAD	$11, $10, 6
	lw	$f7, 24($sp)
	add_s	$15, $f7, $12
	.loc	4 25 78
	mul_s	$f10, $13, $15
	.loc	4 25 87
	mul_s	$f17, $14, $15
	.loc	4 25 96
	mul_s	$f16, $11, $15
	lw	$23, 12($sp)
.trax_main.250:
	lw	$23, 12($sp)
	FPMIN	$13, $f10, $23
	lw	$f4, 0($sp)
	lw	$f18, 20($sp)
	mul	$12, $f4, $f18
	FPMAX	$11, $13, $zero
	lw	$f3, 16($sp)
	.loc	4 58 22
	addu	$8, $f3, $12
	FPMIN	$12, $f17, $23
	.loc	4 59 20
	STORE	$8, $11, 0
	FPMAX	$13, $12, $zero
	FPMIN	$12, $f16, $23
	.loc	4 60 20
	STORE	$8, $13, 1
	FPMAX	$13, $12, $zero
	.loc	4 61 20
	STORE	$8, $13, 2
	.loc	1 15 69
	ATOMIC_INC	$f4, $zero
	lw	$f27, 8($sp)
	.loc	1 15 47
	slt	$13, $f4, $f27
	beqz	$13, .trax_main.253
	sw	$f4, 0($sp)
.trax_main.251:
	lw	$f2, 188($sp)
	lw	$f4, 0($sp)
	sw	$f27, 8($sp)
	sw	$f3, 16($sp)
	sw	$f7, 24($sp)
	sw	$f8, 28($sp)
	sw	$7, 32($sp)
	sw	$f15, 36($sp)
	sw	$17, 52($sp)
	sw	$9, 60($sp)
	j	.trax_main.3
	sw	$f5, 92($sp)
.trax_main.253:
	jr	$ra
	addiu	$sp, $sp, 960
.TRaX_INIT:
