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
	ATOMIC_INC	$f8, $zero
	sw	$f8, 0($sp)
	.loc	2 91 50
	LOAD	$f5, $zero, 10
	.loc	3 32 67
	LOAD	$f2, $zero, 11
	.loc	2 92 49
	LOAD	$f1, $zero, 12
	.loc	2 84 48
	LOAD	$f13, $zero, 1
	.loc	4 53 63
	LOAD	$f6, $f5, 0
	.loc	4 53 79
	LOAD	$9, $f5, 1
	.loc	4 53 95
	LOAD	$10, $f5, 2
	.loc	2 85 48
	LOAD	$f14, $zero, 4
	.loc	5 31 26
	sub_s	$f11, $f6, $f6
	sw	$f6, 112($sp)
	.loc	5 31 48
	sub_s	$f15, $9, $9
	.loc	4 53 63
	LOAD	$6, $f5, 12
	sw	$6, 176($sp)
	LOAD	$f0, $f5, 15
	sw	$f0, 180($sp)
	.loc	2 86 53
	LOAD	$f4, $zero, 2
	sw	$f4, 184($sp)
	.loc	4 53 63
	LOAD	$6, $f5, 18
	sw	$6, 164($sp)
	.loc	2 87 53
	LOAD	$5, $zero, 5
	sw	$5, 168($sp)
	.loc	4 53 79
	LOAD	$24, $f5, 13
	sw	$24, 156($sp)
	LOAD	$27, $f5, 16
	sw	$27, 160($sp)
	LOAD	$27, $f5, 19
	sw	$27, 152($sp)
	.loc	4 53 95
	LOAD	$13, $f5, 14
	sw	$13, 144($sp)
	LOAD	$14, $f5, 17
	sw	$14, 148($sp)
	LOAD	$24, $f5, 20
	sw	$24, 140($sp)
	.loc	5 31 48
	add_s	$11, $f11, $f15
	.loc	5 31 70
	sub_s	$12, $10, $10
	.loc	2 89 47
	LOAD	$15, $zero, 8
	.loc	4 53 63
	LOAD	$2, $f2, 0
	sw	$2, 116($sp)
	.loc	4 53 79
	LOAD	$3, $f2, 1
	sw	$3, 120($sp)
	.loc	4 53 95
	LOAD	$f25, $f2, 2
	sw	$f25, 124($sp)
	.loc	4 53 63
	LOAD	$f4, $f1, 0
	sw	$f4, 84($sp)
	.loc	4 53 79
	LOAD	$f7, $f1, 1
	sw	$f7, 80($sp)
	.loc	4 53 95
	LOAD	$f3, $f1, 2
	sw	$f3, 76($sp)
	.loc	2 90 53
	LOAD	$8, $zero, 9
	sw	$8, 36($sp)
	.loc	2 88 55
	LOAD	$24, $zero, 7
	sw	$24, 20($sp)
	.loc	6 10 25
	LOADIMM	$f2, 2139095040
	LOADIMM	$1, 1
	sw	$1, 48($sp)
	.loc	1 15 47
	mul	$18, $f13, $f14
	sw	$18, 12($sp)
	sw	$f13, 188($sp)
	.loc	5 31 70
	add_s	$f10, $11, $12
	sw	$f10, 136($sp)
	.loc	5 44 36
	c_ole_s	$zero, $f2
	LOADIMM	$23, 1065353216
	sw	$23, 16($sp)
	LOADIMM	$20, 3
	sw	$20, 24($sp)
	LOADIMM	$f11, 1045220557
	sw	$f11, 28($sp)
	LOADIMM	$f12, 1061997773
	sw	$f12, 32($sp)
	LOADIMM	$7, 25
	sw	$7, 40($sp)
	LOADIMM	$f9, 0
	sw	$f9, 44($sp)
	LOADIMM	$f15, 1065353219
	.loc	7 227 108
	LOADIMM	$f16, 2147483647
	LOADIMM	$16, 1077936128
	sw	$16, 52($sp)
	LOADIMM	$f19, 876609538
	LOADIMM	$8, 1073741824
	sw	$8, 56($sp)
	LOADIMM	$f23, 882900995
	LOADIMM	$22, 872415233
	sw	$22, 60($sp)
	LOADIMM	$17, 1166018560
	LOADIMM	$19, 4
	sw	$19, 64($sp)
	LOADIMM	$f22, 5
	sw	$f22, 68($sp)
	.loc	7 97 20
	LOADIMM	$f17, 2
	sw	$f17, 72($sp)
	.loc	1 15 47
	slt	$24, $f8, $18
	LOADIMM	$f14, 528482304
	sw	$f14, 88($sp)
	LOADIMM	$21, 864026625
	sw	$21, 92($sp)
	LOADIMM	$fp, 1602224128
	sw	$fp, 96($sp)
	.loc	3 47 13
	LOADIMM	$f20, 226492416
	sw	$f20, 100($sp)
	.loc	3 45 13
	LOADIMM	$f27, 16777216
	sw	$f27, 104($sp)
	LOADIMM	$11, 887095302
	sw	$11, 108($sp)
	LOADIMM	$f21, 1056964608
	lw	$f5, 48($sp)
	sw	$f21, 172($sp)
	move	$25, $f5
	.loc	5 44 36
	movf	$25, $zero, $fcc0
	move	$f9, $f5
	sw	$25, 132($sp)
	.loc	6 27 14
	negu	$f24, $f9
	.loc	1 15 47
	beqz	$24, .trax_main.331
	sw	$f24, 128($sp)
.trax_main.1:
	lw	$f8, 0($sp)
	lw	$f13, 188($sp)
.trax_main.3:
	.loc	1 16 23
	div	$zero, $f8, $f13
	sw	$f13, 188($sp)
	mfhi	$f0
	.loc	6 53 24
	cvt_s_w	$f0, $f0
	.loc	1 16 39
	mflo	$1
	lw	$f22, 172($sp)
	add_s	$f1, $f0, $f22
	.loc	6 54 24
	cvt_s_w	$1, $1
	lw	$f27, 56($sp)
	mul_s	$f1, $f1, $f27
	add_s	$2, $1, $f22
	lw	$f5, 184($sp)
	.loc	6 53 43
	mul_s	$f3, $f1, $f5
	mul_s	$2, $2, $f27
	lw	$23, 16($sp)
	sub_s	$12, $f3, $23
	lw	$5, 168($sp)
	.loc	6 54 43
	mul_s	$3, $2, $5
	lw	$f5, 180($sp)
	.loc	4 25 78
	mul_s	$f4, $f5, $12
	sub_s	$11, $3, $23
	lw	$27, 160($sp)
	.loc	4 25 87
	mul_s	$1, $27, $12
	lw	$6, 176($sp)
	.loc	4 22 82
	add_s	$4, $6, $f4
	lw	$2, 164($sp)
	.loc	4 25 78
	mul_s	$6, $2, $11
	lw	$f5, 156($sp)
	.loc	4 22 93
	add_s	$27, $f5, $1
	lw	$8, 152($sp)
	.loc	4 25 87
	mul_s	$2, $8, $11
	lw	$14, 148($sp)
	.loc	4 25 96
	mul_s	$24, $14, $12
	.loc	4 22 82
	add_s	$12, $4, $6
	.loc	4 22 93
	add_s	$13, $27, $2
	lw	$f8, 144($sp)
	.loc	4 22 104
	add_s	$14, $f8, $24
	lw	$f17, 140($sp)
	.loc	4 25 96
	mul_s	$24, $f17, $11
	.loc	4 27 73
	mul_s	$5, $12, $12
	.loc	4 27 85
	mul_s	$7, $13, $13
	.loc	4 22 104
	add_s	$11, $14, $24
	.loc	4 27 85
	add_s	$25, $5, $7
	.loc	4 27 97
	mul_s	$27, $11, $11
	add_s	$26, $25, $27
	FPINVSQRT	$24, $26
	.loc	4 25 78
	mul_s	$f28, $12, $24
	.loc	4 25 87
	mul_s	$f29, $13, $24
	.loc	7 94 22
	and_m	$f30, $f28, $f16
	.loc	7 94 43
	and_m	$26, $f29, $f16
	.loc	7 95 18
	c_ole_s	$26, $f30
	bc1f	.trax_main.8
	.loc	4 25 96
	mul_s	$4, $11, $24
.trax_main.5:
	.loc	7 94 64
	and_m	$4, $4, $f16
	.loc	7 95 30
	c_ole_s	$4, $f30
	bc1f	.trax_main.8.d
	mul_s	$7, $11, $24
.trax_main.6:
	lw	$25, 44($sp)
	j	.trax_main.9
	lw	$f17, 72($sp)
.trax_main.8:
	mul_s	$7, $11, $24
.trax_main.8.d:
	and_m	$7, $7, $f16
	c_ole_s	$7, $26
	lw	$4, 48($sp)
	lw	$f17, 72($sp)
	move	$25, $f17
	movt	$25, $4, $fcc0
.trax_main.9:
	.loc	7 96 20
	bne	$25, $f17, .trax_main.11.d
	addiu	$12, $25, 1
.trax_main.10:
	lw	$12, 44($sp)
	j	.trax_main.12
	lw	$f17, 72($sp)
.trax_main.11:
	addiu	$12, $25, 1
.trax_main.11.d:
	lw	$f17, 72($sp)
.trax_main.12:
	lw	$f17, 72($sp)
	.loc	7 97 20
	bne	$12, $f17, .trax_main.14
	nop
.trax_main.13:
	j	.trax_main.15
	lw	$3, 44($sp)
.trax_main.14:
	addiu	$3, $12, 1
.trax_main.15:
	.loc	7 89 64
	beqz	$25, .trax_main.20
	move	$7, $f28
.trax_main.17:
	lw	$f9, 48($sp)
	.loc	7 89 80
	beq	$25, $f9, .trax_main.20
	move	$7, $f29
.trax_main.19:
	mul_s	$7, $11, $24
.trax_main.20:
	c_olt_s	$7, $zero
	move	$1, $12
	movt	$1, $3, $fcc0
	.loc	7 89 64
	beqz	$1, .trax_main.25
	move	$f1, $f28
.trax_main.22:
	lw	$f18, 48($sp)
	.loc	7 89 80
	beq	$1, $f18, .trax_main.25
	move	$f1, $f29
.trax_main.24:
	mul_s	$f1, $11, $24
.trax_main.25:
	c_olt_s	$7, $zero
	movt	$3, $12, $fcc0
	.loc	7 89 64
	beqz	$3, .trax_main.30
	move	$f7, $f28
.trax_main.27:
	lw	$8, 48($sp)
	.loc	7 89 80
	beq	$3, $8, .trax_main.30
	move	$f7, $f29
.trax_main.29:
	mul_s	$f7, $11, $24
.trax_main.30:
	.loc	7 89 64
	bnez	$1, .trax_main.32.d
	xori	$8, $1, 1
.trax_main.31:
	j	.trax_main.33
	lw	$12, 112($sp)
.trax_main.32:
	xori	$8, $1, 1
.trax_main.32.d:
	move	$12, $10
	movz	$12, $9, $8
.trax_main.33:
	bnez	$3, .trax_main.35.d
	xori	$8, $3, 1
.trax_main.34:
	j	.trax_main.36
	lw	$13, 112($sp)
.trax_main.35:
	xori	$8, $3, 1
.trax_main.35.d:
	move	$13, $10
	movz	$13, $9, $8
.trax_main.36:
	bnez	$25, .trax_main.38.d
	xori	$8, $25, 1
.trax_main.37:
	j	.trax_main.39
	lw	$14, 112($sp)
.trax_main.38:
	xori	$8, $25, 1
.trax_main.38.d:
	move	$14, $10
	movz	$14, $9, $8
.trax_main.39:
	.loc	5 31 92
	sub_s	$27, $f28, $f28
	.loc	5 31 114
	sub_s	$8, $f29, $f29
	lw	$f10, 136($sp)
	.loc	5 31 92
	add_s	$27, $f10, $27
	mul_s	$2, $11, $24
	.loc	5 31 114
	add_s	$8, $27, $8
	.loc	5 31 136
	sub_s	$11, $2, $2
	add_s	$8, $8, $11
	.loc	5 32 17
	c_eq_s	$8, $zero
	bc1t	.trax_main.41.d
	.loc	5 32 48
	add_s	$8, $f30, $26
.trax_main.40:
	lw	$8, 44($sp)
	lw	$24, 132($sp)
	.loc	5 32 17
	j	.trax_main.42
	lw	$f9, 44($sp)
.trax_main.41:
	.loc	5 32 48
	add_s	$8, $f30, $26
.trax_main.41.d:
	and_m	$11, $2, $f16
	.loc	5 32 65
	add_s	$8, $8, $11
	c_olt_s	$zero, $8
	lw	$5, 48($sp)
	move	$8, $5
	movf	$8, $zero, $fcc0
	lw	$24, 132($sp)
	lw	$f9, 44($sp)
.trax_main.42:
	move	$11, $24
	movz	$11, $f9, $8
	sw	$f9, 44($sp)
	.loc	8 32 34
	bnez	$11, .trax_main.44
	sw	$24, 132($sp)
.trax_main.43:
	move	$f12, $f2
	j	.trax_main.108
	lw	$f26, 128($sp)
.trax_main.44:
	FPINV	$24, $2
	FPINV	$27, $f29
	FPINV	$f18, $f28
	c_olt_s	$24, $zero
	lw	$f9, 44($sp)
	lw	$20, 24($sp)
	move	$4, $f9
	movt	$4, $20, $fcc0
	c_olt_s	$27, $zero
	move	$5, $f9
	movt	$5, $20, $fcc0
	c_olt_s	$f18, $zero
	move	$6, $f9
	movt	$6, $20, $fcc0
	subu	$f0, $20, $6
	lw	$19, 64($sp)
	subu	$f5, $19, $5
	.loc	5 71 75
	addu	$11, $15, $f0
	lw	$f22, 68($sp)
	subu	$f11, $f22, $4
	.loc	5 72 79
	addu	$8, $15, $f5
	.loc	5 71 75
	LOAD	$11, $11, 0
	.loc	5 71 29
	addu	$f4, $15, $6
	.loc	5 73 79
	addu	$f6, $15, $f11
	.loc	5 72 79
	LOAD	$8, $8, 0
	addu	$f3, $15, $5
	.loc	5 71 29
	LOAD	$f8, $f4, 0
	.loc	5 73 79
	LOAD	$f9, $f6, 0
	addu	$f6, $15, $4
	.loc	5 72 34
	LOAD	$f4, $f3, 1
	.loc	5 73 34
	LOAD	$f3, $f6, 2
	lw	$f10, 112($sp)
	.loc	5 71 81
	sub_s	$f6, $11, $f10
	.loc	5 72 85
	sub_s	$11, $8, $9
	.loc	5 71 35
	sub_s	$f10, $f8, $f10
	.loc	5 73 85
	sub_s	$f9, $f9, $10
	.loc	5 71 92
	mul_s	$8, $f6, $f18
	.loc	5 72 39
	sub_s	$f8, $f4, $9
	.loc	5 72 96
	mul_s	$11, $11, $27
	.loc	5 73 39
	sub_s	$f4, $f3, $10
	.loc	5 71 46
	mul_s	$f3, $f10, $f18
	.loc	5 73 96
	mul_s	$f9, $f9, $24
	mul_s	$f10, $8, $f15
	.loc	5 72 50
	mul_s	$f8, $f8, $27
	mul_s	$11, $11, $f15
	.loc	5 73 50
	mul_s	$f4, $f4, $24
	FPMAX	$f6, $f3, $zero
	mul_s	$f3, $f9, $f15
	FPMIN	$f9, $f10, $f2
	.loc	5 75 36
	FPMAX	$f6, $f8, $f6
	.loc	5 76 36
	FPMIN	$f8, $11, $f9
	.loc	5 75 36
	FPMAX	$f4, $f4, $f6
	.loc	5 76 36
	FPMIN	$f3, $f3, $f8
	.loc	5 87 12
	c_ole_s	$f4, $f3
	bc1t	.trax_main.46.d
	.loc	6 10 25
	c_ole_s	$f2, $f4
.trax_main.45:
	move	$f12, $f2
	.loc	5 87 12
	j	.trax_main.108
	lw	$f26, 128($sp)
.trax_main.46:
	.loc	6 10 25
	c_ole_s	$f2, $f4
.trax_main.46.d:
	bc1f	.trax_main.48
	move	$f12, $f2
.trax_main.47:
	j	.trax_main.108
	lw	$f26, 128($sp)
.trax_main.48:
	.loc	9 48 16
	div_s	$f1, $f1, $7
	div_s	$f3, $f7, $7
	FPINV	$f4, $7
	.loc	8 44 57
	addiu	$f7, $sp, 192
	.loc	8 45 47
	addiu	$f10, $sp, 448
	lw	$11, 44($sp)
	move	$f12, $f2
	lw	$f24, 44($sp)
	lw	$at, 128($sp)
	sw	$at, 4($sp)
.trax_main.49:
	sll	$7, $11, 3
	.loc	8 35 30
	addu	$7, $15, $7
	.loc	8 36 27
	LOAD	$f13, $7, 6
	.loc	8 38 21
	bgez	$f13, .trax_main.57
	LOAD	$f25, $7, 7
.trax_main.50:
	sll	$f13, $f25, 3
	.loc	8 39 52
	addu	$f13, $15, $f13
	.loc	5 71 75
	addu	$f17, $f13, $f0
	.loc	5 72 79
	addu	$f14, $f13, $f5
	.loc	5 71 75
	LOAD	$f9, $f17, 0
	.loc	5 71 29
	addu	$11, $f13, $6
	.loc	5 73 79
	addu	$f22, $f13, $f11
	.loc	5 72 79
	LOAD	$f8, $f14, 0
	addu	$20, $f13, $5
	.loc	5 71 29
	LOAD	$7, $11, 0
	.loc	5 73 79
	LOAD	$18, $f22, 0
	LOAD	$f17, $f17, 8
	addu	$19, $f13, $4
	.loc	5 72 34
	LOAD	$16, $20, 1
	LOAD	$f14, $f14, 8
	.loc	5 73 34
	LOAD	$f13, $19, 2
	lw	$f6, 112($sp)
	.loc	5 71 81
	sub_s	$22, $f9, $f6
	LOAD	$f9, $11, 8
	LOAD	$11, $f22, 8
	.loc	5 72 85
	sub_s	$21, $f8, $9
	LOAD	$f8, $20, 9
	.loc	5 71 35
	sub_s	$8, $7, $f6
	.loc	5 73 85
	sub_s	$20, $18, $10
	.loc	5 71 92
	mul_s	$22, $22, $f18
	LOAD	$7, $19, 10
	sub_s	$18, $f17, $f6
	.loc	5 72 39
	sub_s	$f27, $16, $9
	.loc	5 72 96
	mul_s	$21, $21, $27
	sub_s	$16, $f14, $9
	.loc	5 73 39
	sub_s	$f31, $f13, $10
	.loc	5 71 46
	mul_s	$f22, $8, $f18
	.loc	5 73 96
	mul_s	$20, $20, $24
	mul_s	$19, $22, $f15
	sub_s	$f14, $f9, $f6
	sub_s	$f17, $11, $10
	mul_s	$18, $18, $f18
	.loc	5 72 50
	mul_s	$11, $f27, $27
	mul_s	$f9, $21, $f15
	sub_s	$f13, $f8, $9
	mul_s	$16, $16, $27
	.loc	5 73 50
	mul_s	$f8, $f31, $24
	FPMAX	$8, $f22, $zero
	mul_s	$20, $20, $f15
	.loc	5 76 36
	FPMIN	$21, $19, $f12
	sub_s	$19, $7, $10
	mul_s	$f14, $f14, $f18
	mul_s	$f17, $f17, $24
	mul_s	$18, $18, $f15
	.loc	5 75 36
	FPMAX	$11, $11, $8
	.loc	5 76 36
	FPMIN	$f6, $f9, $21
	mul_s	$8, $f13, $27
	mul_s	$f9, $16, $f15
	.loc	5 75 36
	FPMAX	$7, $f8, $11
	.loc	5 76 36
	FPMIN	$f8, $20, $f6
	mul_s	$11, $19, $24
	FPMAX	$f6, $f14, $zero
	mul_s	$f13, $f17, $f15
	FPMIN	$f14, $18, $f12
	c_ole_s	$7, $f8
	FPMAX	$8, $8, $f6
	FPMIN	$f6, $f9, $f14
	movf	$7, $f2, $fcc0
	FPMAX	$f8, $11, $8
	FPMIN	$f6, $f13, $f6
	c_ole_s	$f8, $f6
	movf	$f8, $f2, $fcc0
	.loc	6 10 25
	c_olt_s	$7, $f2
	bc1f	.trax_main.54
	addiu	$11, $f25, 1
.trax_main.51:
	c_olt_s	$f8, $f2
	bc1t	.trax_main.53.d
	c_ole_s	$7, $f8
.trax_main.52:
	j	.trax_main.49
	move	$11, $f25
.trax_main.53:
	c_ole_s	$7, $f8
.trax_main.53.d:
	sll	$f9, $f24, 2
	move	$f13, $f25
	movt	$f13, $11, $fcc0
	.loc	8 44 28
	addu	$f14, $f7, $f9
	sw	$f13, 0($f14)
	movt	$7, $f8, $fcc0
	.loc	8 45 25
	addu	$f13, $f10, $f9
	sw	$7, 0($f13)
	movt	$11, $f25, $fcc0
	.loc	8 47 24
	j	.trax_main.49
	addiu	$f24, $f24, 1
.trax_main.54:
	.loc	6 10 25
	c_olt_s	$f8, $f2
	bc1t	.trax_main.49
	nop
	j	.trax_main.103
	nop
.trax_main.57:
	.loc	7 262 25
	blez	$f13, .trax_main.103
	nop
.trax_main.58:
	lw	$7, 44($sp)
.trax_main.60:
	.loc	7 184 50
	addu	$f8, $f25, $25
	.loc	7 187 63
	LOAD	$8, $f8, 6
	.loc	7 186 63
	LOAD	$f9, $f8, 3
	.loc	7 184 18
	addu	$19, $f25, $1
	.loc	7 184 34
	addu	$f22, $f25, $3
	.loc	7 187 23
	LOAD	$23, $19, 6
	.loc	7 186 43
	LOAD	$f17, $f22, 3
	.loc	7 187 43
	LOAD	$f14, $f22, 6
	.loc	7 186 23
	LOAD	$11, $19, 3
	.loc	7 197 58
	sub_s	$f31, $8, $14
	.loc	7 196 58
	sub_s	$18, $f9, $14
	.loc	7 197 22
	sub_s	$8, $23, $12
	.loc	7 200 29
	mul_s	$f9, $f1, $f31
	.loc	7 196 40
	sub_s	$f17, $f17, $13
	.loc	7 199 51
	mul_s	$f20, $f3, $18
	.loc	7 197 40
	sub_s	$f14, $f14, $13
	.loc	7 200 51
	mul_s	$fp, $f3, $f31
	.loc	7 196 22
	sub_s	$11, $11, $12
	.loc	7 199 29
	mul_s	$f6, $f1, $18
	.loc	7 200 29
	sub_s	$20, $8, $f9
	.loc	7 199 51
	sub_s	$f9, $f17, $f20
	.loc	7 200 51
	sub_s	$23, $f14, $fp
	.loc	7 199 29
	sub_s	$f14, $11, $f6
	.loc	7 143 19
	mul_s	$fp, $20, $f9
	.loc	7 143 27
	mul_s	$f17, $23, $f14
	sub_s	$11, $fp, $f17
	.loc	7 144 23
	c_eq_s	$11, $zero
	bc1f	.trax_main.63
	mul_s	$8, $17, $20
.trax_main.62:
	mul_s	$f27, $17, $f9
	mul_s	$16, $17, $23
	mul_s	$21, $17, $f14
	.loc	7 134 27
	sub_s	$11, $8, $20
	.loc	7 134 47
	sub_s	$f6, $f27, $f9
	.loc	7 134 27
	sub_s	$22, $16, $23
	.loc	7 134 47
	sub_s	$f20, $21, $f14
	.loc	7 134 27
	sub_s	$11, $8, $11
	.loc	7 134 47
	sub_s	$f27, $f27, $f6
	.loc	7 134 27
	sub_s	$16, $16, $22
	.loc	7 134 47
	sub_s	$f21, $21, $f20
	.loc	7 135 20
	sub_s	$21, $20, $11
	.loc	7 136 34
	mul_s	$8, $11, $f27
	.loc	7 135 20
	sub_s	$22, $23, $16
	.loc	7 136 34
	mul_s	$f26, $16, $f21
	.loc	7 135 33
	sub_s	$f20, $f9, $f27
	.loc	7 136 34
	sub_s	$8, $fp, $8
	.loc	7 136 45
	mul_s	$f6, $21, $f27
	.loc	7 135 33
	sub_s	$fp, $f14, $f21
	.loc	7 136 34
	sub_s	$f17, $f17, $f26
	.loc	7 136 45
	mul_s	$f26, $22, $f21
	sub_s	$8, $8, $f6
	.loc	7 136 56
	mul_s	$f6, $11, $f20
	.loc	7 136 45
	sub_s	$11, $f17, $f26
	.loc	7 136 56
	mul_s	$f26, $16, $fp
	.loc	7 136 17
	mul_s	$f17, $21, $f20
	.loc	7 136 56
	sub_s	$f6, $8, $f6
	.loc	7 136 17
	mul_s	$8, $22, $fp
	.loc	7 136 56
	sub_s	$11, $11, $f26
	sub_s	$f6, $f17, $f6
	sub_s	$8, $8, $11
	.loc	7 145 60
	sub_s	$11, $f6, $8
.trax_main.63:
	.loc	7 185 63
	LOAD	$f8, $f8, 0
	.loc	7 185 23
	LOAD	$8, $19, 0
	.loc	7 185 43
	LOAD	$f6, $f22, 0
	.loc	7 195 58
	sub_s	$f8, $f8, $14
	.loc	7 195 22
	sub_s	$8, $8, $12
	.loc	7 198 29
	mul_s	$f17, $f1, $f8
	.loc	7 195 40
	sub_s	$f6, $f6, $13
	.loc	7 198 51
	mul_s	$f22, $f3, $f8
	.loc	7 198 29
	sub_s	$f21, $8, $f17
	.loc	7 198 51
	sub_s	$fp, $f6, $f22
	.loc	7 143 19
	mul_s	$f20, $f21, $23
	.loc	7 143 27
	mul_s	$f17, $fp, $20
	sub_s	$19, $f20, $f17
	.loc	7 144 23
	c_eq_s	$19, $zero
	bc1f	.trax_main.66
	mul_s	$8, $17, $f21
.trax_main.65:
	mul_s	$f27, $17, $23
	mul_s	$16, $17, $fp
	mul_s	$19, $17, $20
	.loc	7 134 27
	sub_s	$f6, $8, $f21
	sub_s	$21, $f27, $23
	sub_s	$22, $16, $fp
	sub_s	$f26, $19, $20
	sub_s	$f22, $8, $f6
	sub_s	$8, $f27, $21
	sub_s	$16, $16, $22
	sub_s	$f27, $19, $f26
	.loc	7 135 20
	sub_s	$19, $f21, $f22
	.loc	7 136 34
	mul_s	$f6, $f22, $8
	.loc	7 135 20
	sub_s	$21, $fp, $16
	.loc	7 136 34
	mul_s	$f26, $16, $f27
	sub_s	$22, $23, $8
	sub_s	$23, $f20, $f6
	.loc	7 136 45
	mul_s	$f6, $19, $8
	sub_s	$8, $20, $f27
	.loc	7 136 34
	sub_s	$f20, $f17, $f26
	.loc	7 136 45
	mul_s	$f26, $21, $f27
	sub_s	$f17, $23, $f6
	.loc	7 136 56
	mul_s	$f6, $f22, $22
	.loc	7 136 45
	sub_s	$f20, $f20, $f26
	.loc	7 136 56
	mul_s	$f22, $16, $8
	.loc	7 136 17
	mul_s	$16, $19, $22
	.loc	7 136 56
	sub_s	$f6, $f17, $f6
	.loc	7 136 17
	mul_s	$8, $21, $8
	.loc	7 136 56
	sub_s	$f17, $f20, $f22
	sub_s	$f6, $16, $f6
	sub_s	$8, $8, $f17
	.loc	7 145 60
	sub_s	$19, $f6, $8
.trax_main.66:
	.loc	7 143 19
	mul_s	$23, $f14, $fp
	.loc	7 143 27
	mul_s	$f17, $f9, $f21
	sub_s	$20, $23, $f17
	.loc	7 144 23
	c_eq_s	$20, $zero
	bc1f	.trax_main.69.d
	.loc	7 204 14
	c_olt_s	$11, $zero
.trax_main.68:
	mul_s	$8, $17, $f14
	mul_s	$f27, $17, $fp
	mul_s	$16, $17, $f9
	mul_s	$20, $17, $f21
	sub_s	$f6, $8, $f14
	sub_s	$21, $f27, $fp
	sub_s	$22, $16, $f9
	sub_s	$f20, $20, $f21
	sub_s	$f22, $8, $f6
	sub_s	$8, $f27, $21
	sub_s	$16, $16, $22
	sub_s	$21, $20, $f20
	sub_s	$f14, $f14, $f22
	.loc	7 136 34
	mul_s	$f6, $f22, $8
	sub_s	$f9, $f9, $16
	mul_s	$f20, $16, $21
	sub_s	$20, $fp, $8
	sub_s	$22, $23, $f6
	.loc	7 136 45
	mul_s	$f6, $f14, $8
	sub_s	$8, $f21, $21
	.loc	7 136 34
	sub_s	$23, $f17, $f20
	.loc	7 136 45
	mul_s	$f20, $f9, $21
	sub_s	$f17, $22, $f6
	.loc	7 136 56
	mul_s	$f6, $f22, $20
	.loc	7 136 45
	sub_s	$23, $23, $f20
	.loc	7 136 56
	mul_s	$f20, $16, $8
	.loc	7 136 17
	mul_s	$f14, $f14, $20
	.loc	7 136 56
	sub_s	$f6, $f17, $f6
	.loc	7 136 17
	mul_s	$8, $f9, $8
	.loc	7 136 56
	sub_s	$f9, $23, $f20
	sub_s	$f6, $f14, $f6
	sub_s	$8, $8, $f9
	.loc	7 145 60
	sub_s	$20, $f6, $8
.trax_main.69:
	.loc	7 204 14
	c_olt_s	$11, $zero
.trax_main.69.d:
	bc1t	.trax_main.76.d
	.loc	7 204 52
	c_olt_s	$zero, $11
.trax_main.71:
	.loc	7 204 26
	c_olt_s	$19, $zero
	bc1t	.trax_main.76.d
	.loc	7 204 52
	c_olt_s	$zero, $11
.trax_main.73:
	.loc	7 204 38
	c_olt_s	$20, $zero
	bc1f	.trax_main.83.d
	.loc	7 206 21
	add_s	$f6, $11, $19
.trax_main.76:
	.loc	7 204 52
	c_olt_s	$zero, $11
.trax_main.76.d:
	bc1f	.trax_main.78
	move	$8, $f2
.trax_main.77:
	lw	$11, 44($sp)
	lw	$f6, 44($sp)
	j	.trax_main.96
	lw	$f8, 44($sp)
.trax_main.78:
	.loc	7 204 64
	c_olt_s	$zero, $19
	bc1f	.trax_main.80
	move	$8, $f2
.trax_main.79:
	lw	$11, 44($sp)
	lw	$f6, 44($sp)
	j	.trax_main.96
	lw	$f8, 44($sp)
.trax_main.80:
	.loc	7 204 76
	c_olt_s	$zero, $20
	bc1f	.trax_main.83
	move	$8, $f2
.trax_main.81:
	lw	$11, 44($sp)
	lw	$f6, 44($sp)
	j	.trax_main.96
	lw	$f8, 44($sp)
.trax_main.83:
	.loc	7 206 21
	add_s	$f6, $11, $19
.trax_main.83.d:
	.loc	7 206 25
	add_s	$f9, $f6, $20
	.loc	7 207 17
	and_m	$f6, $f9, $f16
	.loc	7 207 24
	c_olt_s	$zero, $f6
	bc1t	.trax_main.85.d
	mul_s	$f6, $f4, $f8
.trax_main.84:
	move	$8, $f2
	lw	$11, 44($sp)
	lw	$f6, 44($sp)
	j	.trax_main.96
	lw	$f8, 44($sp)
.trax_main.85:
	mul_s	$f6, $f4, $f8
.trax_main.85.d:
	mul_s	$f14, $f4, $18
	mul_s	$f6, $11, $f6
	mul_s	$f14, $19, $f14
	mul_s	$f17, $f4, $f31
	add_s	$f6, $f6, $f14
	mul_s	$f14, $20, $f17
	.loc	7 211 22
	c_olt_s	$f9, $zero
	bc1f	.trax_main.88
	add_s	$f14, $f6, $f14
.trax_main.86:
	.loc	7 211 30
	neg_s	$f14, $f14
.trax_main.88:
	.loc	7 212 22
	c_olt_s	$f9, $zero
	bc1f	.trax_main.91
	move	$f17, $f9
.trax_main.90:
	.loc	7 212 30
	neg_s	$f17, $f9
.trax_main.91:
	mul_s	$f6, $zero, $f17
	.loc	7 213 23
	c_olt_s	$f6, $f14
	bc1t	.trax_main.93.d
	.loc	7 213 42
	mul_s	$f6, $f12, $f17
.trax_main.92:
	move	$8, $f2
	lw	$11, 44($sp)
	lw	$f6, 44($sp)
	.loc	7 213 23
	j	.trax_main.96
	lw	$f8, 44($sp)
.trax_main.93:
	.loc	7 213 42
	mul_s	$f6, $f12, $f17
.trax_main.93.d:
	c_ole_s	$f14, $f6
	bc1t	.trax_main.95.d
	FPINV	$f9, $f9
.trax_main.94:
	move	$8, $f2
	lw	$11, 44($sp)
	lw	$f6, 44($sp)
	j	.trax_main.96
	lw	$f8, 44($sp)
.trax_main.95:
	FPINV	$f9, $f9
.trax_main.95.d:
	mul_s	$f6, $f4, $f8
	mul_s	$f8, $f4, $18
	mul_s	$f6, $11, $f6
	mul_s	$f8, $19, $f8
	mul_s	$f14, $f4, $f31
	add_s	$f6, $f6, $f8
	mul_s	$f8, $20, $f14
	add_s	$f6, $f6, $f8
	.loc	7 216 26
	mul_s	$8, $f6, $f9
	.loc	7 232 16
	mul_s	$11, $11, $f9
	.loc	7 233 16
	mul_s	$f6, $19, $f9
	.loc	7 234 16
	mul_s	$f8, $20, $f9
.trax_main.96:
	.loc	7 265 17
	c_olt_s	$8, $f12
	bc1f	.trax_main.99
	nop
.trax_main.98:
	move	$f12, $8
	sw	$f25, 4($sp)
.trax_main.99:
	addiu	$7, $7, 1
	.loc	7 262 25
	bne	$7, $f13, .trax_main.60
	addiu	$f25, $f25, 11
.trax_main.103:
	.loc	8 63 23
	bnez	$f24, .trax_main.105.d
	sll	$7, $f24, 2
.trax_main.104:
	j	.trax_main.108
	lw	$f26, 4($sp)
.trax_main.105:
	sll	$7, $f24, 2
.trax_main.105.d:
	addu	$f6, $f10, $7
	.loc	8 66 25
	lw	$f6, -4($f6)
	.loc	8 66 31
	c_olt_s	$f6, $f12
	bc1f	.trax_main.103
	addiu	$f24, $f24, -1
.trax_main.106:
	addu	$f6, $f7, $7
	.loc	8 69 27
	j	.trax_main.49
	lw	$11, -4($f6)
.trax_main.108:
	.loc	1 20 22
	bgez	$f26, .trax_main.110
	nop
.trax_main.109:
	lw	$8, 124($sp)
	lw	$11, 52($sp)
	lw	$12, 36($sp)
	lw	$13, 120($sp)
	lw	$25, 116($sp)
	lw	$7, 40($sp)
	lw	$f3, 60($sp)
	lw	$f11, 28($sp)
	lw	$f12, 32($sp)
	lw	$f17, 56($sp)
	lw	$21, 92($sp)
	j	.trax_main.328
	lw	$23, 16($sp)
.trax_main.110:
	.loc	4 53 79
	LOAD	$f11, $f26, 4
	LOAD	$f12, $f26, 1
	.loc	4 53 95
	LOAD	$5, $f26, 8
	LOAD	$f0, $f26, 2
	LOAD	$f1, $f26, 5
	.loc	4 53 79
	LOAD	$f10, $f26, 7
	.loc	4 53 63
	LOAD	$12, $f26, 6
	LOAD	$13, $f26, 0
	LOAD	$14, $f26, 3
	.loc	4 23 93
	sub_s	$6, $f11, $f12
	.loc	4 23 104
	sub_s	$f8, $5, $f0
	sub_s	$f13, $f1, $f0
	.loc	4 23 93
	sub_s	$f5, $f10, $f12
	.loc	4 23 82
	sub_s	$f7, $12, $13
	sub_s	$f9, $14, $13
	.loc	4 31 21
	mul_s	$f14, $6, $f8
	.loc	4 31 33
	mul_s	$f17, $f13, $f5
	.loc	4 31 44
	mul_s	$f13, $f13, $f7
	.loc	4 31 56
	mul_s	$f18, $f9, $f8
	.loc	4 31 33
	sub_s	$f3, $f14, $f17
	.loc	4 31 56
	sub_s	$f4, $f13, $f18
	.loc	4 31 67
	mul_s	$f8, $f9, $f5
	.loc	4 31 79
	mul_s	$f9, $6, $f7
	.loc	4 27 73
	mul_s	$f17, $f3, $f3
	.loc	4 27 85
	mul_s	$f18, $f4, $f4
	.loc	4 31 79
	sub_s	$f5, $f8, $f9
	.loc	4 27 85
	add_s	$f13, $f17, $f18
	.loc	4 27 97
	mul_s	$f14, $f5, $f5
	add_s	$f13, $f13, $f14
	FPINVSQRT	$f7, $f13
	.loc	4 25 78
	mul_s	$4, $f3, $f7
	.loc	4 25 87
	mul_s	$3, $f4, $f7
	.loc	4 27 73
	mul_s	$f13, $4, $f28
	.loc	4 27 85
	mul_s	$f14, $3, $f29
	.loc	4 25 96
	mul_s	$25, $f5, $f7
	.loc	4 27 85
	add_s	$f13, $f13, $f14
	.loc	4 27 97
	mul_s	$f14, $25, $2
	add_s	$f13, $f13, $f14
	.loc	3 35 98
	c_olt_s	$zero, $f13
	bc1f	.trax_main.113.d
	.loc	7 95 18
	c_ole_s	$26, $f30
.trax_main.112:
	.loc	4 26 62
	neg_s	$4, $4
	.loc	4 26 68
	neg_s	$3, $3
	.loc	4 26 74
	neg_s	$25, $25
.trax_main.113:
	.loc	7 95 18
	c_ole_s	$26, $f30
.trax_main.113.d:
	bc1f	.trax_main.118
	and_m	$f13, $2, $f16
.trax_main.115:
	.loc	7 95 30
	c_ole_s	$f13, $f30
	bc1f	.trax_main.118.d
	and_m	$f17, $2, $f16
.trax_main.116:
	lw	$7, 44($sp)
	j	.trax_main.119
	lw	$f17, 72($sp)
.trax_main.118:
	and_m	$f17, $2, $f16
.trax_main.118.d:
	c_ole_s	$f17, $26
	lw	$24, 48($sp)
	lw	$f17, 72($sp)
	move	$7, $f17
	movt	$7, $24, $fcc0
.trax_main.119:
	lw	$f17, 72($sp)
	.loc	7 96 20
	bne	$7, $f17, .trax_main.121.d
	addiu	$f4, $7, 1
.trax_main.120:
	lw	$f4, 44($sp)
	j	.trax_main.122
	lw	$f17, 72($sp)
.trax_main.121:
	addiu	$f4, $7, 1
.trax_main.121.d:
	lw	$f17, 72($sp)
.trax_main.122:
	lw	$f17, 72($sp)
	.loc	7 97 20
	bne	$f4, $f17, .trax_main.124
	nop
.trax_main.123:
	j	.trax_main.125
	lw	$f3, 44($sp)
.trax_main.124:
	addiu	$f3, $f4, 1
.trax_main.125:
	.loc	7 89 64
	beqz	$7, .trax_main.128
	move	$f13, $f28
.trax_main.127:
	xori	$8, $7, 1
	move	$f13, $2
	movz	$f13, $f29, $8
.trax_main.128:
	c_olt_s	$f13, $zero
	move	$f14, $f4
	movt	$f14, $f3, $fcc0
	beqz	$f14, .trax_main.131
	move	$f18, $f28
.trax_main.130:
	xori	$8, $f14, 1
	move	$f18, $2
	movz	$f18, $f29, $8
.trax_main.131:
	c_olt_s	$f13, $zero
	movt	$f3, $f4, $fcc0
	bnez	$f3, .trax_main.133.d
	xori	$8, $f3, 1
.trax_main.132:
	j	.trax_main.134
	move	$2, $f28
.trax_main.133:
	xori	$8, $f3, 1
.trax_main.133.d:
	movz	$2, $f29, $8
.trax_main.134:
	bnez	$f14, .trax_main.136.d
	xori	$8, $f14, 1
.trax_main.135:
	j	.trax_main.137
	lw	$1, 112($sp)
.trax_main.136:
	xori	$8, $f14, 1
.trax_main.136.d:
	move	$1, $10
	movz	$1, $9, $8
.trax_main.137:
	bnez	$f3, .trax_main.139.d
	xori	$8, $f3, 1
.trax_main.138:
	j	.trax_main.140
	lw	$6, 112($sp)
.trax_main.139:
	xori	$8, $f3, 1
.trax_main.139.d:
	move	$6, $10
	movz	$6, $9, $8
.trax_main.140:
	bnez	$7, .trax_main.142.d
	xori	$8, $7, 1
.trax_main.141:
	j	.trax_main.143
	lw	$26, 112($sp)
.trax_main.142:
	xori	$8, $7, 1
.trax_main.142.d:
	move	$26, $10
	movz	$26, $9, $8
.trax_main.143:
	.loc	9 48 16
	div_s	$f5, $f18, $f13
	div_s	$f4, $2, $f13
	.loc	7 184 50
	addu	$f7, $f26, $7
	.loc	7 187 63
	LOAD	$11, $f7, 6
	.loc	7 186 63
	LOAD	$24, $f7, 3
	.loc	7 184 18
	addu	$f8, $f26, $f14
	.loc	7 184 34
	addu	$f9, $f26, $f3
	.loc	7 187 23
	LOAD	$27, $f8, 6
	.loc	7 186 43
	LOAD	$2, $f9, 3
	.loc	7 187 43
	LOAD	$7, $f9, 6
	.loc	7 186 23
	LOAD	$8, $f8, 3
	.loc	7 197 58
	sub_s	$f18, $11, $26
	.loc	7 196 58
	sub_s	$24, $24, $26
	.loc	7 197 22
	sub_s	$11, $27, $1
	.loc	7 196 40
	sub_s	$27, $2, $6
	.loc	7 197 40
	sub_s	$7, $7, $6
	.loc	7 200 29
	mul_s	$2, $f5, $f18
	.loc	7 199 51
	mul_s	$f3, $f4, $24
	.loc	7 200 51
	mul_s	$f14, $f4, $f18
	.loc	7 196 22
	sub_s	$8, $8, $1
	.loc	7 199 29
	mul_s	$f6, $f5, $24
	.loc	7 200 29
	sub_s	$2, $11, $2
	.loc	7 199 51
	sub_s	$f3, $27, $f3
	.loc	7 200 51
	sub_s	$7, $7, $f14
	.loc	7 199 29
	sub_s	$27, $8, $f6
	.loc	7 143 19
	mul_s	$f17, $2, $f3
	.loc	7 143 27
	mul_s	$f14, $7, $27
	sub_s	$11, $f17, $f14
	.loc	7 144 23
	c_eq_s	$11, $zero
	bc1f	.trax_main.146
	.loc	7 133 26
	mul_s	$8, $17, $2
.trax_main.145:
	.loc	7 133 44
	mul_s	$16, $17, $f3
	.loc	7 133 26
	mul_s	$f27, $17, $7
	.loc	7 133 44
	mul_s	$f28, $17, $27
	.loc	7 134 27
	sub_s	$f6, $8, $2
	.loc	7 134 47
	sub_s	$18, $16, $f3
	.loc	7 134 27
	sub_s	$19, $f27, $7
	.loc	7 134 47
	sub_s	$f31, $f28, $27
	.loc	7 134 27
	sub_s	$11, $8, $f6
	.loc	7 134 47
	sub_s	$8, $16, $18
	.loc	7 134 27
	sub_s	$f25, $f27, $19
	.loc	7 134 47
	sub_s	$f31, $f28, $f31
	.loc	7 135 20
	sub_s	$16, $2, $11
	.loc	7 136 34
	mul_s	$f6, $11, $8
	.loc	7 135 20
	sub_s	$18, $7, $f25
	.loc	7 136 34
	mul_s	$20, $f25, $f31
	.loc	7 135 33
	sub_s	$19, $f3, $8
	.loc	7 136 34
	sub_s	$f17, $f17, $f6
	.loc	7 136 45
	mul_s	$f6, $16, $8
	.loc	7 135 33
	sub_s	$8, $27, $f31
	.loc	7 136 34
	sub_s	$20, $f14, $20
	.loc	7 136 45
	mul_s	$21, $18, $f31
	sub_s	$f14, $f17, $f6
	.loc	7 136 56
	mul_s	$f6, $11, $19
	.loc	7 136 45
	sub_s	$11, $20, $21
	.loc	7 136 56
	mul_s	$20, $f25, $8
	.loc	7 136 17
	mul_s	$f17, $16, $19
	.loc	7 136 56
	sub_s	$f6, $f14, $f6
	.loc	7 136 17
	mul_s	$f14, $18, $8
	.loc	7 136 56
	sub_s	$8, $11, $20
	sub_s	$f6, $f17, $f6
	sub_s	$f14, $f14, $8
	.loc	7 145 60
	sub_s	$11, $f6, $f14
.trax_main.146:
	.loc	7 185 63
	LOAD	$f7, $f7, 0
	.loc	7 185 23
	LOAD	$f6, $f8, 0
	.loc	7 185 43
	LOAD	$8, $f9, 0
	.loc	7 195 58
	sub_s	$26, $f7, $26
	.loc	7 195 22
	sub_s	$1, $f6, $1
	.loc	7 198 29
	mul_s	$f5, $f5, $26
	.loc	7 195 40
	sub_s	$6, $8, $6
	.loc	7 198 51
	mul_s	$f4, $f4, $26
	.loc	7 198 29
	sub_s	$1, $1, $f5
	.loc	7 198 51
	sub_s	$f4, $6, $f4
	.loc	7 143 19
	mul_s	$f7, $1, $7
	.loc	7 143 27
	mul_s	$f5, $f4, $2
	sub_s	$6, $f7, $f5
	.loc	7 144 23
	c_eq_s	$6, $zero
	bc1f	.trax_main.149
	nop
.trax_main.148:
	.loc	7 133 26
	mul_s	$6, $17, $1
	mul_s	$f8, $17, $7
	mul_s	$f9, $17, $f4
	mul_s	$f14, $17, $2
	.loc	7 134 27
	sub_s	$f6, $6, $1
	sub_s	$f17, $f8, $7
	sub_s	$16, $f9, $f4
	sub_s	$f31, $f14, $2
	sub_s	$6, $6, $f6
	sub_s	$8, $f8, $f17
	sub_s	$f8, $f9, $16
	sub_s	$f17, $f14, $f31
	.loc	7 135 20
	sub_s	$f9, $1, $6
	.loc	7 136 34
	mul_s	$f6, $6, $8
	.loc	7 135 20
	sub_s	$f14, $f4, $f8
	.loc	7 136 34
	mul_s	$16, $f8, $f17
	sub_s	$7, $7, $8
	sub_s	$f7, $f7, $f6
	.loc	7 136 45
	mul_s	$f6, $f9, $8
	sub_s	$8, $2, $f17
	.loc	7 136 34
	sub_s	$2, $f5, $16
	.loc	7 136 45
	mul_s	$f17, $f14, $f17
	sub_s	$f5, $f7, $f6
	.loc	7 136 56
	mul_s	$f6, $6, $7
	.loc	7 136 45
	sub_s	$2, $2, $f17
	.loc	7 136 56
	mul_s	$6, $f8, $8
	.loc	7 136 17
	mul_s	$7, $f9, $7
	.loc	7 136 56
	sub_s	$f5, $f5, $f6
	.loc	7 136 17
	mul_s	$f6, $f14, $8
	.loc	7 136 56
	sub_s	$2, $2, $6
	sub_s	$6, $7, $f5
	sub_s	$2, $f6, $2
	.loc	7 145 60
	sub_s	$6, $6, $2
.trax_main.149:
	.loc	7 143 19
	mul_s	$f5, $27, $f4
	.loc	7 143 27
	mul_s	$7, $f3, $1
	sub_s	$2, $f5, $7
	.loc	7 144 23
	c_eq_s	$2, $zero
	bc1f	.trax_main.152.d
	.loc	7 204 14
	c_olt_s	$11, $zero
.trax_main.151:
	mul_s	$2, $17, $27
	mul_s	$f7, $17, $f4
	mul_s	$8, $17, $f3
	mul_s	$f8, $17, $1
	sub_s	$f6, $2, $27
	sub_s	$f9, $f7, $f4
	sub_s	$f17, $8, $f3
	sub_s	$f30, $f8, $1
	sub_s	$2, $2, $f6
	sub_s	$f14, $f7, $f9
	sub_s	$f7, $8, $f17
	sub_s	$f9, $f8, $f30
	sub_s	$f8, $27, $2
	.loc	7 136 34
	mul_s	$f6, $2, $f14
	sub_s	$27, $f3, $f7
	mul_s	$f17, $f7, $f9
	sub_s	$f3, $f4, $f14
	sub_s	$f4, $f5, $f6
	.loc	7 136 45
	mul_s	$f5, $f8, $f14
	sub_s	$8, $1, $f9
	.loc	7 136 34
	sub_s	$1, $7, $f17
	.loc	7 136 45
	mul_s	$f6, $27, $f9
	sub_s	$7, $f4, $f5
	.loc	7 136 56
	mul_s	$f4, $2, $f3
	.loc	7 136 45
	sub_s	$1, $1, $f6
	.loc	7 136 56
	mul_s	$2, $f7, $8
	.loc	7 136 17
	mul_s	$f3, $f8, $f3
	.loc	7 136 56
	sub_s	$f4, $7, $f4
	.loc	7 136 17
	mul_s	$27, $27, $8
	.loc	7 136 56
	sub_s	$1, $1, $2
	sub_s	$2, $f3, $f4
	sub_s	$27, $27, $1
	.loc	7 145 60
	sub_s	$2, $2, $27
.trax_main.152:
	.loc	7 204 14
	c_olt_s	$11, $zero
.trax_main.152.d:
	bc1t	.trax_main.159.d
	.loc	7 204 52
	c_olt_s	$zero, $11
.trax_main.154:
	.loc	7 204 26
	c_olt_s	$6, $zero
	bc1t	.trax_main.159.d
	.loc	7 204 52
	c_olt_s	$zero, $11
.trax_main.156:
	.loc	7 204 38
	c_olt_s	$2, $zero
	bc1f	.trax_main.166.d
	.loc	7 206 21
	add_s	$7, $11, $6
.trax_main.159:
	.loc	7 204 52
	c_olt_s	$zero, $11
.trax_main.159.d:
	bc1f	.trax_main.161.d
	.loc	7 204 64
	c_olt_s	$zero, $6
.trax_main.160:
	lw	$f4, 44($sp)
	move	$f6, $f2
	lw	$f7, 44($sp)
	.loc	7 204 52
	j	.trax_main.179
	lw	$f14, 44($sp)
.trax_main.161:
	.loc	7 204 64
	c_olt_s	$zero, $6
.trax_main.161.d:
	bc1f	.trax_main.163.d
	.loc	7 204 76
	c_olt_s	$zero, $2
.trax_main.162:
	lw	$f4, 44($sp)
	move	$f6, $f2
	lw	$f7, 44($sp)
	.loc	7 204 64
	j	.trax_main.179
	lw	$f14, 44($sp)
.trax_main.163:
	.loc	7 204 76
	c_olt_s	$zero, $2
.trax_main.163.d:
	bc1f	.trax_main.166.d
	.loc	7 206 21
	add_s	$7, $11, $6
.trax_main.164:
	lw	$f4, 44($sp)
	move	$f6, $f2
	lw	$f7, 44($sp)
	.loc	7 204 76
	j	.trax_main.179
	lw	$f14, 44($sp)
.trax_main.166:
	.loc	7 206 21
	add_s	$7, $11, $6
.trax_main.166.d:
	.loc	7 206 25
	add_s	$27, $7, $2
	.loc	7 207 17
	and_m	$f3, $27, $f16
	.loc	7 207 24
	c_olt_s	$zero, $f3
	bc1t	.trax_main.168.d
	FPINV	$7, $f13
.trax_main.167:
	lw	$f4, 44($sp)
	move	$f6, $f2
	lw	$f7, 44($sp)
	j	.trax_main.179
	lw	$f14, 44($sp)
.trax_main.168:
	FPINV	$7, $f13
.trax_main.168.d:
	mul_s	$f3, $7, $26
	mul_s	$f4, $7, $24
	mul_s	$f3, $11, $f3
	mul_s	$f4, $6, $f4
	mul_s	$f5, $7, $f18
	add_s	$f3, $f3, $f4
	mul_s	$f4, $2, $f5
	.loc	7 211 22
	c_olt_s	$27, $zero
	bc1f	.trax_main.171
	add_s	$1, $f3, $f4
.trax_main.169:
	.loc	7 211 30
	neg_s	$1, $1
.trax_main.171:
	.loc	7 212 22
	c_olt_s	$27, $zero
	bc1f	.trax_main.174
	move	$7, $27
.trax_main.173:
	.loc	7 212 30
	neg_s	$7, $27
.trax_main.174:
	mul_s	$f8, $zero, $7
	.loc	7 213 23
	c_olt_s	$f8, $1
	bc1t	.trax_main.176.d
	mul_s	$f14, $f2, $7
.trax_main.175:
	lw	$f4, 44($sp)
	move	$f6, $f2
	lw	$f7, 44($sp)
	j	.trax_main.179
	lw	$f14, 44($sp)
.trax_main.176:
	mul_s	$f14, $f2, $7
.trax_main.176.d:
	.loc	7 213 42
	c_ole_s	$1, $f14
	bc1t	.trax_main.178.d
	FPINV	$f5, $f13
.trax_main.177:
	lw	$f4, 44($sp)
	move	$f6, $f2
	lw	$f7, 44($sp)
	j	.trax_main.179
	lw	$f14, 44($sp)
.trax_main.178:
	FPINV	$f5, $f13
.trax_main.178.d:
	FPINV	$f3, $27
	mul_s	$f13, $f5, $26
	mul_s	$f14, $f5, $24
	mul_s	$f13, $11, $f13
	mul_s	$f14, $6, $f14
	mul_s	$f17, $f5, $f18
	add_s	$f9, $f13, $f14
	mul_s	$f13, $2, $f17
	.loc	7 232 16
	mul_s	$f4, $11, $f3
	add_s	$f13, $f9, $f13
	.loc	7 233 16
	mul_s	$f7, $6, $f3
	.loc	7 216 26
	mul_s	$f6, $f13, $f3
	.loc	7 234 16
	mul_s	$f14, $2, $f3
.trax_main.179:
	.loc	4 25 78
	mul_s	$13, $13, $f4
	mul_s	$14, $14, $f7
	.loc	4 25 87
	mul_s	$f12, $f12, $f4
	mul_s	$f13, $f11, $f7
	.loc	3 81 37
	and_m	$f11, $13, $f16
	.loc	3 81 51
	and_m	$f17, $14, $f16
	.loc	4 25 78
	mul_s	$12, $12, $f14
	.loc	3 82 37
	and_m	$f3, $f12, $f16
	.loc	3 82 51
	and_m	$f5, $f13, $f16
	.loc	4 25 87
	mul_s	$11, $f10, $f14
	.loc	4 25 96
	mul_s	$26, $f0, $f4
	mul_s	$1, $f1, $f7
	.loc	3 81 51
	add_s	$f17, $f11, $f17
	.loc	3 82 51
	add_s	$f7, $f3, $f5
	.loc	3 81 65
	and_m	$f18, $12, $f16
	.loc	3 82 65
	and_m	$f9, $11, $f16
	.loc	3 83 37
	and_m	$f0, $26, $f16
	.loc	3 83 51
	and_m	$f3, $1, $f16
	.loc	4 25 96
	mul_s	$6, $5, $f14
	.loc	3 81 65
	add_s	$8, $f17, $f18
	.loc	3 82 65
	add_s	$f14, $f7, $f9
	.loc	3 83 51
	add_s	$f3, $f0, $f3
	.loc	3 83 65
	and_m	$f4, $6, $f16
	lw	$23, 108($sp)
	mul_s	$8, $23, $8
	mul_s	$f17, $23, $f14
	add_s	$f5, $f3, $f4
	.loc	3 84 21
	and_m	$24, $4, $f16
	.loc	3 84 39
	and_m	$27, $3, $f16
	.loc	3 84 28
	mul_s	$f18, $24, $8
	.loc	3 84 46
	mul_s	$8, $27, $f17
	mul_s	$f8, $23, $f5
	.loc	3 84 57
	and_m	$f9, $25, $f16
	.loc	3 84 46
	add_s	$f7, $f18, $8
	.loc	3 84 64
	mul_s	$f9, $f9, $f8
	add_s	$f5, $13, $14
	add_s	$f18, $f7, $f9
	add_s	$f7, $f5, $12
	.loc	3 85 37
	mul_s	$f6, $f18, $4
	.loc	3 60 18
	c_olt_s	$zero, $f6
	bc1f	.trax_main.185
	add_s	$f28, $f7, $f6
.trax_main.180:
	.loc	3 44 21
	and_m	$5, $f28, $f16
	lw	$f14, 104($sp)
	.loc	3 45 13
	c_olt_s	$5, $f14
	bc1f	.trax_main.182
	nop
.trax_main.181:
	lw	$8, 48($sp)
	sw	$f14, 104($sp)
	add_s	$f28, $f28, $8
	.loc	3 46 20
	j	.trax_main.193
	lw	$21, 92($sp)
.trax_main.182:
	lw	$f27, 100($sp)
	.loc	3 47 13
	c_olt_s	$5, $f27
	bc1f	.trax_main.184
	sw	$f14, 104($sp)
.trax_main.183:
	lw	$f20, 96($sp)
	sw	$f27, 100($sp)
	mul_s	$5, $f28, $f20
	.loc	3 49 27
	and_m	$f0, $5, $f16
	lw	$21, 92($sp)
	mul_s	$f0, $f0, $21
	.loc	3 49 32
	add_s	$7, $5, $f0
	lw	$8, 88($sp)
	.loc	3 49 50
	j	.trax_main.193
	mul_s	$f28, $7, $8
.trax_main.184:
	lw	$21, 92($sp)
	sw	$f27, 100($sp)
	mul_s	$f7, $5, $21
	.loc	3 51 20
	j	.trax_main.193
	add_s	$f28, $f28, $f7
.trax_main.185:
	.loc	3 60 51
	c_olt_s	$f6, $zero
	bc1f	.trax_main.193
	lw	$21, 92($sp)
.trax_main.186:
	.loc	3 54 71
	neg_s	$f17, $f28
	.loc	3 44 21
	and_m	$8, $f17, $f16
	lw	$f14, 104($sp)
	.loc	3 45 13
	c_olt_s	$8, $f14
	bc1f	.trax_main.188
	nop
.trax_main.187:
	lw	$13, 48($sp)
	.loc	3 46 20
	j	.trax_main.191
	add_s	$f8, $f17, $13
.trax_main.188:
	lw	$f27, 100($sp)
	.loc	3 47 13
	c_olt_s	$8, $f27
	bc1f	.trax_main.190.d
	mul_s	$8, $8, $21
.trax_main.189:
	lw	$f20, 96($sp)
	mul_s	$8, $f17, $f20
	.loc	3 49 27
	and_m	$12, $8, $f16
	mul_s	$12, $12, $21
	.loc	3 49 32
	add_s	$8, $8, $12
	lw	$12, 88($sp)
	.loc	3 49 50
	j	.trax_main.191
	mul_s	$f8, $8, $12
.trax_main.190:
	mul_s	$8, $8, $21
.trax_main.190.d:
	.loc	3 51 20
	add_s	$f8, $f17, $8
.trax_main.191:
	.loc	3 54 71
	neg_s	$f28, $f8
.trax_main.193:
	add_s	$8, $f12, $f13
	.loc	3 85 65
	mul_s	$f17, $f18, $3
	add_s	$8, $8, $11
	.loc	3 60 18
	c_olt_s	$zero, $f17
	bc1f	.trax_main.199
	add_s	$f29, $8, $f17
.trax_main.194:
	.loc	3 44 21
	and_m	$f8, $f29, $f16
	lw	$f14, 104($sp)
	.loc	3 45 13
	c_olt_s	$f8, $f14
	bc1f	.trax_main.196
	nop
.trax_main.195:
	lw	$f9, 48($sp)
	.loc	3 46 20
	j	.trax_main.207
	add_s	$f29, $f29, $f9
.trax_main.196:
	lw	$f27, 100($sp)
	.loc	3 47 13
	c_olt_s	$f8, $f27
	bc1f	.trax_main.198.d
	mul_s	$8, $f8, $21
.trax_main.197:
	lw	$f20, 96($sp)
	mul_s	$f8, $f29, $f20
	.loc	3 49 27
	and_m	$f11, $f8, $f16
	mul_s	$f11, $f11, $21
	.loc	3 49 32
	add_s	$f10, $f8, $f11
	lw	$8, 88($sp)
	.loc	3 49 50
	j	.trax_main.207
	mul_s	$f29, $f10, $8
.trax_main.198:
	mul_s	$8, $f8, $21
.trax_main.198.d:
	.loc	3 51 20
	j	.trax_main.207
	add_s	$f29, $f29, $8
.trax_main.199:
	.loc	3 60 51
	c_olt_s	$f17, $zero
	bc1f	.trax_main.207
	.loc	3 54 71
	neg_s	$8, $f29
.trax_main.200:
	.loc	3 44 21
	and_m	$11, $8, $f16
	lw	$f14, 104($sp)
	.loc	3 45 13
	c_olt_s	$11, $f14
	bc1f	.trax_main.202
	nop
.trax_main.201:
	lw	$11, 48($sp)
	.loc	3 46 20
	j	.trax_main.205
	add_s	$12, $8, $11
.trax_main.202:
	lw	$f27, 100($sp)
	.loc	3 47 13
	c_olt_s	$11, $f27
	bc1f	.trax_main.204.d
	mul_s	$11, $11, $21
.trax_main.203:
	lw	$f20, 96($sp)
	mul_s	$8, $8, $f20
	.loc	3 49 27
	and_m	$11, $8, $f16
	mul_s	$11, $11, $21
	.loc	3 49 32
	add_s	$8, $8, $11
	lw	$f4, 88($sp)
	.loc	3 49 50
	j	.trax_main.205
	mul_s	$12, $8, $f4
.trax_main.204:
	mul_s	$11, $11, $21
.trax_main.204.d:
	.loc	3 51 20
	add_s	$12, $8, $11
.trax_main.205:
	.loc	3 54 71
	neg_s	$f29, $12
.trax_main.207:
	add_s	$11, $26, $1
	.loc	3 85 93
	mul_s	$8, $f18, $25
	add_s	$11, $11, $6
	.loc	3 60 18
	c_olt_s	$zero, $8
	bc1f	.trax_main.213
	add_s	$f30, $11, $8
.trax_main.208:
	.loc	3 44 21
	and_m	$f17, $f30, $f16
	lw	$f14, 104($sp)
	.loc	3 45 13
	c_olt_s	$f17, $f14
	bc1f	.trax_main.210
	nop
.trax_main.209:
	lw	$13, 48($sp)
	add_s	$f30, $f30, $13
	.loc	3 46 20
	j	.trax_main.221
	lw	$f7, 84($sp)
.trax_main.210:
	lw	$f27, 100($sp)
	.loc	3 47 13
	c_olt_s	$f17, $f27
	bc1f	.trax_main.212.d
	mul_s	$8, $f17, $21
.trax_main.211:
	lw	$f20, 96($sp)
	mul_s	$f14, $f30, $f20
	.loc	3 49 27
	and_m	$f17, $f14, $f16
	mul_s	$f17, $f17, $21
	.loc	3 49 32
	add_s	$f17, $f14, $f17
	lw	$8, 88($sp)
	mul_s	$f30, $f17, $8
	.loc	3 49 50
	j	.trax_main.221
	lw	$f7, 84($sp)
.trax_main.212:
	mul_s	$8, $f17, $21
.trax_main.212.d:
	.loc	3 51 20
	add_s	$f30, $f30, $8
	j	.trax_main.221
	lw	$f7, 84($sp)
.trax_main.213:
	.loc	3 60 51
	c_olt_s	$8, $zero
	bc1f	.trax_main.220
	.loc	3 54 71
	neg_s	$8, $f30
.trax_main.214:
	.loc	3 44 21
	and_m	$11, $8, $f16
	lw	$f14, 104($sp)
	.loc	3 45 13
	c_olt_s	$11, $f14
	bc1f	.trax_main.216
	nop
.trax_main.215:
	lw	$f3, 48($sp)
	.loc	3 46 20
	j	.trax_main.219
	add_s	$8, $8, $f3
.trax_main.216:
	lw	$f27, 100($sp)
	.loc	3 47 13
	c_olt_s	$11, $f27
	bc1f	.trax_main.218.d
	mul_s	$27, $11, $21
.trax_main.217:
	lw	$f20, 96($sp)
	mul_s	$11, $8, $f20
	.loc	3 49 27
	and_m	$12, $11, $f16
	mul_s	$12, $12, $21
	.loc	3 49 32
	add_s	$11, $11, $12
	lw	$8, 88($sp)
	.loc	3 49 50
	j	.trax_main.219
	mul_s	$8, $11, $8
.trax_main.218:
	mul_s	$27, $11, $21
.trax_main.218.d:
	.loc	3 51 20
	add_s	$8, $8, $27
.trax_main.219:
	.loc	3 54 71
	neg_s	$f30, $8
	.loc	3 60 74
	j	.trax_main.221
	lw	$f7, 84($sp)
.trax_main.220:
	lw	$f7, 84($sp)
.trax_main.221:
	.loc	4 23 82
	sub_s	$11, $f7, $f28
	lw	$19, 80($sp)
	.loc	4 23 93
	sub_s	$12, $19, $f29
	.loc	4 27 73
	mul_s	$8, $11, $11
	.loc	4 27 85
	mul_s	$13, $12, $12
	lw	$f4, 76($sp)
	.loc	4 23 104
	sub_s	$14, $f4, $f30
	.loc	4 27 85
	add_s	$8, $8, $13
	.loc	4 27 97
	mul_s	$13, $14, $14
	add_s	$13, $8, $13
	FPINVSQRT	$8, $13
	.loc	9 58 18
	FPSQRT	$f31, $13
	.loc	4 25 78
	mul_s	$13, $11, $8
	.loc	4 25 87
	mul_s	$27, $12, $8
	.loc	4 27 73
	mul_s	$11, $4, $13
	.loc	4 27 85
	mul_s	$12, $3, $27
	.loc	4 25 96
	mul_s	$6, $14, $8
	.loc	4 27 85
	add_s	$8, $11, $12
	.loc	4 27 97
	mul_s	$11, $25, $6
	add_s	$f6, $8, $11
	.loc	10 85 16
	c_ole_s	$f6, $zero
	bc1f	.trax_main.223
	sw	$f7, 84($sp)
.trax_main.222:
	lw	$11, 52($sp)
	lw	$f3, 60($sp)
	lw	$f6, 44($sp)
	j	.trax_main.327
	lw	$f17, 56($sp)
.trax_main.223:
	.loc	7 94 22
	and_m	$f10, $13, $f16
	.loc	7 94 43
	and_m	$f12, $27, $f16
	.loc	7 95 18
	c_ole_s	$f12, $f10
	bc1f	.trax_main.228
	sw	$f6, 8($sp)
.trax_main.225:
	.loc	7 94 64
	and_m	$8, $6, $f16
	.loc	7 95 30
	c_ole_s	$8, $f10
	bc1f	.trax_main.228.d
	and_m	$11, $6, $f16
.trax_main.226:
	lw	$2, 44($sp)
	j	.trax_main.229
	lw	$f17, 72($sp)
.trax_main.228:
	and_m	$11, $6, $f16
.trax_main.228.d:
	c_ole_s	$11, $f12
	lw	$14, 48($sp)
	lw	$f17, 72($sp)
	move	$2, $f17
	movt	$2, $14, $fcc0
.trax_main.229:
	lw	$f17, 72($sp)
	.loc	7 96 20
	bne	$2, $f17, .trax_main.231.d
	addiu	$f17, $2, 1
.trax_main.230:
	lw	$1, 72($sp)
	j	.trax_main.232
	lw	$f17, 44($sp)
.trax_main.231:
	addiu	$f17, $2, 1
.trax_main.231.d:
	lw	$1, 72($sp)
.trax_main.232:
	lw	$1, 72($sp)
	.loc	7 97 20
	bne	$f17, $1, .trax_main.234
	nop
.trax_main.233:
	j	.trax_main.235
	lw	$3, 44($sp)
.trax_main.234:
	addiu	$3, $f17, 1
.trax_main.235:
	.loc	7 89 64
	beqz	$2, .trax_main.238
	move	$11, $13
.trax_main.237:
	xori	$1, $2, 1
	move	$11, $6
	movz	$11, $27, $1
.trax_main.238:
	c_olt_s	$11, $zero
	move	$f25, $f17
	movt	$f25, $3, $fcc0
	beqz	$f25, .trax_main.241
	move	$24, $13
.trax_main.240:
	xori	$7, $f25, 1
	move	$24, $6
	movz	$24, $27, $7
.trax_main.241:
	c_olt_s	$11, $zero
	movt	$3, $f17, $fcc0
	beqz	$3, .trax_main.244
	move	$7, $13
.trax_main.243:
	xori	$f3, $3, 1
	move	$7, $6
	movz	$7, $27, $f3
.trax_main.244:
	beqz	$f25, .trax_main.247
	move	$f24, $f28
.trax_main.246:
	xori	$f6, $f25, 1
	move	$f24, $f30
	movz	$f24, $f29, $f6
.trax_main.247:
	beqz	$3, .trax_main.250
	move	$25, $f28
.trax_main.249:
	xori	$f9, $3, 1
	move	$25, $f30
	movz	$25, $f29, $f9
.trax_main.250:
	beqz	$2, .trax_main.253
	move	$4, $f28
.trax_main.252:
	xori	$f13, $2, 1
	move	$4, $f30
	movz	$4, $f29, $f13
.trax_main.253:
	.loc	5 31 26
	sub_s	$f13, $f28, $f28
	.loc	5 31 48
	sub_s	$f17, $f29, $f29
	.loc	5 31 70
	sub_s	$f14, $f30, $f30
	.loc	5 31 48
	add_s	$f17, $f13, $f17
	.loc	5 31 92
	sub_s	$f13, $13, $13
	.loc	5 31 70
	add_s	$f17, $f17, $f14
	.loc	5 31 114
	sub_s	$f14, $27, $27
	.loc	5 31 92
	add_s	$f13, $f17, $f13
	.loc	5 31 136
	sub_s	$f17, $6, $6
	.loc	5 31 114
	add_s	$f13, $f13, $f14
	.loc	5 31 136
	add_s	$f13, $f13, $f17
	.loc	5 32 17
	c_eq_s	$f13, $zero
	bc1t	.trax_main.255.d
	.loc	5 32 48
	add_s	$f12, $f10, $f12
.trax_main.254:
	.loc	5 32 17
	j	.trax_main.256
	lw	$f17, 44($sp)
.trax_main.255:
	.loc	5 32 48
	add_s	$f12, $f10, $f12
.trax_main.255.d:
	and_m	$f14, $6, $f16
	.loc	5 32 65
	add_s	$f13, $f12, $f14
	c_olt_s	$zero, $f13
	lw	$12, 48($sp)
	move	$f17, $12
	movf	$f17, $zero, $fcc0
.trax_main.256:
	.loc	5 44 22
	bnez	$f17, .trax_main.258.d
	c_ole_s	$zero, $f31
.trax_main.257:
	j	.trax_main.259
	lw	$8, 44($sp)
.trax_main.258:
	c_ole_s	$zero, $f31
.trax_main.258.d:
	lw	$26, 48($sp)
	move	$8, $26
	movf	$8, $zero, $fcc0
.trax_main.259:
	.loc	8 84 34
	bnez	$8, .trax_main.261.d
	FPINV	$f1, $6
.trax_main.260:
	lw	$8, 44($sp)
	lw	$11, 52($sp)
	lw	$f3, 60($sp)
	lw	$f6, 8($sp)
	lw	$f9, 44($sp)
	j	.trax_main.326
	lw	$f17, 56($sp)
.trax_main.261:
	FPINV	$f1, $6
.trax_main.261.d:
	FPINV	$5, $27
	FPINV	$1, $13
	c_olt_s	$f1, $zero
	lw	$f9, 44($sp)
	lw	$20, 24($sp)
	move	$27, $f9
	movt	$27, $20, $fcc0
	c_olt_s	$5, $zero
	move	$6, $f9
	movt	$6, $20, $fcc0
	c_olt_s	$1, $zero
	move	$f0, $f9
	movt	$f0, $20, $fcc0
	subu	$12, $20, $f0
	lw	$f21, 64($sp)
	subu	$13, $f21, $6
	.loc	5 71 75
	addu	$f5, $15, $12
	lw	$18, 68($sp)
	subu	$14, $18, $27
	.loc	5 72 79
	addu	$f11, $15, $13
	.loc	5 71 75
	LOAD	$f7, $f5, 0
	.loc	5 71 29
	addu	$26, $15, $f0
	.loc	5 73 79
	addu	$f3, $15, $14
	.loc	5 72 79
	LOAD	$f14, $f11, 0
	addu	$8, $15, $6
	.loc	5 71 29
	LOAD	$f4, $26, 0
	.loc	5 73 79
	LOAD	$f5, $f3, 0
	addu	$26, $15, $27
	.loc	5 72 34
	LOAD	$f3, $8, 1
	.loc	5 73 34
	LOAD	$8, $26, 2
	.loc	5 71 81
	sub_s	$f17, $f7, $f28
	.loc	5 72 85
	sub_s	$f8, $f14, $f29
	.loc	5 71 35
	sub_s	$f7, $f4, $f28
	.loc	5 73 85
	sub_s	$f5, $f5, $f30
	.loc	5 71 92
	mul_s	$f9, $f17, $1
	.loc	5 72 39
	sub_s	$f4, $f3, $f29
	.loc	5 72 96
	mul_s	$f8, $f8, $5
	.loc	5 73 39
	sub_s	$f3, $8, $f30
	.loc	5 71 46
	mul_s	$8, $f7, $1
	.loc	5 73 96
	mul_s	$f5, $f5, $f1
	mul_s	$f7, $f9, $f15
	.loc	5 72 50
	mul_s	$f4, $f4, $5
	mul_s	$f8, $f8, $f15
	.loc	5 73 50
	mul_s	$f3, $f3, $f1
	FPMAX	$26, $8, $zero
	mul_s	$8, $f5, $f15
	.loc	5 76 36
	FPMIN	$f5, $f7, $f31
	.loc	5 75 36
	FPMAX	$26, $f4, $26
	.loc	5 76 36
	FPMIN	$f4, $f8, $f5
	.loc	5 75 36
	FPMAX	$26, $f3, $26
	.loc	5 76 36
	FPMIN	$8, $8, $f4
	.loc	5 87 12
	c_ole_s	$26, $8
	bc1t	.trax_main.263.d
	.loc	6 10 25
	c_ole_s	$f2, $26
.trax_main.262:
	lw	$8, 44($sp)
	lw	$11, 52($sp)
	lw	$f3, 60($sp)
	lw	$f6, 8($sp)
	lw	$f9, 44($sp)
	.loc	5 87 12
	j	.trax_main.326
	lw	$f17, 56($sp)
.trax_main.263:
	.loc	6 10 25
	c_ole_s	$f2, $26
.trax_main.263.d:
	bc1f	.trax_main.265.d
	.loc	9 48 16
	div_s	$f18, $24, $11
.trax_main.264:
	lw	$8, 44($sp)
	lw	$11, 52($sp)
	lw	$f3, 60($sp)
	lw	$f6, 8($sp)
	lw	$f9, 44($sp)
	.loc	6 10 25
	j	.trax_main.326
	lw	$f17, 56($sp)
.trax_main.265:
	.loc	9 48 16
	div_s	$f18, $24, $11
.trax_main.265.d:
	div_s	$24, $7, $11
	FPINV	$f5, $11
	.loc	8 94 39
	addiu	$f10, $sp, 704
	lw	$f11, 44($sp)
	lw	$f12, 44($sp)
.trax_main.266:
	sll	$8, $f12, 3
	.loc	8 87 30
	addu	$8, $15, $8
	.loc	8 88 27
	LOAD	$7, $8, 6
	.loc	8 90 21
	bgez	$7, .trax_main.275
	LOAD	$f12, $8, 7
.trax_main.267:
	sll	$26, $f12, 3
	.loc	8 91 51
	addu	$f4, $15, $26
	.loc	5 71 75
	addu	$f8, $f4, $12
	.loc	5 72 79
	addu	$f7, $f4, $13
	.loc	5 71 75
	LOAD	$f3, $f8, 0
	.loc	5 71 29
	addu	$f17, $f4, $f0
	.loc	5 73 79
	addu	$18, $f4, $14
	.loc	5 72 79
	LOAD	$7, $f7, 0
	addu	$16, $f4, $6
	.loc	5 71 29
	LOAD	$f13, $f17, 0
	.loc	5 73 79
	LOAD	$11, $18, 0
	LOAD	$f8, $f8, 8
	addu	$22, $f4, $27
	.loc	5 72 34
	LOAD	$f9, $16, 1
	LOAD	$f7, $f7, 8
	.loc	5 73 34
	LOAD	$f4, $22, 2
	.loc	5 71 81
	sub_s	$19, $f3, $f28
	LOAD	$f3, $f17, 8
	LOAD	$f17, $18, 8
	.loc	5 72 85
	sub_s	$f14, $7, $f29
	LOAD	$7, $16, 9
	.loc	5 71 35
	sub_s	$8, $f13, $f28
	.loc	5 73 85
	sub_s	$18, $11, $f30
	.loc	5 71 92
	mul_s	$19, $19, $1
	LOAD	$11, $22, 10
	sub_s	$20, $f8, $f28
	.loc	5 72 39
	sub_s	$f9, $f9, $f29
	.loc	5 72 96
	mul_s	$f14, $f14, $5
	sub_s	$f8, $f7, $f29
	.loc	5 73 39
	sub_s	$f13, $f4, $f30
	.loc	5 71 46
	mul_s	$16, $8, $1
	.loc	5 73 96
	mul_s	$18, $18, $f1
	mul_s	$19, $19, $f15
	sub_s	$f4, $f3, $f28
	sub_s	$f7, $f17, $f30
	mul_s	$f17, $20, $1
	.loc	5 72 50
	mul_s	$f9, $f9, $5
	mul_s	$f3, $f14, $f15
	sub_s	$7, $7, $f29
	mul_s	$f8, $f8, $5
	.loc	5 73 50
	mul_s	$f13, $f13, $f1
	FPMAX	$8, $16, $zero
	mul_s	$16, $18, $f15
	.loc	5 76 36
	FPMIN	$18, $19, $f31
	sub_s	$f14, $11, $f30
	mul_s	$f4, $f4, $1
	mul_s	$11, $f7, $f1
	mul_s	$f7, $f17, $f15
	.loc	5 75 36
	FPMAX	$26, $f9, $8
	.loc	5 76 36
	FPMIN	$f6, $f3, $18
	mul_s	$f3, $7, $5
	mul_s	$8, $f8, $f15
	.loc	5 75 36
	FPMAX	$7, $f13, $26
	.loc	5 76 36
	FPMIN	$f6, $16, $f6
	mul_s	$f8, $f14, $f1
	FPMAX	$f4, $f4, $zero
	mul_s	$11, $11, $f15
	FPMIN	$26, $f7, $f31
	c_ole_s	$7, $f6
	FPMAX	$f3, $f3, $f4
	FPMIN	$8, $8, $26
	movf	$7, $f2, $fcc0
	FPMAX	$f4, $f8, $f3
	FPMIN	$8, $11, $8
	c_ole_s	$f4, $8
	movf	$f4, $f2, $fcc0
	.loc	8 93 17
	c_olt_s	$7, $f2
	bc1f	.trax_main.271
	addiu	$f3, $f12, 1
.trax_main.268:
	.loc	8 93 23
	c_olt_s	$f4, $f2
	bc1f	.trax_main.274
	sll	$f6, $f11, 2
.trax_main.270:
	.loc	8 94 23
	addu	$f6, $f10, $f6
	sw	$f3, 0($f6)
	.loc	8 95 24
	j	.trax_main.266
	addiu	$f11, $f11, 1
.trax_main.271:
	.loc	8 98 23
	c_olt_s	$f4, $f2
	bc1t	.trax_main.274.d
	c_olt_s	$7, $f2
.trax_main.273:
	lw	$11, 52($sp)
	lw	$f3, 60($sp)
	j	.trax_main.323
	lw	$f17, 56($sp)
.trax_main.274:
	c_olt_s	$7, $f2
.trax_main.274.d:
	movt	$f3, $f12, $fcc0
	.loc	8 99 24
	j	.trax_main.266
	move	$f12, $f3
.trax_main.275:
	.loc	8 103 33
	blez	$7, .trax_main.277
	nop
.trax_main.276:
	j	.trax_main.278
	lw	$f13, 44($sp)
.trax_main.277:
	lw	$11, 52($sp)
	lw	$f3, 60($sp)
	j	.trax_main.323
	lw	$f17, 56($sp)
.trax_main.278:
	.loc	7 184 34
	addu	$f3, $f12, $3
	.loc	7 184 50
	addu	$f4, $f12, $2
	.loc	7 184 18
	addu	$f14, $f12, $f25
	.loc	7 187 43
	LOAD	$11, $f3, 6
	.loc	7 185 43
	LOAD	$f8, $f3, 0
	.loc	7 186 63
	LOAD	$f7, $f4, 3
	.loc	7 185 63
	LOAD	$f9, $f4, 0
	.loc	7 187 63
	LOAD	$f4, $f4, 6
	.loc	7 186 43
	LOAD	$f17, $f3, 3
	.loc	7 186 23
	LOAD	$f3, $f14, 3
	.loc	7 185 23
	LOAD	$20, $f14, 0
	.loc	7 187 23
	LOAD	$16, $f14, 6
	.loc	7 191 54
	sub_s	$18, $11, $f8
	.loc	7 191 102
	sub_s	$19, $f7, $f9
	.loc	7 191 65
	sub_s	$23, $f4, $f9
	.loc	7 191 91
	sub_s	$f14, $f17, $f8
	.loc	7 191 80
	sub_s	$8, $f3, $20
	.loc	7 191 43
	sub_s	$22, $16, $20
	.loc	4 31 21
	mul_s	$26, $18, $19
	.loc	4 31 33
	mul_s	$f6, $23, $f14
	.loc	4 31 44
	mul_s	$23, $23, $8
	.loc	4 31 56
	mul_s	$19, $22, $19
	.loc	4 31 33
	sub_s	$26, $26, $f6
	.loc	4 31 56
	sub_s	$f6, $23, $19
	.loc	4 31 67
	mul_s	$f14, $22, $f14
	.loc	4 31 79
	mul_s	$18, $18, $8
	.loc	4 27 73
	mul_s	$8, $26, $26
	.loc	4 27 85
	mul_s	$26, $f6, $f6
	.loc	4 31 79
	sub_s	$f6, $f14, $18
	.loc	4 27 85
	add_s	$f14, $8, $26
	.loc	4 27 97
	mul_s	$f6, $f6, $f6
	add_s	$f6, $f14, $f6
	.loc	7 192 29
	c_eq_s	$f6, $zero
	bc1f	.trax_main.280.d
	.loc	7 197 58
	sub_s	$f4, $f4, $4
.trax_main.279:
	lw	$11, 52($sp)
	lw	$f3, 60($sp)
	.loc	7 192 29
	j	.trax_main.320
	lw	$f17, 56($sp)
.trax_main.280:
	.loc	7 197 58
	sub_s	$f4, $f4, $4
.trax_main.280.d:
	.loc	7 196 58
	sub_s	$f7, $f7, $4
	.loc	7 197 22
	sub_s	$f14, $16, $f24
	.loc	7 200 29
	mul_s	$8, $f18, $f4
	.loc	7 196 40
	sub_s	$f17, $f17, $25
	.loc	7 199 51
	mul_s	$16, $24, $f7
	.loc	7 197 40
	sub_s	$11, $11, $25
	.loc	7 200 51
	mul_s	$19, $24, $f4
	.loc	7 196 22
	sub_s	$22, $f3, $f24
	.loc	7 199 29
	mul_s	$f6, $f18, $f7
	.loc	7 200 29
	sub_s	$f3, $f14, $8
	.loc	7 199 51
	sub_s	$18, $f17, $16
	.loc	7 200 51
	sub_s	$f22, $11, $19
	.loc	7 199 29
	sub_s	$19, $22, $f6
	.loc	7 143 19
	mul_s	$11, $f3, $18
	.loc	7 143 27
	mul_s	$f17, $f22, $19
	sub_s	$f21, $11, $f17
	.loc	7 144 23
	c_eq_s	$f21, $zero
	bc1f	.trax_main.283
	.loc	7 133 26
	mul_s	$f14, $17, $f3
.trax_main.282:
	.loc	7 133 44
	mul_s	$8, $17, $18
	.loc	7 133 26
	mul_s	$22, $17, $f22
	.loc	7 133 44
	mul_s	$fp, $17, $19
	.loc	7 134 27
	sub_s	$26, $f14, $f3
	.loc	7 134 47
	sub_s	$f6, $8, $18
	.loc	7 134 27
	sub_s	$23, $22, $f22
	.loc	7 134 47
	sub_s	$f20, $fp, $19
	.loc	7 134 27
	sub_s	$16, $f14, $26
	.loc	7 134 47
	sub_s	$f14, $8, $f6
	.loc	7 134 27
	sub_s	$23, $22, $23
	.loc	7 134 47
	sub_s	$f20, $fp, $f20
	.loc	7 135 20
	sub_s	$22, $f3, $16
	.loc	7 136 34
	mul_s	$8, $16, $f14
	.loc	7 135 20
	sub_s	$f21, $f22, $23
	.loc	7 136 34
	mul_s	$f27, $23, $f20
	.loc	7 135 33
	sub_s	$fp, $18, $f14
	.loc	7 136 34
	sub_s	$8, $11, $8
	.loc	7 136 45
	mul_s	$11, $22, $f14
	.loc	7 135 33
	sub_s	$f14, $19, $f20
	.loc	7 136 34
	sub_s	$f6, $f17, $f27
	.loc	7 136 45
	mul_s	$f17, $f21, $f20
	sub_s	$8, $8, $11
	.loc	7 136 56
	mul_s	$11, $16, $fp
	.loc	7 136 45
	sub_s	$f17, $f6, $f17
	.loc	7 136 56
	mul_s	$f6, $23, $f14
	.loc	7 136 17
	mul_s	$26, $22, $fp
	.loc	7 136 56
	sub_s	$8, $8, $11
	.loc	7 136 17
	mul_s	$f14, $f21, $f14
	.loc	7 136 56
	sub_s	$f17, $f17, $f6
	sub_s	$8, $26, $8
	sub_s	$f14, $f14, $f17
	.loc	7 145 60
	sub_s	$f21, $8, $f14
.trax_main.283:
	.loc	7 195 58
	sub_s	$11, $f9, $4
	.loc	7 195 22
	sub_s	$f9, $20, $f24
	.loc	7 198 29
	mul_s	$f14, $f18, $11
	.loc	7 195 40
	sub_s	$f6, $f8, $25
	.loc	7 198 51
	mul_s	$f17, $24, $11
	.loc	7 198 29
	sub_s	$f8, $f9, $f14
	.loc	7 198 51
	sub_s	$23, $f6, $f17
	.loc	7 143 19
	mul_s	$16, $f8, $f22
	.loc	7 143 27
	mul_s	$f17, $23, $f3
	sub_s	$f9, $16, $f17
	.loc	7 144 23
	c_eq_s	$f9, $zero
	bc1f	.trax_main.286
	.loc	7 133 26
	mul_s	$f14, $17, $f8
.trax_main.285:
	mul_s	$8, $17, $f22
	mul_s	$20, $17, $23
	mul_s	$22, $17, $f3
	.loc	7 134 27
	sub_s	$26, $f14, $f8
	sub_s	$f6, $8, $f22
	sub_s	$fp, $20, $23
	sub_s	$f20, $22, $f3
	sub_s	$f9, $f14, $26
	sub_s	$8, $8, $f6
	sub_s	$20, $20, $fp
	sub_s	$f27, $22, $f20
	.loc	7 135 20
	sub_s	$22, $f8, $f9
	.loc	7 136 34
	mul_s	$f6, $f9, $8
	.loc	7 135 20
	sub_s	$fp, $23, $20
	.loc	7 136 34
	mul_s	$26, $20, $f27
	sub_s	$f20, $f22, $8
	sub_s	$16, $16, $f6
	.loc	7 136 45
	mul_s	$8, $22, $8
	sub_s	$f14, $f3, $f27
	.loc	7 136 34
	sub_s	$f17, $f17, $26
	.loc	7 136 45
	mul_s	$f6, $fp, $f27
	sub_s	$8, $16, $8
	.loc	7 136 56
	mul_s	$26, $f9, $f20
	.loc	7 136 45
	sub_s	$f9, $f17, $f6
	.loc	7 136 56
	mul_s	$f17, $20, $f14
	.loc	7 136 17
	mul_s	$f6, $22, $f20
	.loc	7 136 56
	sub_s	$8, $8, $26
	.loc	7 136 17
	mul_s	$f14, $fp, $f14
	.loc	7 136 56
	sub_s	$f17, $f9, $f17
	sub_s	$f9, $f6, $8
	sub_s	$f14, $f14, $f17
	.loc	7 145 60
	sub_s	$f9, $f9, $f14
.trax_main.286:
	.loc	7 143 19
	mul_s	$16, $19, $23
	.loc	7 143 27
	mul_s	$f17, $18, $f8
	sub_s	$20, $16, $f17
	.loc	7 144 23
	c_eq_s	$20, $zero
	bc1f	.trax_main.289.d
	.loc	7 204 14
	c_olt_s	$f21, $zero
.trax_main.288:
	mul_s	$f14, $17, $19
	mul_s	$8, $17, $23
	mul_s	$22, $17, $18
	mul_s	$fp, $17, $f8
	sub_s	$26, $f14, $19
	sub_s	$f6, $8, $23
	sub_s	$f20, $22, $18
	sub_s	$f27, $fp, $f8
	sub_s	$20, $f14, $26
	sub_s	$8, $8, $f6
	sub_s	$22, $22, $f20
	sub_s	$f14, $fp, $f27
	sub_s	$fp, $19, $20
	.loc	7 136 34
	mul_s	$26, $20, $8
	sub_s	$f20, $18, $22
	mul_s	$f6, $22, $f14
	sub_s	$f27, $23, $8
	sub_s	$26, $16, $26
	.loc	7 136 45
	mul_s	$16, $fp, $8
	sub_s	$8, $f8, $f14
	.loc	7 136 34
	sub_s	$f17, $f17, $f6
	.loc	7 136 45
	mul_s	$f14, $f20, $f14
	sub_s	$26, $26, $16
	.loc	7 136 56
	mul_s	$f6, $20, $f27
	.loc	7 136 45
	sub_s	$f14, $f17, $f14
	.loc	7 136 56
	mul_s	$16, $22, $8
	.loc	7 136 17
	mul_s	$f17, $fp, $f27
	.loc	7 136 56
	sub_s	$26, $26, $f6
	.loc	7 136 17
	mul_s	$8, $f20, $8
	.loc	7 136 56
	sub_s	$f14, $f14, $16
	sub_s	$f17, $f17, $26
	sub_s	$f14, $8, $f14
	.loc	7 145 60
	sub_s	$20, $f17, $f14
.trax_main.289:
	.loc	7 204 14
	c_olt_s	$f21, $zero
.trax_main.289.d:
	bc1t	.trax_main.296.d
	.loc	7 204 52
	c_olt_s	$zero, $f21
.trax_main.291:
	.loc	7 204 26
	c_olt_s	$f9, $zero
	bc1t	.trax_main.296.d
	.loc	7 204 52
	c_olt_s	$zero, $f21
.trax_main.293:
	.loc	7 204 38
	c_olt_s	$20, $zero
	bc1f	.trax_main.303.d
	.loc	7 206 21
	add_s	$8, $f21, $f9
.trax_main.296:
	.loc	7 204 52
	c_olt_s	$zero, $f21
.trax_main.296.d:
	bc1f	.trax_main.298.d
	.loc	7 204 64
	c_olt_s	$zero, $f9
.trax_main.297:
	lw	$11, 52($sp)
	lw	$f3, 60($sp)
	.loc	7 204 52
	j	.trax_main.320
	lw	$f17, 56($sp)
.trax_main.298:
	.loc	7 204 64
	c_olt_s	$zero, $f9
.trax_main.298.d:
	bc1f	.trax_main.300.d
	.loc	7 204 76
	c_olt_s	$zero, $20
.trax_main.299:
	lw	$11, 52($sp)
	lw	$f3, 60($sp)
	.loc	7 204 64
	j	.trax_main.320
	lw	$f17, 56($sp)
.trax_main.300:
	.loc	7 204 76
	c_olt_s	$zero, $20
.trax_main.300.d:
	bc1f	.trax_main.303.d
	.loc	7 206 21
	add_s	$8, $f21, $f9
.trax_main.301:
	lw	$11, 52($sp)
	lw	$f3, 60($sp)
	.loc	7 204 76
	j	.trax_main.320
	lw	$f17, 56($sp)
.trax_main.303:
	.loc	7 206 21
	add_s	$8, $f21, $f9
.trax_main.303.d:
	.loc	7 206 25
	add_s	$f17, $8, $20
	.loc	7 207 17
	and_m	$8, $f17, $f16
	.loc	7 207 24
	c_olt_s	$zero, $8
	bc1t	.trax_main.305.d
	mul_s	$8, $f5, $11
.trax_main.304:
	lw	$11, 52($sp)
	lw	$f3, 60($sp)
	j	.trax_main.320
	lw	$f17, 56($sp)
.trax_main.305:
	mul_s	$8, $f5, $11
.trax_main.305.d:
	mul_s	$26, $f5, $f7
	mul_s	$8, $f21, $8
	mul_s	$26, $f9, $26
	mul_s	$f6, $f5, $f4
	add_s	$8, $8, $26
	mul_s	$26, $20, $f6
	.loc	7 211 22
	c_olt_s	$f17, $zero
	bc1f	.trax_main.308
	add_s	$16, $8, $26
.trax_main.306:
	.loc	7 211 30
	neg_s	$16, $16
.trax_main.308:
	.loc	7 212 22
	c_olt_s	$f17, $zero
	bc1f	.trax_main.311
	move	$f6, $f17
.trax_main.310:
	.loc	7 212 30
	neg_s	$f6, $f17
.trax_main.311:
	mul_s	$8, $zero, $f6
	.loc	7 213 23
	c_olt_s	$8, $16
	bc1t	.trax_main.313.d
	.loc	7 213 42
	mul_s	$8, $f31, $f6
.trax_main.312:
	lw	$11, 52($sp)
	lw	$f3, 60($sp)
	.loc	7 213 23
	j	.trax_main.320
	lw	$f17, 56($sp)
.trax_main.313:
	.loc	7 213 42
	mul_s	$8, $f31, $f6
.trax_main.313.d:
	c_ole_s	$16, $8
	bc1t	.trax_main.315.d
	mul_s	$16, $f5, $11
.trax_main.314:
	lw	$11, 52($sp)
	lw	$f3, 60($sp)
	j	.trax_main.320
	lw	$f17, 56($sp)
.trax_main.315:
	mul_s	$16, $f5, $11
.trax_main.315.d:
	mul_s	$f7, $f5, $f7
	mul_s	$11, $f5, $f4
	.loc	7 219 38
	and_m	$8, $16, $f16
	.loc	7 219 49
	and_m	$26, $f7, $f16
	.loc	7 221 38
	and_m	$f14, $23, $f16
	.loc	7 221 49
	and_m	$f6, $18, $f16
	.loc	7 219 49
	FPMAX	$8, $8, $26
	.loc	7 219 61
	and_m	$f4, $11, $f16
	.loc	7 221 49
	FPMAX	$f14, $f14, $f6
	.loc	7 221 61
	and_m	$26, $f22, $f16
	.loc	7 219 61
	FPMAX	$f4, $8, $f4
	.loc	7 220 38
	and_m	$8, $f8, $f16
	.loc	7 220 49
	and_m	$f6, $19, $f16
	.loc	7 221 61
	FPMAX	$18, $f14, $26
	.loc	7 220 49
	FPMAX	$8, $8, $f6
	.loc	7 220 61
	and_m	$26, $f3, $f16
	.loc	7 224 49
	add_s	$f6, $18, $f4
	.loc	7 220 61
	FPMAX	$8, $8, $26
	lw	$f3, 60($sp)
	mul_s	$26, $f3, $8
	mul_s	$f6, $f23, $f6
	.loc	7 223 49
	add_s	$f14, $8, $f4
	FPINV	$f8, $f17
	.loc	7 225 56
	mul_s	$26, $26, $18
	.loc	7 225 75
	mul_s	$8, $f6, $8
	mul_s	$f6, $f23, $f14
	add_s	$8, $26, $8
	.loc	7 225 94
	mul_s	$26, $f6, $18
	.loc	7 226 37
	and_m	$f6, $f21, $f16
	.loc	7 226 47
	and_m	$f14, $f9, $f16
	FPMAX	$f6, $f6, $f14
	.loc	7 226 58
	and_m	$f14, $20, $f16
	.loc	7 225 94
	add_s	$26, $8, $26
	.loc	7 226 58
	FPMAX	$8, $f6, $f14
	mul_s	$f6, $f19, $8
	lw	$f17, 56($sp)
	mul_s	$f14, $f17, $26
	.loc	7 227 55
	mul_s	$26, $f6, $f4
	.loc	7 227 74
	mul_s	$f6, $f14, $f4
	mul_s	$f4, $f19, $f4
	mul_s	$f14, $f21, $16
	mul_s	$f7, $f9, $f7
	add_s	$26, $26, $f6
	.loc	7 227 93
	mul_s	$8, $f4, $8
	add_s	$f14, $f14, $f7
	mul_s	$11, $20, $11
	add_s	$8, $26, $8
	add_s	$f14, $f14, $11
	lw	$11, 52($sp)
	mul_s	$8, $11, $8
	.loc	7 227 108
	and_m	$f4, $f8, $f16
	.loc	7 216 26
	mul_s	$26, $f14, $f8
	.loc	7 227 108
	mul_s	$8, $8, $f4
	.loc	7 228 19
	c_olt_s	$8, $26
	bc1f	.trax_main.320
	.loc	6 10 25
	c_olt_s	$26, $f2
.trax_main.317:
	bc1f	.trax_main.320.d
	addiu	$f13, $f13, 1
.trax_main.318:
	lw	$8, 48($sp)
	lw	$f6, 8($sp)
	j	.trax_main.326
	lw	$f9, 44($sp)
.trax_main.320:
	addiu	$f13, $f13, 1
.trax_main.320.d:
	.loc	8 103 33
	beq	$f13, $7, .trax_main.323
	addiu	$f12, $f12, 11
.trax_main.321:
	sw	$11, 52($sp)
	sw	$f17, 56($sp)
	j	.trax_main.278
	sw	$f3, 60($sp)
.trax_main.323:
	.loc	8 108 19
	bnez	$f11, .trax_main.325.d
	sll	$26, $f11, 2
.trax_main.324:
	lw	$8, 44($sp)
	lw	$f6, 8($sp)
	j	.trax_main.326
	lw	$f9, 44($sp)
.trax_main.325:
	sll	$26, $f11, 2
.trax_main.325.d:
	addu	$26, $f10, $26
	.loc	8 110 22
	lw	$f12, -4($26)
	addiu	$f11, $f11, -1
	sw	$11, 52($sp)
	sw	$f17, 56($sp)
	j	.trax_main.266
	sw	$f3, 60($sp)
.trax_main.326:
	lw	$f9, 44($sp)
	movn	$f6, $f9, $8
.trax_main.327:
	.loc	7 70 54
	LOAD	$12, $f26, 10
	lw	$f12, 32($sp)
	mul_s	$8, $f12, $f6
	lw	$7, 40($sp)
	mul	$13, $12, $7
	lw	$12, 36($sp)
	.loc	3 28 90
	addu	$f18, $12, $13
	.loc	4 53 63
	LOAD	$13, $f18, 4
	.loc	4 53 79
	LOAD	$14, $f18, 5
	.loc	4 53 95
	LOAD	$24, $f18, 6
	lw	$f11, 28($sp)
	add_s	$8, $f11, $8
	.loc	4 25 78
	mul_s	$25, $13, $8
	.loc	4 25 87
	mul_s	$13, $14, $8
	.loc	4 25 96
	mul_s	$8, $24, $8
	lw	$23, 16($sp)
.trax_main.328:
	lw	$23, 16($sp)
	FPMIN	$14, $25, $23
	lw	$f8, 0($sp)
	lw	$20, 24($sp)
	mul	$25, $f8, $20
	FPMAX	$14, $14, $zero
	lw	$24, 20($sp)
	.loc	4 58 22
	addu	$f14, $24, $25
	FPMIN	$13, $13, $23
	.loc	4 59 20
	STORE	$f14, $14, 0
	FPMAX	$13, $13, $zero
	FPMIN	$8, $8, $23
	.loc	4 60 20
	STORE	$f14, $13, 1
	FPMAX	$8, $8, $zero
	.loc	4 61 20
	STORE	$f14, $8, 2
	.loc	1 15 69
	ATOMIC_INC	$f8, $zero
	lw	$18, 12($sp)
	.loc	1 15 47
	slt	$8, $f8, $18
	beqz	$8, .trax_main.331
	sw	$f8, 0($sp)
.trax_main.329:
	lw	$f8, 0($sp)
	lw	$f13, 188($sp)
	sw	$18, 12($sp)
	sw	$24, 20($sp)
	sw	$f11, 28($sp)
	sw	$f12, 32($sp)
	sw	$12, 36($sp)
	sw	$7, 40($sp)
	sw	$11, 52($sp)
	sw	$f17, 56($sp)
	sw	$f3, 60($sp)
	j	.trax_main.3
	sw	$21, 92($sp)
.trax_main.331:
	jr	$ra
	addiu	$sp, $sp, 960
.TRaX_INIT:
