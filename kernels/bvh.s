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
	addiu	$sp, $sp, -976
	.loc	1 15 30
	ATOMIC_INC	$f6, $zero
	sw	$f6, 0($sp)
	.loc	2 91 50
	LOAD	$10, $zero, 10
	.loc	3 32 67
	LOAD	$9, $zero, 11
	.loc	2 92 49
	LOAD	$8, $zero, 12
	.loc	2 84 48
	LOAD	$f5, $zero, 1
	.loc	4 53 63
	LOAD	$2, $10, 0
	.loc	4 53 79
	LOAD	$5, $10, 1
	.loc	4 53 95
	LOAD	$7, $10, 2
	.loc	2 85 48
	LOAD	$26, $zero, 4
	.loc	5 31 26
	sub_s	$25, $2, $2
	.loc	5 31 48
	sub_s	$27, $5, $5
	.loc	4 53 63
	LOAD	$11, $10, 12
	sw	$11, 192($sp)
	LOAD	$12, $10, 15
	sw	$12, 196($sp)
	.loc	2 86 53
	LOAD	$13, $zero, 2
	sw	$13, 200($sp)
	.loc	4 53 63
	LOAD	$14, $10, 18
	sw	$14, 180($sp)
	.loc	2 87 53
	LOAD	$15, $zero, 5
	sw	$15, 184($sp)
	.loc	4 53 79
	LOAD	$11, $10, 13
	sw	$11, 172($sp)
	LOAD	$13, $10, 16
	sw	$13, 176($sp)
	LOAD	$13, $10, 19
	sw	$13, 168($sp)
	.loc	4 53 95
	LOAD	$11, $10, 14
	sw	$11, 160($sp)
	LOAD	$f0, $10, 17
	sw	$f0, 164($sp)
	LOAD	$11, $10, 20
	sw	$11, 156($sp)
	.loc	5 31 48
	add_s	$f0, $25, $27
	.loc	5 31 70
	sub_s	$f2, $7, $7
	.loc	2 89 47
	LOAD	$3, $zero, 8
	.loc	4 53 63
	LOAD	$f15, $9, 0
	sw	$f15, 128($sp)
	.loc	4 53 79
	LOAD	$f17, $9, 1
	sw	$f17, 132($sp)
	.loc	4 53 95
	LOAD	$f23, $9, 2
	sw	$f23, 136($sp)
	.loc	4 53 63
	LOAD	$f1, $8, 0
	sw	$f1, 96($sp)
	.loc	4 53 79
	LOAD	$f8, $8, 1
	sw	$f8, 92($sp)
	.loc	4 53 95
	LOAD	$f10, $8, 2
	sw	$f10, 88($sp)
	.loc	2 90 53
	LOAD	$6, $zero, 9
	sw	$6, 32($sp)
	.loc	2 88 55
	LOAD	$11, $zero, 7
	sw	$11, 16($sp)
	LOADIMM	$f3, 2139095040
	.loc	6 10 25
	LOADIMM	$23, 1
	sw	$23, 60($sp)
	.loc	1 15 47
	mul	$f20, $f5, $26
	sw	$f5, 204($sp)
	.loc	5 31 70
	add_s	$f11, $f0, $f2
	sw	$f11, 152($sp)
	.loc	5 44 36
	c_ole_s	$zero, $f3
	LOADIMM	$20, 1065353216
	sw	$20, 12($sp)
	LOADIMM	$f18, 3
	sw	$f18, 20($sp)
	LOADIMM	$f9, 1045220557
	sw	$f9, 24($sp)
	LOADIMM	$f10, 1061997773
	sw	$f10, 28($sp)
	LOADIMM	$8, 25
	sw	$8, 36($sp)
	LOADIMM	$f19, 0
	sw	$f19, 40($sp)
	LOADIMM	$f12, 1065353219
	.loc	7 227 108
	LOADIMM	$f16, 2147483647
	LOADIMM	$16, 1077936128
	sw	$16, 64($sp)
	LOADIMM	$f19, 876609538
	LOADIMM	$f14, 1073741824
	sw	$f14, 68($sp)
	LOADIMM	$f25, 882900995
	LOADIMM	$f31, 872415233
	sw	$f31, 72($sp)
	LOADIMM	$17, 11
	LOADIMM	$18, 1166018560
	LOADIMM	$f28, 4
	sw	$f28, 76($sp)
	LOADIMM	$19, 5
	sw	$19, 80($sp)
	.loc	1 15 47
	slt	$8, $f6, $f20
	sw	$f20, 8($sp)
	LOADIMM	$fp, 2
	sw	$fp, 84($sp)
	LOADIMM	$20, 528482304
	sw	$20, 100($sp)
	LOADIMM	$f4, 864026625
	sw	$f4, 104($sp)
	LOADIMM	$21, 1602224128
	sw	$21, 108($sp)
	.loc	3 47 13
	LOADIMM	$22, 226492416
	sw	$22, 112($sp)
	.loc	3 45 13
	LOADIMM	$f7, 16777216
	sw	$f7, 116($sp)
	LOADIMM	$9, 887095302
	sw	$9, 120($sp)
	LOADIMM	$f22, 1056964608
	sw	$f22, 188($sp)
	move	$10, $23
	.loc	5 44 36
	movf	$10, $zero, $fcc0
	sw	$10, 148($sp)
	.loc	6 27 14
	negu	$f21, $23
	.loc	1 15 47
	beqz	$8, .trax_main.253
	sw	$f21, 144($sp)
.trax_main.1:
	lw	$f5, 204($sp)
	lw	$f6, 0($sp)
.trax_main.3:
	.loc	1 16 23
	div	$zero, $f6, $f5
	sw	$f5, 204($sp)
	mfhi	$8
	.loc	6 53 24
	cvt_s_w	$8, $8
	.loc	1 16 39
	mflo	$9
	lw	$f22, 188($sp)
	add_s	$8, $8, $f22
	.loc	6 54 24
	cvt_s_w	$9, $9
	lw	$f14, 68($sp)
	mul_s	$8, $8, $f14
	add_s	$9, $9, $f22
	lw	$13, 200($sp)
	.loc	6 53 43
	mul_s	$8, $8, $13
	mul_s	$9, $9, $f14
	lw	$20, 12($sp)
	sub_s	$8, $8, $20
	lw	$15, 184($sp)
	.loc	6 54 43
	mul_s	$9, $9, $15
	lw	$12, 196($sp)
	.loc	4 25 78
	mul_s	$11, $12, $8
	sub_s	$10, $9, $20
	lw	$13, 176($sp)
	.loc	4 25 87
	mul_s	$12, $13, $8
	lw	$f17, 192($sp)
	.loc	4 22 82
	add_s	$9, $f17, $11
	lw	$14, 180($sp)
	.loc	4 25 78
	mul_s	$11, $14, $10
	lw	$26, 172($sp)
	.loc	4 22 93
	add_s	$12, $26, $12
	lw	$14, 168($sp)
	.loc	4 25 87
	mul_s	$13, $14, $10
	lw	$f0, 164($sp)
	.loc	4 25 96
	mul_s	$14, $f0, $8
	.loc	4 22 82
	add_s	$8, $9, $11
	.loc	4 22 93
	add_s	$9, $12, $13
	lw	$27, 160($sp)
	.loc	4 22 104
	add_s	$11, $27, $14
	lw	$13, 156($sp)
	.loc	4 25 96
	mul_s	$12, $13, $10
	.loc	4 27 73
	mul_s	$10, $8, $8
	.loc	4 27 85
	mul_s	$13, $9, $9
	.loc	4 22 104
	add_s	$f2, $11, $12
	.loc	4 27 85
	add_s	$10, $10, $13
	.loc	4 27 97
	mul_s	$11, $f2, $f2
	add_s	$10, $10, $11
	FPINVSQRT	$f7, $10
	.loc	4 25 78
	mul_s	$f13, $8, $f7
	.loc	4 25 87
	mul_s	$f15, $9, $f7
	.loc	7 94 22
	and_m	$6, $f13, $f16
	.loc	7 94 43
	and_m	$f27, $f15, $f16
	.loc	7 95 18
	c_ole_s	$f27, $6
	bc1t	.trax_main.5
	nop
.trax_main.4:
	j	.trax_main.8
	sw	$f27, 4($sp)
.trax_main.5:
	.loc	4 25 96
	mul_s	$8, $f2, $f7
	.loc	7 94 64
	and_m	$8, $8, $f16
	.loc	7 95 30
	c_ole_s	$8, $6
	bc1f	.trax_main.8
	sw	$f27, 4($sp)
.trax_main.6:
	j	.trax_main.9
	lw	$11, 40($sp)
.trax_main.8:
	mul_s	$8, $f2, $f7
	and_m	$8, $8, $f16
	lw	$f27, 4($sp)
	c_ole_s	$8, $f27
	lw	$23, 60($sp)
	lw	$fp, 84($sp)
	move	$11, $fp
	movt	$11, $23, $fcc0
.trax_main.9:
	.loc	7 89 64
	beqz	$11, .trax_main.12
	move	$8, $f13
.trax_main.11:
	mul_s	$8, $f2, $f7
	xori	$10, $11, 1
	movz	$8, $f15, $10
.trax_main.12:
	addiu	$9, $11, 1
	xori	$12, $11, 2
	lw	$10, 40($sp)
	movz	$9, $10, $12
	addiu	$12, $9, 1
	xori	$13, $9, 2
	movz	$12, $10, $13
	c_olt_s	$8, $zero
	move	$1, $9
	movt	$1, $12, $fcc0
	beqz	$1, .trax_main.15
	move	$27, $f13
.trax_main.14:
	mul_s	$27, $f2, $f7
	xori	$25, $1, 1
	movz	$27, $f15, $25
.trax_main.15:
	c_olt_s	$8, $zero
	movt	$12, $9, $fcc0
	beqz	$12, .trax_main.18
	move	$f0, $f13
.trax_main.17:
	mul_s	$f0, $f2, $f7
	xori	$4, $12, 1
	movz	$f0, $f15, $4
.trax_main.18:
	.loc	5 31 92
	sub_s	$f1, $f13, $f13
	.loc	5 31 114
	sub_s	$4, $f15, $f15
	lw	$f11, 152($sp)
	.loc	5 31 92
	add_s	$f1, $f11, $f1
	mul_s	$10, $f2, $f7
	.loc	5 31 114
	add_s	$25, $f1, $4
	.loc	5 31 136
	sub_s	$4, $10, $10
	add_s	$26, $25, $4
	.loc	5 32 17
	c_eq_s	$26, $zero
	bc1t	.trax_main.20
	nop
.trax_main.19:
	lw	$9, 148($sp)
	lw	$f11, 40($sp)
	lw	$f18, 40($sp)
	j	.trax_main.21
	sw	$6, 124($sp)
.trax_main.20:
	lw	$f27, 4($sp)
	.loc	5 32 48
	add_s	$4, $6, $f27
	sw	$6, 124($sp)
	and_m	$6, $10, $f16
	.loc	5 32 65
	add_s	$4, $4, $6
	c_olt_s	$zero, $4
	lw	$23, 60($sp)
	move	$f18, $23
	movf	$f18, $zero, $fcc0
	lw	$9, 148($sp)
	lw	$f11, 40($sp)
.trax_main.21:
	lw	$f11, 40($sp)
	move	$4, $9
	movz	$4, $f11, $f18
	.loc	8 30 34
	bnez	$4, .trax_main.23
	sw	$9, 148($sp)
.trax_main.22:
	move	$f23, $f3
	j	.trax_main.84
	lw	$f24, 144($sp)
.trax_main.23:
	FPINV	$13, $10
	FPINV	$14, $f15
	FPINV	$15, $f13
	c_olt_s	$13, $zero
	lw	$9, 40($sp)
	lw	$f18, 20($sp)
	move	$24, $9
	movt	$24, $f18, $fcc0
	c_olt_s	$14, $zero
	move	$25, $9
	movt	$25, $f18, $fcc0
	c_olt_s	$15, $zero
	move	$26, $9
	movt	$26, $f18, $fcc0
	subu	$f2, $f18, $26
	lw	$f28, 76($sp)
	sw	$f2, 140($sp)
	subu	$f2, $f28, $25
	lw	$f1, 140($sp)
	.loc	5 71 75
	addu	$4, $3, $f1
	lw	$19, 80($sp)
	subu	$f8, $19, $24
	.loc	5 72 79
	addu	$f1, $3, $f2
	.loc	5 71 75
	LOAD	$4, $4, 0
	.loc	5 71 29
	addu	$f5, $3, $26
	.loc	5 73 79
	addu	$f4, $3, $f8
	.loc	5 72 79
	LOAD	$f1, $f1, 0
	addu	$f11, $3, $25
	.loc	5 71 29
	LOAD	$f9, $f5, 0
	.loc	5 73 79
	LOAD	$f4, $f4, 0
	addu	$f17, $3, $24
	.loc	5 72 34
	LOAD	$f14, $f11, 1
	.loc	5 73 34
	LOAD	$f18, $f17, 2
	.loc	5 71 81
	sub_s	$4, $4, $2
	.loc	5 72 85
	sub_s	$f5, $f1, $5
	.loc	5 71 35
	sub_s	$f1, $f9, $2
	.loc	5 73 85
	sub_s	$f7, $f4, $7
	.loc	5 71 92
	mul_s	$f4, $4, $15
	.loc	5 72 39
	sub_s	$4, $f14, $5
	.loc	5 72 96
	mul_s	$f5, $f5, $14
	.loc	5 73 39
	sub_s	$9, $f18, $7
	.loc	5 71 46
	mul_s	$f1, $f1, $15
	.loc	5 73 96
	mul_s	$f14, $f7, $13
	mul_s	$f4, $f4, $f12
	.loc	5 72 50
	mul_s	$4, $4, $14
	mul_s	$f5, $f5, $f12
	.loc	5 73 50
	mul_s	$9, $9, $13
	FPMAX	$6, $f1, $zero
	mul_s	$f6, $f14, $f12
	FPMIN	$f9, $f4, $f3
	.loc	5 75 36
	FPMAX	$4, $4, $6
	.loc	5 76 36
	FPMIN	$f9, $f5, $f9
	.loc	5 75 36
	FPMAX	$f7, $9, $4
	.loc	5 76 36
	FPMIN	$f9, $f6, $f9
	.loc	5 87 12
	c_ole_s	$f7, $f9
	bc1t	.trax_main.25
	move	$f23, $f3
.trax_main.24:
	j	.trax_main.84
	lw	$f24, 144($sp)
.trax_main.25:
	.loc	6 10 25
	c_ole_s	$f3, $f7
	bc1f	.trax_main.27
	move	$f23, $f3
.trax_main.26:
	j	.trax_main.84
	lw	$f24, 144($sp)
.trax_main.27:
	.loc	9 48 16
	div_s	$27, $27, $8
	div_s	$f0, $f0, $8
	FPINV	$4, $8
	xori	$f18, $1, 1
	xori	$f14, $11, 1
	xori	$8, $12, 1
	move	$f1, $7
	movz	$f1, $5, $f18
	move	$f9, $7
	movz	$f9, $5, $f14
	move	$f10, $7
	movz	$f10, $5, $8
	movz	$f1, $2, $1
	movz	$f9, $2, $11
	movz	$f10, $2, $12
	.loc	8 42 57
	addiu	$f11, $sp, 208
	.loc	8 43 47
	addiu	$f21, $sp, 464
	lw	$8, 40($sp)
	move	$f23, $f3
	lw	$f24, 144($sp)
	lw	$f29, 40($sp)
.trax_main.28:
	sll	$8, $8, 3
	.loc	8 33 30
	addu	$f14, $3, $8
	.loc	8 34 27
	LOAD	$8, $f14, 6
	.loc	8 36 21
	bgez	$8, .trax_main.39
	nop
.trax_main.29:
	LOAD	$8, $f14, 7
	sll	$f17, $8, 3
	.loc	8 37 52
	addu	$f4, $3, $f17
	lw	$f5, 140($sp)
	.loc	5 71 75
	addu	$f6, $f4, $f5
	.loc	5 72 79
	addu	$f5, $f4, $f2
	.loc	5 71 75
	LOAD	$f7, $f6, 0
	.loc	5 71 29
	addu	$9, $f4, $26
	.loc	5 73 79
	addu	$19, $f4, $f8
	.loc	5 72 79
	LOAD	$f14, $f5, 0
	addu	$fp, $f4, $25
	.loc	5 71 29
	LOAD	$16, $9, 0
	.loc	5 73 79
	LOAD	$20, $19, 0
	addu	$f20, $f4, $24
	.loc	5 72 34
	LOAD	$f18, $fp, 1
	.loc	5 73 34
	LOAD	$f4, $f20, 2
	.loc	5 71 81
	sub_s	$f7, $f7, $2
	.loc	5 72 85
	sub_s	$22, $f14, $5
	.loc	5 71 35
	sub_s	$f14, $16, $2
	.loc	5 73 85
	sub_s	$16, $20, $7
	.loc	5 71 92
	mul_s	$21, $f7, $15
	.loc	5 72 39
	sub_s	$f7, $f18, $5
	.loc	5 72 96
	mul_s	$20, $22, $14
	.loc	5 73 39
	sub_s	$f4, $f4, $7
	.loc	5 71 46
	mul_s	$f14, $f14, $15
	.loc	5 73 96
	mul_s	$f18, $16, $13
	mul_s	$16, $21, $f12
	.loc	5 72 50
	mul_s	$f7, $f7, $14
	mul_s	$20, $20, $f12
	.loc	5 73 50
	mul_s	$f4, $f4, $13
	FPMAX	$6, $f14, $zero
	mul_s	$f14, $f18, $f12
	.loc	5 76 36
	FPMIN	$f18, $16, $f23
	.loc	5 75 36
	FPMAX	$6, $f7, $6
	.loc	5 76 36
	FPMIN	$f18, $20, $f18
	.loc	5 75 36
	FPMAX	$f7, $f4, $6
	.loc	5 76 36
	FPMIN	$f18, $f14, $f18
	c_ole_s	$f7, $f18
	movf	$f7, $f3, $fcc0
	.loc	6 10 25
	c_olt_s	$f7, $f3
	bc1f	.trax_main.34.d
	c_olt_s	$f7, $f3
.trax_main.31:
	.loc	5 71 75
	LOAD	$21, $f6, 8
	.loc	5 72 79
	LOAD	$20, $f5, 8
	.loc	5 71 29
	LOAD	$f18, $9, 8
	.loc	5 73 79
	LOAD	$16, $19, 8
	.loc	5 72 34
	LOAD	$f14, $fp, 9
	.loc	5 73 34
	LOAD	$f4, $f20, 10
	.loc	5 71 81
	sub_s	$f17, $21, $2
	.loc	5 72 85
	sub_s	$20, $20, $5
	.loc	5 71 35
	sub_s	$f18, $f18, $2
	.loc	5 73 85
	sub_s	$16, $16, $7
	.loc	5 71 92
	mul_s	$22, $f17, $15
	.loc	5 72 39
	sub_s	$f14, $f14, $5
	.loc	5 72 96
	mul_s	$21, $20, $14
	.loc	5 73 39
	sub_s	$f4, $f4, $7
	.loc	5 71 46
	mul_s	$f18, $f18, $15
	.loc	5 73 96
	mul_s	$20, $16, $13
	mul_s	$16, $22, $f12
	.loc	5 72 50
	mul_s	$f14, $f14, $14
	mul_s	$21, $21, $f12
	.loc	5 73 50
	mul_s	$f4, $f4, $13
	FPMAX	$6, $f18, $zero
	mul_s	$f18, $20, $f12
	.loc	5 76 36
	FPMIN	$f17, $16, $f23
	.loc	5 75 36
	FPMAX	$6, $f14, $6
	.loc	5 76 36
	FPMIN	$f14, $21, $f17
	.loc	5 75 36
	FPMAX	$16, $f4, $6
	.loc	5 76 36
	FPMIN	$6, $f18, $f14
	c_ole_s	$16, $6
	movf	$16, $f3, $fcc0
	.loc	6 10 25
	c_olt_s	$16, $f3
	bc1f	.trax_main.34
	addiu	$f18, $8, 1
.trax_main.33:
	c_ole_s	$f7, $16
	sll	$9, $f29, 2
	move	$6, $8
	movt	$6, $f18, $fcc0
	.loc	8 42 28
	addu	$f4, $f11, $9
	sw	$6, 0($f4)
	movt	$f7, $16, $fcc0
	.loc	8 43 25
	addu	$9, $f21, $9
	sw	$f7, 0($9)
	movt	$f18, $8, $fcc0
	addiu	$f29, $f29, 1
	.loc	8 45 24
	j	.trax_main.28
	move	$8, $f18
.trax_main.34:
	.loc	6 10 25
	c_olt_s	$f7, $f3
.trax_main.34.d:
	bc1t	.trax_main.28
	nop
.trax_main.36:
	LOAD	$f6, $f6, 8
	LOAD	$f14, $f5, 8
	LOAD	$f5, $9, 8
	LOAD	$f18, $19, 8
	LOAD	$f4, $fp, 9
	LOAD	$9, $f20, 10
	sub_s	$f17, $f6, $2
	sub_s	$f7, $f14, $5
	sub_s	$f5, $f5, $2
	sub_s	$f6, $f18, $7
	mul_s	$f14, $f17, $15
	sub_s	$f4, $f4, $5
	mul_s	$f18, $f7, $14
	sub_s	$9, $9, $7
	mul_s	$f5, $f5, $15
	mul_s	$f6, $f6, $13
	mul_s	$f7, $f14, $f12
	mul_s	$f4, $f4, $14
	mul_s	$f18, $f18, $f12
	mul_s	$9, $9, $13
	FPMAX	$6, $f5, $zero
	mul_s	$f5, $f6, $f12
	FPMIN	$f6, $f7, $f23
	FPMAX	$6, $f4, $6
	FPMIN	$f4, $f18, $f6
	FPMAX	$f18, $9, $6
	FPMIN	$9, $f5, $f4
	c_ole_s	$f18, $9
	movf	$f18, $f3, $fcc0
	c_olt_s	$f18, $f3
	bc1t	.trax_main.28
	addiu	$8, $8, 1
	j	.trax_main.79
	nop
.trax_main.39:
	.loc	7 262 25
	blez	$8, .trax_main.79
	.loc	8 35 27
	LOAD	$f5, $f14, 7
.trax_main.40:
	lw	$19, 40($sp)
	move	$f20, $f5
	move	$f22, $f5
	move	$f28, $f5
	move	$f30, $f5
.trax_main.42:
	.loc	7 184 50
	addu	$f14, $f28, $11
	.loc	7 187 63
	LOAD	$9, $f14, 6
	.loc	7 186 63
	LOAD	$f18, $f14, 3
	.loc	7 184 18
	addu	$f14, $f28, $1
	.loc	7 184 34
	addu	$f17, $f28, $12
	.loc	7 187 23
	LOAD	$f6, $f14, 6
	.loc	7 186 43
	LOAD	$f7, $f17, 3
	.loc	7 187 43
	LOAD	$f4, $f17, 6
	.loc	7 186 23
	LOAD	$f14, $f14, 3
	.loc	7 197 58
	sub_s	$16, $9, $f9
	.loc	7 196 58
	sub_s	$f18, $f18, $f9
	.loc	7 197 22
	sub_s	$9, $f6, $f1
	.loc	7 200 29
	mul_s	$f6, $27, $16
	.loc	7 196 40
	sub_s	$f7, $f7, $f10
	.loc	7 199 51
	mul_s	$22, $f0, $f18
	.loc	7 197 40
	sub_s	$f4, $f4, $f10
	.loc	7 200 51
	mul_s	$20, $f0, $16
	.loc	7 196 22
	sub_s	$f14, $f14, $f1
	.loc	7 199 29
	mul_s	$21, $27, $f18
	.loc	7 200 29
	sub_s	$16, $9, $f6
	.loc	7 199 51
	sub_s	$f18, $f7, $22
	.loc	7 200 51
	sub_s	$20, $f4, $20
	.loc	7 199 29
	sub_s	$f6, $f14, $21
	.loc	7 143 19
	mul_s	$9, $16, $f18
	.loc	7 143 27
	mul_s	$f7, $20, $f6
	sub_s	$fp, $9, $f7
	.loc	7 144 23
	c_eq_s	$fp, $zero
	bc1f	.trax_main.45
	mul_s	$f4, $18, $16
.trax_main.44:
	mul_s	$f14, $18, $f18
	mul_s	$22, $18, $20
	mul_s	$23, $18, $f6
	.loc	7 134 27
	sub_s	$f26, $f4, $16
	.loc	7 134 47
	sub_s	$f31, $f14, $f18
	.loc	7 134 27
	sub_s	$f17, $22, $20
	.loc	7 134 47
	sub_s	$f27, $23, $f6
	.loc	7 134 27
	sub_s	$21, $f4, $f26
	.loc	7 134 47
	sub_s	$fp, $f14, $f31
	.loc	7 134 27
	sub_s	$22, $22, $f17
	.loc	7 134 47
	sub_s	$f14, $23, $f27
	.loc	7 135 20
	sub_s	$f26, $16, $21
	.loc	7 136 34
	mul_s	$f31, $21, $fp
	.loc	7 135 20
	sub_s	$16, $20, $22
	.loc	7 136 34
	mul_s	$20, $22, $f14
	.loc	7 135 33
	sub_s	$f4, $f18, $fp
	.loc	7 136 34
	sub_s	$9, $9, $f31
	.loc	7 136 45
	mul_s	$f31, $f26, $fp
	.loc	7 135 33
	sub_s	$f18, $f6, $f14
	.loc	7 136 34
	sub_s	$f6, $f7, $20
	.loc	7 136 45
	mul_s	$6, $16, $f14
	sub_s	$9, $9, $f31
	.loc	7 136 56
	mul_s	$f7, $21, $f4
	.loc	7 136 45
	sub_s	$f6, $f6, $6
	.loc	7 136 56
	mul_s	$f14, $22, $f18
	.loc	7 136 17
	mul_s	$f4, $f26, $f4
	.loc	7 136 56
	sub_s	$9, $9, $f7
	.loc	7 136 17
	mul_s	$6, $16, $f18
	.loc	7 136 56
	sub_s	$f6, $f6, $f14
	sub_s	$9, $f4, $9
	sub_s	$6, $6, $f6
	.loc	7 145 60
	sub_s	$fp, $9, $6
.trax_main.45:
	addu	$f17, $f22, $11
	.loc	7 185 63
	LOAD	$9, $f17, 0
	LOAD	$f4, $f17, 6
	addu	$f18, $f22, $1
	addu	$f17, $f22, $12
	.loc	7 185 23
	LOAD	$f7, $f18, 0
	LOAD	$f14, $f17, 6
	.loc	7 185 43
	LOAD	$f6, $f17, 0
	LOAD	$f18, $f18, 6
	.loc	7 195 58
	sub_s	$16, $9, $f9
	sub_s	$f4, $f4, $f9
	.loc	7 195 22
	sub_s	$9, $f7, $f1
	.loc	7 198 29
	mul_s	$f7, $27, $16
	sub_s	$f14, $f14, $f10
	mul_s	$f26, $f0, $f4
	.loc	7 195 40
	sub_s	$f6, $f6, $f10
	.loc	7 198 51
	mul_s	$22, $f0, $16
	sub_s	$23, $f18, $f1
	mul_s	$f4, $27, $f4
	.loc	7 198 29
	sub_s	$20, $9, $f7
	sub_s	$f18, $f14, $f26
	.loc	7 198 51
	sub_s	$21, $f6, $22
	sub_s	$f6, $23, $f4
	.loc	7 143 19
	mul_s	$16, $20, $f18
	.loc	7 143 27
	mul_s	$f7, $21, $f6
	sub_s	$9, $16, $f7
	.loc	7 144 23
	c_eq_s	$9, $zero
	bc1f	.trax_main.48
	nop
.trax_main.47:
	mul_s	$9, $18, $20
	mul_s	$f4, $18, $f18
	mul_s	$f14, $18, $21
	mul_s	$23, $18, $f6
	.loc	7 134 27
	sub_s	$f17, $9, $20
	sub_s	$f26, $f4, $f18
	sub_s	$22, $f14, $21
	sub_s	$f27, $23, $f6
	sub_s	$9, $9, $f17
	sub_s	$f31, $f4, $f26
	sub_s	$22, $f14, $22
	sub_s	$f14, $23, $f27
	.loc	7 135 20
	sub_s	$f26, $20, $9
	.loc	7 136 34
	mul_s	$f17, $9, $f31
	.loc	7 135 20
	sub_s	$20, $21, $22
	.loc	7 136 34
	mul_s	$21, $22, $f14
	sub_s	$f4, $f18, $f31
	sub_s	$f18, $16, $f17
	.loc	7 136 45
	mul_s	$f17, $f26, $f31
	sub_s	$f6, $f6, $f14
	.loc	7 136 34
	sub_s	$21, $f7, $21
	.loc	7 136 45
	mul_s	$6, $20, $f14
	sub_s	$f7, $f18, $f17
	.loc	7 136 56
	mul_s	$f14, $9, $f4
	.loc	7 136 45
	sub_s	$9, $21, $6
	.loc	7 136 56
	mul_s	$f17, $22, $f6
	.loc	7 136 17
	mul_s	$f4, $f26, $f4
	.loc	7 136 56
	sub_s	$6, $f7, $f14
	.loc	7 136 17
	mul_s	$f6, $20, $f6
	.loc	7 136 56
	sub_s	$9, $9, $f17
	sub_s	$6, $f4, $6
	sub_s	$9, $f6, $9
	.loc	7 145 60
	sub_s	$9, $6, $9
.trax_main.48:
	addu	$f18, $f20, $11
	LOAD	$f4, $f18, 3
	LOAD	$f6, $f18, 0
	addu	$f14, $f20, $1
	addu	$f18, $f20, $12
	LOAD	$f26, $f14, 3
	LOAD	$21, $f18, 0
	LOAD	$f7, $f18, 3
	LOAD	$f14, $f14, 0
	sub_s	$16, $f4, $f9
	sub_s	$f18, $f6, $f9
	sub_s	$f4, $f26, $f1
	mul_s	$f6, $27, $16
	sub_s	$f26, $21, $f10
	mul_s	$f31, $f0, $f18
	sub_s	$f7, $f7, $f10
	mul_s	$22, $f0, $16
	sub_s	$f14, $f14, $f1
	mul_s	$f17, $27, $f18
	sub_s	$21, $f4, $f6
	sub_s	$f18, $f26, $f31
	sub_s	$22, $f7, $22
	sub_s	$f7, $f14, $f17
	.loc	7 143 19
	mul_s	$20, $21, $f18
	.loc	7 143 27
	mul_s	$16, $22, $f7
	sub_s	$f6, $20, $16
	.loc	7 144 23
	c_eq_s	$f6, $zero
	bc1f	.trax_main.51
	mul_s	$f4, $18, $21
.trax_main.50:
	mul_s	$f14, $18, $f18
	mul_s	$f26, $18, $22
	mul_s	$f31, $18, $f7
	sub_s	$f6, $f4, $21
	sub_s	$f17, $f14, $f18
	sub_s	$f27, $f26, $22
	sub_s	$6, $f31, $f7
	sub_s	$f6, $f4, $f6
	sub_s	$23, $f14, $f17
	sub_s	$f26, $f26, $f27
	sub_s	$f14, $f31, $6
	sub_s	$f31, $21, $f6
	.loc	7 136 34
	mul_s	$f17, $f6, $23
	sub_s	$21, $22, $f26
	mul_s	$22, $f26, $f14
	sub_s	$f4, $f18, $23
	sub_s	$20, $20, $f17
	.loc	7 136 45
	mul_s	$f17, $f31, $23
	sub_s	$f18, $f7, $f14
	.loc	7 136 34
	sub_s	$6, $16, $22
	.loc	7 136 45
	mul_s	$16, $21, $f14
	sub_s	$f7, $20, $f17
	.loc	7 136 56
	mul_s	$f14, $f6, $f4
	.loc	7 136 45
	sub_s	$f6, $6, $16
	.loc	7 136 56
	mul_s	$6, $f26, $f18
	.loc	7 136 17
	mul_s	$f4, $f31, $f4
	.loc	7 136 56
	sub_s	$f7, $f7, $f14
	.loc	7 136 17
	mul_s	$f14, $21, $f18
	.loc	7 136 56
	sub_s	$6, $f6, $6
	sub_s	$f4, $f4, $f7
	sub_s	$6, $f14, $6
	.loc	7 145 60
	sub_s	$f6, $f4, $6
.trax_main.51:
	.loc	7 204 14
	c_olt_s	$fp, $zero
	bc1t	.trax_main.58
	.loc	7 204 26
	c_olt_s	$9, $zero
.trax_main.53:
	bc1t	.trax_main.58
	.loc	7 204 38
	c_olt_s	$f6, $zero
.trax_main.55:
	bc1f	.trax_main.65.d
	.loc	7 206 21
	add_s	$6, $fp, $9
.trax_main.58:
	.loc	7 204 52
	c_olt_s	$zero, $fp
	bc1f	.trax_main.60.d
	.loc	7 204 64
	c_olt_s	$zero, $9
.trax_main.59:
	lw	$6, 40($sp)
	move	$f4, $f3
	lw	$f6, 40($sp)
	.loc	7 204 52
	j	.trax_main.75
	lw	$f14, 40($sp)
.trax_main.60:
	.loc	7 204 64
	c_olt_s	$zero, $9
.trax_main.60.d:
	bc1f	.trax_main.62.d
	.loc	7 204 76
	c_olt_s	$zero, $f6
.trax_main.61:
	lw	$6, 40($sp)
	move	$f4, $f3
	lw	$f6, 40($sp)
	.loc	7 204 64
	j	.trax_main.75
	lw	$f14, 40($sp)
.trax_main.62:
	.loc	7 204 76
	c_olt_s	$zero, $f6
.trax_main.62.d:
	bc1f	.trax_main.65.d
	.loc	7 206 21
	add_s	$6, $fp, $9
.trax_main.63:
	lw	$6, 40($sp)
	move	$f4, $f3
	lw	$f6, 40($sp)
	.loc	7 204 76
	j	.trax_main.75
	lw	$f14, 40($sp)
.trax_main.65:
	.loc	7 206 21
	add_s	$6, $fp, $9
.trax_main.65.d:
	.loc	7 206 25
	add_s	$f7, $6, $f6
	.loc	7 207 17
	and_m	$6, $f7, $f16
	.loc	7 207 24
	c_olt_s	$zero, $6
	bc1t	.trax_main.67.d
	.loc	7 211 22
	c_olt_s	$f7, $zero
.trax_main.66:
	lw	$6, 40($sp)
	move	$f4, $f3
	lw	$f6, 40($sp)
	.loc	7 207 24
	j	.trax_main.75
	lw	$f14, 40($sp)
.trax_main.67:
	.loc	7 211 22
	c_olt_s	$f7, $zero
.trax_main.67.d:
	bc1f	.trax_main.69
	addu	$f17, $f30, $11
.trax_main.68:
	LOAD	$6, $f17, 0
	LOAD	$f4, $f17, 3
	LOAD	$f18, $f17, 6
	sub_s	$6, $6, $f9
	sub_s	$f4, $f4, $f9
	mul_s	$6, $4, $6
	mul_s	$f4, $4, $f4
	sub_s	$f14, $f18, $f9
	mul_s	$6, $fp, $6
	mul_s	$f4, $9, $f4
	mul_s	$f14, $4, $f14
	add_s	$6, $6, $f4
	mul_s	$f4, $f6, $f14
	add_s	$6, $6, $f4
	.loc	7 211 30
	j	.trax_main.70
	neg_s	$f14, $6
.trax_main.69:
	mul	$6, $19, $17
	addu	$6, $f5, $6
	addu	$f4, $6, $11
	LOAD	$6, $f4, 0
	LOAD	$f14, $f4, 3
	LOAD	$f4, $f4, 6
	sub_s	$6, $6, $f9
	sub_s	$f14, $f14, $f9
	.loc	7 209 24
	mul_s	$6, $4, $6
	.loc	7 209 41
	mul_s	$f14, $4, $f14
	sub_s	$f4, $f4, $f9
	.loc	7 210 26
	mul_s	$6, $fp, $6
	.loc	7 210 35
	mul_s	$f14, $9, $f14
	.loc	7 209 58
	mul_s	$f4, $4, $f4
	.loc	7 210 35
	add_s	$6, $6, $f14
	.loc	7 210 44
	mul_s	$f4, $f6, $f4
	add_s	$f14, $6, $f4
.trax_main.70:
	.loc	7 212 30
	neg_s	$f4, $f7
	c_olt_s	$f7, $zero
	movf	$f4, $f7, $fcc0
	mul_s	$6, $zero, $f4
	.loc	7 213 23
	c_olt_s	$6, $f14
	bc1t	.trax_main.72.d
	.loc	7 213 42
	mul_s	$6, $f23, $f4
.trax_main.71:
	lw	$6, 40($sp)
	move	$f4, $f3
	lw	$f6, 40($sp)
	.loc	7 213 23
	j	.trax_main.75
	lw	$f14, 40($sp)
.trax_main.72:
	.loc	7 213 42
	mul_s	$6, $f23, $f4
.trax_main.72.d:
	c_ole_s	$f14, $6
	bc1t	.trax_main.74.d
	mul	$6, $19, $17
.trax_main.73:
	lw	$6, 40($sp)
	move	$f4, $f3
	lw	$f6, 40($sp)
	j	.trax_main.75
	lw	$f14, 40($sp)
.trax_main.74:
	mul	$6, $19, $17
.trax_main.74.d:
	addu	$6, $f5, $6
	FPINV	$f7, $f7
	addu	$f4, $6, $11
	LOAD	$6, $f4, 0
	LOAD	$f14, $f4, 3
	LOAD	$f4, $f4, 6
	sub_s	$6, $6, $f9
	sub_s	$f14, $f14, $f9
	mul_s	$6, $4, $6
	mul_s	$f14, $4, $f14
	sub_s	$f4, $f4, $f9
	mul_s	$6, $fp, $6
	mul_s	$f14, $9, $f14
	mul_s	$f4, $4, $f4
	add_s	$6, $6, $f14
	mul_s	$f4, $f6, $f4
	.loc	7 232 16
	mul_s	$f14, $fp, $f7
	add_s	$f4, $6, $f4
	.loc	7 233 16
	mul_s	$6, $9, $f7
	.loc	7 216 26
	mul_s	$f4, $f4, $f7
	.loc	7 234 16
	mul_s	$f6, $f6, $f7
.trax_main.75:
	mul	$9, $19, $17
	addu	$9, $f5, $9
	c_olt_s	$f4, $f23
	addiu	$19, $19, 1
	FPMIN	$f23, $f4, $f23
	movt	$f24, $9, $fcc0
	addiu	$f28, $f28, 11
	addiu	$f22, $f22, 11
	addiu	$f20, $f20, 11
	.loc	7 262 25
	bne	$19, $8, .trax_main.42
	addiu	$f30, $f30, 11
.trax_main.79:
	.loc	8 61 23
	beqz	$f29, .trax_main.84
	sll	$f4, $f29, 2
.trax_main.81:
	addu	$f5, $f21, $f4
	.loc	8 64 25
	lw	$f5, -4($f5)
	.loc	8 64 31
	c_olt_s	$f5, $f23
	bc1f	.trax_main.83
	addu	$f4, $f11, $f4
.trax_main.82:
	.loc	8 67 27
	lw	$8, -4($f4)
	j	.trax_main.28
	addiu	$f29, $f29, -1
.trax_main.83:
	.loc	8 64 31
	j	.trax_main.79
	addiu	$f29, $f29, -1
.trax_main.84:
	.loc	1 20 22
	bgez	$f24, .trax_main.86
	nop
.trax_main.85:
	lw	$8, 36($sp)
	lw	$9, 64($sp)
	lw	$6, 128($sp)
	lw	$f0, 32($sp)
	lw	$f1, 132($sp)
	lw	$f2, 136($sp)
	lw	$f7, 104($sp)
	lw	$f9, 24($sp)
	lw	$f10, 28($sp)
	lw	$20, 12($sp)
	j	.trax_main.250
	lw	$f31, 72($sp)
.trax_main.86:
	.loc	4 53 79
	LOAD	$f0, $f24, 4
	LOAD	$f2, $f24, 1
	.loc	4 53 95
	LOAD	$13, $f24, 8
	LOAD	$26, $f24, 2
	LOAD	$27, $f24, 5
	.loc	4 53 79
	LOAD	$f1, $f24, 7
	.loc	4 53 63
	LOAD	$8, $f24, 6
	LOAD	$12, $f24, 0
	LOAD	$14, $f24, 3
	.loc	4 23 93
	sub_s	$f8, $f0, $f2
	.loc	4 23 104
	sub_s	$f18, $13, $26
	sub_s	$9, $27, $26
	.loc	4 23 93
	sub_s	$f14, $f1, $f2
	.loc	4 23 82
	sub_s	$11, $8, $12
	sub_s	$15, $14, $12
	.loc	4 31 21
	mul_s	$24, $f8, $f18
	.loc	4 31 33
	mul_s	$25, $9, $f14
	.loc	4 31 44
	mul_s	$9, $9, $11
	.loc	4 31 56
	mul_s	$1, $15, $f18
	.loc	4 31 33
	sub_s	$f18, $24, $25
	.loc	4 31 56
	sub_s	$9, $9, $1
	.loc	4 31 67
	mul_s	$15, $15, $f14
	.loc	4 31 79
	mul_s	$24, $f8, $11
	.loc	4 27 73
	mul_s	$11, $f18, $f18
	.loc	4 27 85
	mul_s	$25, $9, $9
	.loc	4 31 79
	sub_s	$f14, $15, $24
	.loc	4 27 85
	add_s	$11, $11, $25
	.loc	4 27 97
	mul_s	$15, $f14, $f14
	add_s	$11, $11, $15
	FPINVSQRT	$15, $11
	.loc	4 25 78
	mul_s	$11, $f18, $15
	.loc	4 25 87
	mul_s	$f11, $9, $15
	.loc	4 27 73
	mul_s	$9, $11, $f13
	.loc	4 27 85
	mul_s	$24, $f11, $f15
	.loc	4 25 96
	mul_s	$f9, $f14, $15
	.loc	4 27 85
	add_s	$9, $9, $24
	.loc	4 27 97
	mul_s	$15, $f9, $10
	add_s	$9, $9, $15
	.loc	3 35 98
	c_olt_s	$zero, $9
	bc1t	.trax_main.88
	nop
.trax_main.87:
	lw	$6, 124($sp)
	j	.trax_main.89
	lw	$f27, 4($sp)
.trax_main.88:
	.loc	4 26 62
	neg_s	$11, $11
	.loc	4 26 68
	neg_s	$f11, $f11
	.loc	4 26 74
	neg_s	$f9, $f9
	lw	$6, 124($sp)
	lw	$f27, 4($sp)
.trax_main.89:
	lw	$f27, 4($sp)
	.loc	7 95 18
	c_ole_s	$f27, $6
	bc1f	.trax_main.94
	and_m	$9, $10, $f16
.trax_main.91:
	.loc	7 95 30
	c_ole_s	$9, $6
	bc1f	.trax_main.94.d
	and_m	$9, $10, $f16
.trax_main.92:
	j	.trax_main.95
	lw	$24, 40($sp)
.trax_main.94:
	and_m	$9, $10, $f16
.trax_main.94.d:
	lw	$f27, 4($sp)
	c_ole_s	$9, $f27
	lw	$9, 84($sp)
	lw	$23, 60($sp)
	move	$24, $9
	movt	$24, $23, $fcc0
.trax_main.95:
	xori	$9, $24, 1
	addiu	$f10, $24, 1
	xori	$25, $24, 2
	move	$15, $10
	movz	$15, $f15, $9
	lw	$f4, 40($sp)
	movz	$f10, $f4, $25
	movz	$15, $f13, $24
	addiu	$f5, $f10, 1
	xori	$9, $f10, 2
	lw	$f6, 40($sp)
	movz	$f5, $f6, $9
	c_olt_s	$15, $zero
	move	$4, $f10
	movt	$4, $f5, $fcc0
	movt	$f5, $f10, $fcc0
	xori	$25, $4, 1
	xori	$f14, $f5, 1
	move	$9, $10
	movz	$9, $f15, $25
	movz	$10, $f15, $f14
	movz	$9, $f13, $4
	movz	$10, $f13, $f5
	.loc	9 48 16
	div_s	$6, $9, $15
	div_s	$9, $10, $15
	.loc	7 184 50
	addu	$25, $f24, $24
	.loc	7 187 63
	LOAD	$1, $25, 6
	.loc	7 186 63
	LOAD	$10, $25, 3
	.loc	7 184 18
	addu	$f10, $f24, $4
	xori	$f4, $24, 1
	.loc	7 184 34
	addu	$f13, $f24, $f5
	.loc	7 187 23
	LOAD	$f7, $f10, 6
	move	$f15, $7
	movz	$f15, $5, $f4
	.loc	7 186 43
	LOAD	$f8, $f13, 3
	.loc	7 187 43
	LOAD	$f6, $f13, 6
	.loc	7 186 23
	LOAD	$f18, $f10, 3
	xori	$f4, $4, 1
	movz	$f15, $2, $24
	xori	$f14, $f5, 1
	move	$f17, $7
	movz	$f17, $5, $f4
	.loc	7 197 58
	sub_s	$24, $1, $f15
	move	$f29, $7
	movz	$f29, $5, $f14
	.loc	7 196 58
	sub_s	$1, $10, $f15
	movz	$f17, $2, $4
	movz	$f29, $2, $f5
	.loc	7 197 22
	sub_s	$4, $f7, $f17
	.loc	7 200 29
	mul_s	$f4, $6, $24
	.loc	7 196 40
	sub_s	$10, $f8, $f29
	.loc	7 199 51
	mul_s	$f7, $9, $1
	.loc	7 197 40
	sub_s	$f6, $f6, $f29
	.loc	7 200 51
	mul_s	$f8, $9, $24
	.loc	7 196 22
	sub_s	$f14, $f18, $f17
	.loc	7 199 29
	mul_s	$f18, $6, $1
	.loc	7 200 29
	sub_s	$f5, $4, $f4
	.loc	7 199 51
	sub_s	$4, $10, $f7
	.loc	7 200 51
	sub_s	$f6, $f6, $f8
	.loc	7 199 29
	sub_s	$f8, $f14, $f18
	.loc	7 143 19
	mul_s	$f7, $f5, $4
	.loc	7 143 27
	mul_s	$f18, $f6, $f8
	sub_s	$10, $f7, $f18
	.loc	7 144 23
	c_eq_s	$10, $zero
	bc1f	.trax_main.98
	nop
.trax_main.97:
	.loc	7 133 26
	mul_s	$10, $18, $f5
	.loc	7 133 44
	mul_s	$f4, $18, $4
	.loc	7 133 26
	mul_s	$f14, $18, $f6
	.loc	7 133 44
	mul_s	$21, $18, $f8
	.loc	7 134 27
	sub_s	$16, $10, $f5
	.loc	7 134 47
	sub_s	$19, $f4, $4
	.loc	7 134 27
	sub_s	$f22, $f14, $f6
	.loc	7 134 47
	sub_s	$f21, $21, $f8
	.loc	7 134 27
	sub_s	$10, $10, $16
	.loc	7 134 47
	sub_s	$19, $f4, $19
	.loc	7 134 27
	sub_s	$20, $f14, $f22
	.loc	7 134 47
	sub_s	$f14, $21, $f21
	.loc	7 135 20
	sub_s	$16, $f5, $10
	.loc	7 136 34
	mul_s	$21, $10, $19
	.loc	7 135 20
	sub_s	$f23, $f6, $20
	.loc	7 136 34
	mul_s	$f27, $20, $f14
	.loc	7 135 33
	sub_s	$f4, $4, $19
	.loc	7 136 34
	sub_s	$21, $f7, $21
	.loc	7 136 45
	mul_s	$19, $16, $19
	.loc	7 135 33
	sub_s	$f7, $f8, $f14
	.loc	7 136 34
	sub_s	$f27, $f18, $f27
	.loc	7 136 45
	mul_s	$f30, $f23, $f14
	sub_s	$f14, $21, $19
	.loc	7 136 56
	mul_s	$f18, $10, $f4
	.loc	7 136 45
	sub_s	$10, $f27, $f30
	.loc	7 136 56
	mul_s	$f30, $20, $f7
	.loc	7 136 17
	mul_s	$f4, $16, $f4
	.loc	7 136 56
	sub_s	$f14, $f14, $f18
	.loc	7 136 17
	mul_s	$f7, $f23, $f7
	.loc	7 136 56
	sub_s	$10, $10, $f30
	sub_s	$f4, $f4, $f14
	sub_s	$10, $f7, $10
	.loc	7 145 60
	sub_s	$10, $f4, $10
.trax_main.98:
	.loc	7 185 63
	LOAD	$25, $25, 0
	.loc	7 185 23
	LOAD	$f4, $f10, 0
	.loc	7 185 43
	LOAD	$f7, $f13, 0
	.loc	7 195 58
	sub_s	$25, $25, $f15
	.loc	7 195 22
	sub_s	$f4, $f4, $f17
	.loc	7 198 29
	mul_s	$6, $6, $25
	.loc	7 195 40
	sub_s	$f7, $f7, $f29
	.loc	7 198 51
	mul_s	$f10, $9, $25
	.loc	7 198 29
	sub_s	$9, $f4, $6
	.loc	7 198 51
	sub_s	$f13, $f7, $f10
	.loc	7 143 19
	mul_s	$6, $9, $f6
	.loc	7 143 27
	mul_s	$f15, $f13, $f5
	sub_s	$f10, $6, $f15
	.loc	7 144 23
	c_eq_s	$f10, $zero
	bc1f	.trax_main.101
	.loc	7 133 26
	mul_s	$f4, $18, $9
.trax_main.100:
	mul_s	$f10, $18, $f6
	mul_s	$f14, $18, $f13
	mul_s	$f17, $18, $f5
	.loc	7 134 27
	sub_s	$f7, $f4, $9
	sub_s	$f18, $f10, $f6
	sub_s	$fp, $f14, $f13
	sub_s	$23, $f17, $f5
	sub_s	$f7, $f4, $f7
	sub_s	$16, $f10, $f18
	sub_s	$f10, $f14, $fp
	sub_s	$f14, $f17, $23
	.loc	7 135 20
	sub_s	$f17, $9, $f7
	.loc	7 136 34
	mul_s	$19, $f7, $16
	.loc	7 135 20
	sub_s	$f18, $f13, $f10
	.loc	7 136 34
	mul_s	$f23, $f10, $f14
	sub_s	$f4, $f6, $16
	sub_s	$f6, $6, $19
	.loc	7 136 45
	mul_s	$16, $f17, $16
	sub_s	$6, $f5, $f14
	.loc	7 136 34
	sub_s	$f15, $f15, $f23
	.loc	7 136 45
	mul_s	$f14, $f18, $f14
	sub_s	$f5, $f6, $16
	.loc	7 136 56
	mul_s	$f7, $f7, $f4
	.loc	7 136 45
	sub_s	$f6, $f15, $f14
	.loc	7 136 56
	mul_s	$f10, $f10, $6
	.loc	7 136 17
	mul_s	$f4, $f17, $f4
	.loc	7 136 56
	sub_s	$f5, $f5, $f7
	.loc	7 136 17
	mul_s	$6, $f18, $6
	.loc	7 136 56
	sub_s	$f6, $f6, $f10
	sub_s	$f4, $f4, $f5
	sub_s	$6, $6, $f6
	.loc	7 145 60
	sub_s	$f10, $f4, $6
.trax_main.101:
	.loc	7 143 19
	mul_s	$f5, $f8, $f13
	.loc	7 143 27
	mul_s	$f15, $4, $9
	sub_s	$6, $f5, $f15
	.loc	7 144 23
	c_eq_s	$6, $zero
	bc1f	.trax_main.104.d
	.loc	7 204 14
	c_olt_s	$10, $zero
.trax_main.103:
	mul_s	$6, $18, $f8
	mul_s	$f4, $18, $f13
	mul_s	$f6, $18, $4
	mul_s	$f7, $18, $9
	sub_s	$f14, $6, $f8
	sub_s	$f17, $f4, $f13
	sub_s	$f18, $f6, $4
	sub_s	$22, $f7, $9
	sub_s	$6, $6, $f14
	sub_s	$f17, $f4, $f17
	sub_s	$f6, $f6, $f18
	sub_s	$f14, $f7, $22
	sub_s	$f7, $f8, $6
	.loc	7 136 34
	mul_s	$f18, $6, $f17
	sub_s	$4, $4, $f6
	mul_s	$f8, $f6, $f14
	sub_s	$f4, $f13, $f17
	sub_s	$f5, $f5, $f18
	.loc	7 136 45
	mul_s	$f13, $f7, $f17
	sub_s	$9, $9, $f14
	.loc	7 136 34
	sub_s	$f15, $f15, $f8
	.loc	7 136 45
	mul_s	$f14, $4, $f14
	sub_s	$f5, $f5, $f13
	.loc	7 136 56
	mul_s	$f8, $6, $f4
	.loc	7 136 45
	sub_s	$6, $f15, $f14
	.loc	7 136 56
	mul_s	$f6, $f6, $9
	.loc	7 136 17
	mul_s	$f4, $f7, $f4
	.loc	7 136 56
	sub_s	$f5, $f5, $f8
	.loc	7 136 17
	mul_s	$9, $4, $9
	.loc	7 136 56
	sub_s	$4, $6, $f6
	sub_s	$6, $f4, $f5
	sub_s	$9, $9, $4
	.loc	7 145 60
	sub_s	$6, $6, $9
.trax_main.104:
	.loc	7 204 14
	c_olt_s	$10, $zero
.trax_main.104.d:
	bc1t	.trax_main.111
	.loc	7 204 26
	c_olt_s	$f10, $zero
.trax_main.106:
	bc1t	.trax_main.111
	.loc	7 204 38
	c_olt_s	$6, $zero
.trax_main.108:
	bc1f	.trax_main.118.d
	.loc	7 206 21
	add_s	$4, $10, $f10
.trax_main.111:
	.loc	7 204 52
	c_olt_s	$zero, $10
	bc1f	.trax_main.113
	move	$9, $f3
.trax_main.112:
	lw	$15, 40($sp)
	lw	$24, 40($sp)
	j	.trax_main.128
	lw	$25, 40($sp)
.trax_main.113:
	.loc	7 204 64
	c_olt_s	$zero, $f10
	bc1f	.trax_main.115
	move	$9, $f3
.trax_main.114:
	lw	$15, 40($sp)
	lw	$24, 40($sp)
	j	.trax_main.128
	lw	$25, 40($sp)
.trax_main.115:
	.loc	7 204 76
	c_olt_s	$zero, $6
	bc1f	.trax_main.118
	move	$9, $f3
.trax_main.116:
	lw	$15, 40($sp)
	lw	$24, 40($sp)
	j	.trax_main.128
	lw	$25, 40($sp)
.trax_main.118:
	.loc	7 206 21
	add_s	$4, $10, $f10
.trax_main.118.d:
	.loc	7 206 25
	add_s	$f13, $4, $6
	.loc	7 207 17
	and_m	$4, $f13, $f16
	.loc	7 207 24
	c_olt_s	$zero, $4
	bc1t	.trax_main.120
	move	$9, $f3
.trax_main.119:
	lw	$15, 40($sp)
	lw	$24, 40($sp)
	j	.trax_main.128
	lw	$25, 40($sp)
.trax_main.120:
	.loc	7 211 22
	c_olt_s	$f13, $zero
	bc1f	.trax_main.122
	FPINV	$9, $15
.trax_main.121:
	mul_s	$4, $9, $25
	mul_s	$f4, $9, $1
	mul_s	$4, $10, $4
	mul_s	$f4, $f10, $f4
	mul_s	$9, $9, $24
	add_s	$4, $4, $f4
	mul_s	$9, $6, $9
	add_s	$9, $4, $9
	.loc	7 211 30
	j	.trax_main.123
	neg_s	$4, $9
.trax_main.122:
	FPINV	$f4, $15
	.loc	7 209 24
	mul_s	$f5, $f4, $25
	.loc	7 209 41
	mul_s	$f6, $f4, $1
	.loc	7 210 26
	mul_s	$f5, $10, $f5
	.loc	7 210 35
	mul_s	$f6, $f10, $f6
	.loc	7 209 58
	mul_s	$f4, $f4, $24
	.loc	7 210 35
	add_s	$f5, $f5, $f6
	.loc	7 210 44
	mul_s	$f4, $6, $f4
	add_s	$4, $f5, $f4
.trax_main.123:
	.loc	7 212 30
	neg_s	$f4, $f13
	c_olt_s	$f13, $zero
	movf	$f4, $f13, $fcc0
	mul_s	$f5, $zero, $f4
	.loc	7 213 23
	c_olt_s	$f5, $4
	bc1t	.trax_main.125
	move	$9, $f3
.trax_main.124:
	lw	$15, 40($sp)
	lw	$24, 40($sp)
	j	.trax_main.128
	lw	$25, 40($sp)
.trax_main.125:
	mul_s	$f4, $f3, $f4
	.loc	7 213 42
	c_ole_s	$4, $f4
	bc1t	.trax_main.127
	move	$9, $f3
.trax_main.126:
	lw	$15, 40($sp)
	lw	$24, 40($sp)
	j	.trax_main.128
	lw	$25, 40($sp)
.trax_main.127:
	FPINV	$4, $15
	FPINV	$15, $f13
	mul_s	$f4, $4, $25
	mul_s	$f5, $4, $1
	mul_s	$f4, $10, $f4
	mul_s	$f5, $f10, $f5
	mul_s	$4, $4, $24
	add_s	$1, $f4, $f5
	mul_s	$4, $6, $4
	.loc	7 232 16
	mul_s	$24, $10, $15
	add_s	$4, $1, $4
	.loc	7 233 16
	mul_s	$25, $f10, $15
	.loc	7 216 26
	mul_s	$9, $4, $15
	.loc	7 234 16
	mul_s	$15, $6, $15
.trax_main.128:
	.loc	4 25 78
	mul_s	$f5, $12, $24
	mul_s	$f6, $14, $25
	.loc	4 25 87
	mul_s	$9, $f2, $24
	mul_s	$10, $f0, $25
	.loc	3 81 37
	and_m	$4, $f5, $f16
	.loc	3 81 51
	and_m	$6, $f6, $f16
	.loc	4 25 78
	mul_s	$f8, $8, $15
	.loc	3 82 37
	and_m	$14, $9, $f16
	.loc	3 82 51
	and_m	$1, $10, $f16
	.loc	4 25 87
	mul_s	$8, $f1, $15
	.loc	4 25 96
	mul_s	$f10, $26, $24
	mul_s	$f13, $27, $25
	.loc	3 81 51
	add_s	$f0, $4, $6
	.loc	3 82 51
	add_s	$25, $14, $1
	.loc	3 81 65
	and_m	$f2, $f8, $f16
	.loc	3 82 65
	and_m	$1, $8, $f16
	.loc	3 83 37
	and_m	$12, $f10, $f16
	.loc	3 83 51
	and_m	$14, $f13, $f16
	.loc	4 25 96
	mul_s	$f17, $13, $15
	.loc	3 81 65
	add_s	$f7, $f0, $f2
	.loc	3 82 65
	add_s	$4, $25, $1
	.loc	3 83 51
	add_s	$13, $12, $14
	.loc	3 83 65
	and_m	$15, $f17, $f16
	lw	$20, 120($sp)
	mul_s	$f14, $20, $f7
	mul_s	$f0, $20, $4
	add_s	$24, $13, $15
	.loc	3 84 21
	and_m	$f15, $11, $f16
	.loc	3 84 39
	and_m	$f2, $f11, $f16
	.loc	3 84 28
	mul_s	$f1, $f15, $f14
	.loc	3 84 46
	mul_s	$f2, $f2, $f0
	mul_s	$27, $20, $24
	.loc	3 84 57
	and_m	$1, $f9, $f16
	.loc	3 84 46
	add_s	$26, $f1, $f2
	.loc	3 84 64
	mul_s	$1, $1, $27
	add_s	$24, $26, $1
	.loc	3 85 37
	mul_s	$12, $24, $11
	.loc	3 60 18
	c_olt_s	$zero, $12
	bc1f	.trax_main.134
	add_s	$13, $f5, $f6
.trax_main.129:
	add_s	$13, $13, $f8
	add_s	$12, $13, $12
	.loc	3 44 21
	and_m	$13, $12, $f16
	lw	$21, 116($sp)
	.loc	3 45 13
	c_olt_s	$13, $21
	bc1f	.trax_main.131
	nop
.trax_main.130:
	lw	$23, 60($sp)
	sw	$21, 116($sp)
	add_s	$f27, $12, $23
	.loc	3 46 20
	j	.trax_main.142
	lw	$f7, 104($sp)
.trax_main.131:
	lw	$20, 112($sp)
	.loc	3 47 13
	c_olt_s	$13, $20
	bc1f	.trax_main.133
	sw	$21, 116($sp)
.trax_main.132:
	lw	$22, 108($sp)
	sw	$20, 112($sp)
	mul_s	$12, $12, $22
	.loc	3 49 27
	and_m	$13, $12, $f16
	lw	$f7, 104($sp)
	mul_s	$13, $13, $f7
	.loc	3 49 32
	add_s	$12, $12, $13
	lw	$f4, 100($sp)
	.loc	3 49 50
	j	.trax_main.142
	mul_s	$f27, $12, $f4
.trax_main.133:
	lw	$f7, 104($sp)
	sw	$20, 112($sp)
	mul_s	$13, $13, $f7
	.loc	3 51 20
	j	.trax_main.142
	add_s	$f27, $12, $13
.trax_main.134:
	.loc	3 60 51
	c_olt_s	$12, $zero
	bc1f	.trax_main.141
	lw	$f7, 104($sp)
.trax_main.135:
	add_s	$f14, $f5, $f6
	add_s	$f14, $f14, $f8
	add_s	$f14, $f14, $12
	.loc	3 54 71
	neg_s	$f2, $f14
	.loc	3 44 21
	and_m	$f14, $f2, $f16
	lw	$21, 116($sp)
	.loc	3 45 13
	c_olt_s	$f14, $21
	bc1f	.trax_main.137
	nop
.trax_main.136:
	lw	$23, 60($sp)
	.loc	3 46 20
	j	.trax_main.140
	add_s	$12, $f2, $23
.trax_main.137:
	lw	$20, 112($sp)
	.loc	3 47 13
	c_olt_s	$f14, $20
	bc1f	.trax_main.139.d
	mul_s	$12, $f14, $f7
.trax_main.138:
	lw	$22, 108($sp)
	mul_s	$f14, $f2, $22
	.loc	3 49 27
	and_m	$f15, $f14, $f16
	mul_s	$f15, $f15, $f7
	.loc	3 49 32
	add_s	$f14, $f14, $f15
	lw	$f4, 100($sp)
	.loc	3 49 50
	j	.trax_main.140
	mul_s	$12, $f14, $f4
.trax_main.139:
	mul_s	$12, $f14, $f7
.trax_main.139.d:
	.loc	3 51 20
	add_s	$12, $f2, $12
.trax_main.140:
	.loc	3 60 74
	j	.trax_main.142
	.loc	3 54 71
	neg_s	$f27, $12
.trax_main.141:
	.loc	4 22 82
	add_s	$13, $f5, $f6
	add_s	$13, $13, $f8
	.loc	3 59 19
	add_s	$f27, $13, $12
.trax_main.142:
	.loc	3 85 65
	mul_s	$12, $24, $f11
	.loc	3 60 18
	c_olt_s	$zero, $12
	bc1f	.trax_main.148
	add_s	$13, $9, $10
.trax_main.143:
	add_s	$13, $13, $8
	add_s	$8, $13, $12
	.loc	3 44 21
	and_m	$13, $8, $f16
	lw	$21, 116($sp)
	.loc	3 45 13
	c_olt_s	$13, $21
	bc1f	.trax_main.145
	nop
.trax_main.144:
	lw	$23, 60($sp)
	.loc	3 46 20
	j	.trax_main.156
	add_s	$f29, $8, $23
.trax_main.145:
	lw	$20, 112($sp)
	.loc	3 47 13
	c_olt_s	$13, $20
	bc1f	.trax_main.147.d
	mul_s	$4, $13, $f7
.trax_main.146:
	lw	$22, 108($sp)
	mul_s	$13, $8, $22
	.loc	3 49 27
	and_m	$25, $13, $f16
	mul_s	$25, $25, $f7
	.loc	3 49 32
	add_s	$15, $13, $25
	lw	$f4, 100($sp)
	.loc	3 49 50
	j	.trax_main.156
	mul_s	$f29, $15, $f4
.trax_main.147:
	mul_s	$4, $13, $f7
.trax_main.147.d:
	.loc	3 51 20
	j	.trax_main.156
	add_s	$f29, $8, $4
.trax_main.148:
	.loc	3 60 51
	c_olt_s	$12, $zero
	bc1f	.trax_main.155
	nop
.trax_main.149:
	add_s	$9, $9, $10
	add_s	$8, $9, $8
	add_s	$8, $8, $12
	.loc	3 54 71
	neg_s	$f14, $8
	.loc	3 44 21
	and_m	$8, $f14, $f16
	lw	$21, 116($sp)
	.loc	3 45 13
	c_olt_s	$8, $21
	bc1f	.trax_main.151
	nop
.trax_main.150:
	lw	$23, 60($sp)
	.loc	3 46 20
	j	.trax_main.154
	add_s	$f14, $f14, $23
.trax_main.151:
	lw	$20, 112($sp)
	.loc	3 47 13
	c_olt_s	$8, $20
	bc1f	.trax_main.153.d
	mul_s	$8, $8, $f7
.trax_main.152:
	lw	$22, 108($sp)
	mul_s	$8, $f14, $22
	.loc	3 49 27
	and_m	$9, $8, $f16
	mul_s	$9, $9, $f7
	.loc	3 49 32
	add_s	$8, $8, $9
	lw	$f4, 100($sp)
	.loc	3 49 50
	j	.trax_main.154
	mul_s	$f14, $8, $f4
.trax_main.153:
	mul_s	$8, $8, $f7
.trax_main.153.d:
	.loc	3 51 20
	add_s	$f14, $f14, $8
.trax_main.154:
	.loc	3 60 74
	j	.trax_main.156
	.loc	3 54 71
	neg_s	$f29, $f14
.trax_main.155:
	.loc	4 22 93
	add_s	$9, $9, $10
	add_s	$8, $9, $8
	.loc	3 59 19
	add_s	$f29, $8, $12
.trax_main.156:
	.loc	3 85 93
	mul_s	$1, $24, $f9
	.loc	3 60 18
	c_olt_s	$zero, $1
	bc1f	.trax_main.162
	add_s	$4, $f10, $f13
.trax_main.157:
	add_s	$4, $4, $f17
	add_s	$9, $4, $1
	.loc	3 44 21
	and_m	$4, $9, $f16
	lw	$21, 116($sp)
	.loc	3 45 13
	c_olt_s	$4, $21
	bc1f	.trax_main.159
	nop
.trax_main.158:
	lw	$23, 60($sp)
	add_s	$f30, $9, $23
	.loc	3 46 20
	j	.trax_main.170
	lw	$f8, 96($sp)
.trax_main.159:
	lw	$20, 112($sp)
	.loc	3 47 13
	c_olt_s	$4, $20
	bc1f	.trax_main.161.d
	mul_s	$f4, $4, $f7
.trax_main.160:
	lw	$22, 108($sp)
	mul_s	$27, $9, $22
	.loc	3 49 27
	and_m	$4, $27, $f16
	mul_s	$4, $4, $f7
	.loc	3 49 32
	add_s	$1, $27, $4
	lw	$f4, 100($sp)
	mul_s	$f30, $1, $f4
	.loc	3 49 50
	j	.trax_main.170
	lw	$f8, 96($sp)
.trax_main.161:
	mul_s	$f4, $4, $f7
.trax_main.161.d:
	.loc	3 51 20
	add_s	$f30, $9, $f4
	j	.trax_main.170
	lw	$f8, 96($sp)
.trax_main.162:
	.loc	3 60 51
	c_olt_s	$1, $zero
	bc1f	.trax_main.169
	add_s	$8, $f10, $f13
.trax_main.163:
	add_s	$8, $8, $f17
	add_s	$8, $8, $1
	.loc	3 54 71
	neg_s	$8, $8
	.loc	3 44 21
	and_m	$9, $8, $f16
	lw	$21, 116($sp)
	.loc	3 45 13
	c_olt_s	$9, $21
	bc1f	.trax_main.165
	nop
.trax_main.164:
	lw	$23, 60($sp)
	.loc	3 46 20
	j	.trax_main.168
	add_s	$4, $8, $23
.trax_main.165:
	lw	$20, 112($sp)
	.loc	3 47 13
	c_olt_s	$9, $20
	bc1f	.trax_main.167.d
	mul_s	$9, $9, $f7
.trax_main.166:
	lw	$22, 108($sp)
	mul_s	$8, $8, $22
	.loc	3 49 27
	and_m	$9, $8, $f16
	mul_s	$9, $9, $f7
	.loc	3 49 32
	add_s	$8, $8, $9
	lw	$f4, 100($sp)
	.loc	3 49 50
	j	.trax_main.168
	mul_s	$4, $8, $f4
.trax_main.167:
	mul_s	$9, $9, $f7
.trax_main.167.d:
	.loc	3 51 20
	add_s	$4, $8, $9
.trax_main.168:
	.loc	3 54 71
	neg_s	$f30, $4
	.loc	3 60 74
	j	.trax_main.170
	lw	$f8, 96($sp)
.trax_main.169:
	.loc	4 22 104
	add_s	$26, $f10, $f13
	add_s	$26, $26, $f17
	.loc	3 59 19
	add_s	$f30, $26, $1
	lw	$f8, 96($sp)
.trax_main.170:
	.loc	4 23 82
	sub_s	$f14, $f8, $f27
	lw	$f10, 92($sp)
	.loc	4 23 93
	sub_s	$f15, $f10, $f29
	.loc	4 27 73
	mul_s	$8, $f14, $f14
	.loc	4 27 85
	mul_s	$9, $f15, $f15
	lw	$f20, 88($sp)
	.loc	4 23 104
	sub_s	$f17, $f20, $f30
	.loc	4 27 85
	add_s	$8, $8, $9
	.loc	4 27 97
	mul_s	$9, $f17, $f17
	add_s	$8, $8, $9
	FPINVSQRT	$f18, $8
	.loc	9 58 18
	FPSQRT	$f13, $8
	.loc	4 25 78
	mul_s	$f0, $f14, $f18
	.loc	4 25 87
	mul_s	$f2, $f15, $f18
	.loc	4 27 73
	mul_s	$8, $11, $f0
	.loc	4 27 85
	mul_s	$9, $f11, $f2
	.loc	4 25 96
	mul_s	$f5, $f17, $f18
	.loc	4 27 85
	add_s	$8, $8, $9
	.loc	4 27 97
	mul_s	$9, $f9, $f5
	add_s	$11, $8, $9
	.loc	10 75 16
	c_ole_s	$11, $zero
	bc1f	.trax_main.172
	sw	$f8, 96($sp)
.trax_main.171:
	lw	$9, 64($sp)
	lw	$11, 40($sp)
	j	.trax_main.249
	lw	$f31, 72($sp)
.trax_main.172:
	.loc	7 94 22
	and_m	$f8, $f0, $f16
	.loc	7 94 43
	and_m	$f10, $f2, $f16
	.loc	7 95 18
	c_ole_s	$f10, $f8
	bc1f	.trax_main.177
	sw	$11, 4($sp)
.trax_main.174:
	.loc	7 94 64
	and_m	$8, $f5, $f16
	.loc	7 95 30
	c_ole_s	$8, $f8
	bc1f	.trax_main.177.d
	and_m	$8, $f5, $f16
.trax_main.175:
	j	.trax_main.178
	lw	$f17, 40($sp)
.trax_main.177:
	and_m	$8, $f5, $f16
.trax_main.177.d:
	c_ole_s	$8, $f10
	lw	$9, 84($sp)
	lw	$23, 60($sp)
	move	$f17, $9
	movt	$f17, $23, $fcc0
.trax_main.178:
	.loc	5 31 26
	sub_s	$8, $f27, $f27
	.loc	5 31 48
	sub_s	$10, $f29, $f29
	.loc	5 31 70
	sub_s	$9, $f30, $f30
	.loc	5 31 48
	add_s	$10, $8, $10
	.loc	5 31 92
	sub_s	$8, $f0, $f0
	.loc	5 31 70
	add_s	$10, $10, $9
	.loc	5 31 114
	sub_s	$9, $f2, $f2
	.loc	5 31 92
	add_s	$8, $10, $8
	.loc	5 31 136
	sub_s	$10, $f5, $f5
	.loc	5 31 114
	add_s	$8, $8, $9
	.loc	5 31 136
	add_s	$8, $8, $10
	.loc	5 32 17
	c_eq_s	$8, $zero
	bc1t	.trax_main.180.d
	.loc	5 32 48
	add_s	$8, $f8, $f10
.trax_main.179:
	.loc	5 32 17
	j	.trax_main.181
	lw	$f1, 40($sp)
.trax_main.180:
	.loc	5 32 48
	add_s	$8, $f8, $f10
.trax_main.180.d:
	and_m	$9, $f5, $f16
	.loc	5 32 65
	add_s	$8, $8, $9
	c_olt_s	$zero, $8
	lw	$23, 60($sp)
	move	$f1, $23
	movf	$f1, $zero, $fcc0
.trax_main.181:
	c_ole_s	$zero, $f13
	lw	$23, 60($sp)
	move	$8, $23
	movf	$8, $zero, $fcc0
	lw	$9, 40($sp)
	movz	$8, $9, $f1
	.loc	8 79 34
	bnez	$8, .trax_main.183.d
	FPINV	$f23, $f5
.trax_main.182:
	lw	$9, 64($sp)
	lw	$11, 4($sp)
	lw	$13, 40($sp)
	lw	$4, 40($sp)
	j	.trax_main.248
	lw	$f31, 72($sp)
.trax_main.183:
	FPINV	$f23, $f5
.trax_main.183.d:
	FPINV	$f21, $f2
	FPINV	$10, $f0
	c_olt_s	$f23, $zero
	lw	$8, 40($sp)
	lw	$f18, 20($sp)
	move	$4, $8
	movt	$4, $f18, $fcc0
	c_olt_s	$f21, $zero
	move	$6, $8
	movt	$6, $f18, $fcc0
	c_olt_s	$10, $zero
	move	$1, $8
	movt	$1, $f18, $fcc0
	move	$24, $1
	subu	$12, $f18, $24
	lw	$f28, 76($sp)
	sw	$12, 44($sp)
	sw	$24, 56($sp)
	subu	$24, $f28, $6
	sw	$24, 48($sp)
	.loc	5 71 75
	addu	$8, $3, $12
	lw	$19, 80($sp)
	subu	$1, $19, $4
	sw	$1, 52($sp)
	.loc	5 72 79
	addu	$9, $3, $24
	.loc	5 71 75
	LOAD	$8, $8, 0
	lw	$f1, 56($sp)
	.loc	5 71 29
	addu	$11, $3, $f1
	.loc	5 73 79
	addu	$12, $3, $1
	.loc	5 72 79
	LOAD	$9, $9, 0
	addu	$24, $3, $6
	.loc	5 71 29
	LOAD	$13, $11, 0
	.loc	5 73 79
	LOAD	$11, $12, 0
	addu	$f1, $3, $4
	.loc	5 72 34
	LOAD	$27, $24, 1
	.loc	5 73 34
	LOAD	$f1, $f1, 2
	.loc	5 71 81
	sub_s	$12, $8, $f27
	.loc	5 72 85
	sub_s	$8, $9, $f29
	.loc	5 71 35
	sub_s	$1, $13, $f27
	.loc	5 73 85
	sub_s	$11, $11, $f30
	.loc	5 71 92
	mul_s	$9, $12, $10
	.loc	5 72 39
	sub_s	$f6, $27, $f29
	.loc	5 72 96
	mul_s	$8, $8, $f21
	.loc	5 73 39
	sub_s	$f4, $f1, $f30
	.loc	5 71 46
	mul_s	$f1, $1, $10
	.loc	5 73 96
	mul_s	$24, $11, $f23
	mul_s	$9, $9, $f12
	.loc	5 72 50
	mul_s	$f6, $f6, $f21
	mul_s	$8, $8, $f12
	.loc	5 73 50
	mul_s	$f4, $f4, $f23
	FPMAX	$f8, $f1, $zero
	mul_s	$11, $24, $f12
	.loc	5 76 36
	FPMIN	$12, $9, $f13
	.loc	5 75 36
	FPMAX	$f6, $f6, $f8
	.loc	5 76 36
	FPMIN	$13, $8, $12
	.loc	5 75 36
	FPMAX	$12, $f4, $f6
	.loc	5 76 36
	FPMIN	$13, $11, $13
	.loc	5 87 12
	c_ole_s	$12, $13
	bc1t	.trax_main.185.d
	.loc	6 10 25
	c_ole_s	$f3, $12
.trax_main.184:
	lw	$9, 64($sp)
	lw	$11, 4($sp)
	lw	$13, 40($sp)
	lw	$4, 40($sp)
	.loc	5 87 12
	j	.trax_main.248
	lw	$f31, 72($sp)
.trax_main.185:
	.loc	6 10 25
	c_ole_s	$f3, $12
.trax_main.185.d:
	bc1f	.trax_main.187.d
	xori	$15, $f17, 1
.trax_main.186:
	lw	$9, 64($sp)
	lw	$11, 4($sp)
	lw	$13, 40($sp)
	lw	$4, 40($sp)
	j	.trax_main.248
	lw	$f31, 72($sp)
.trax_main.187:
	xori	$15, $f17, 1
.trax_main.187.d:
	addiu	$f1, $f17, 1
	xori	$24, $f17, 2
	move	$8, $f5
	movz	$8, $f2, $15
	lw	$f18, 40($sp)
	movz	$f1, $f18, $24
	movz	$8, $f0, $f17
	addiu	$14, $f1, 1
	xori	$26, $f1, 2
	lw	$9, 40($sp)
	movz	$14, $9, $26
	c_olt_s	$8, $zero
	move	$25, $14
	movt	$25, $f1, $fcc0
	movt	$f1, $14, $fcc0
	xori	$27, $f1, 1
	xori	$11, $25, 1
	move	$26, $f5
	movz	$26, $f2, $27
	movz	$f5, $f2, $11
	movz	$26, $f0, $f1
	movz	$f5, $f0, $25
	.loc	9 48 16
	div_s	$f9, $26, $8
	div_s	$13, $f5, $8
	FPINV	$14, $8
	xori	$f2, $f1, 1
	xori	$f0, $f17, 1
	xori	$f4, $25, 1
	move	$15, $f30
	movz	$15, $f29, $f2
	move	$26, $f30
	movz	$26, $f29, $f0
	move	$27, $f30
	movz	$27, $f29, $f4
	movz	$15, $f27, $f1
	movz	$26, $f27, $f17
	movz	$27, $f27, $25
	.loc	8 89 39
	addiu	$f0, $sp, 720
	lw	$11, 40($sp)
	lw	$f11, 40($sp)
.trax_main.188:
	sll	$f2, $11, 3
	.loc	8 82 30
	addu	$f14, $3, $f2
	.loc	8 83 27
	LOAD	$8, $f14, 6
	.loc	8 85 21
	bgez	$8, .trax_main.200
	nop
.trax_main.189:
	LOAD	$f2, $f14, 7
	sll	$f18, $f2, 3
	.loc	8 86 51
	addu	$1, $3, $f18
	lw	$12, 44($sp)
	.loc	5 71 75
	addu	$f6, $1, $12
	lw	$24, 48($sp)
	.loc	5 72 79
	addu	$f5, $1, $24
	.loc	5 71 75
	LOAD	$f4, $f6, 0
	lw	$f14, 56($sp)
	.loc	5 71 29
	addu	$f10, $1, $f14
	lw	$f8, 52($sp)
	.loc	5 73 79
	addu	$f8, $1, $f8
	.loc	5 72 79
	LOAD	$f14, $f5, 0
	addu	$9, $1, $6
	.loc	5 71 29
	LOAD	$f18, $f10, 0
	.loc	5 73 79
	LOAD	$f15, $f8, 0
	addu	$19, $1, $4
	.loc	5 72 34
	LOAD	$11, $9, 1
	.loc	5 73 34
	LOAD	$8, $19, 2
	.loc	5 71 81
	sub_s	$f4, $f4, $f27
	.loc	5 72 85
	sub_s	$f14, $f14, $f29
	.loc	5 71 35
	sub_s	$12, $f18, $f27
	.loc	5 73 85
	sub_s	$f15, $f15, $f30
	.loc	5 71 92
	mul_s	$f18, $f4, $10
	.loc	5 72 39
	sub_s	$11, $11, $f29
	.loc	5 72 96
	mul_s	$f14, $f14, $f21
	.loc	5 73 39
	sub_s	$8, $8, $f30
	.loc	5 71 46
	mul_s	$12, $12, $10
	.loc	5 73 96
	mul_s	$24, $f15, $f23
	mul_s	$f15, $f18, $f12
	.loc	5 72 50
	mul_s	$11, $11, $f21
	mul_s	$f14, $f14, $f12
	.loc	5 73 50
	mul_s	$8, $8, $f23
	FPMAX	$12, $12, $zero
	mul_s	$f18, $24, $f12
	.loc	5 76 36
	FPMIN	$24, $f15, $f13
	.loc	5 75 36
	FPMAX	$11, $11, $12
	.loc	5 76 36
	FPMIN	$12, $f14, $24
	.loc	5 75 36
	FPMAX	$8, $8, $11
	.loc	5 76 36
	FPMIN	$f18, $f18, $12
	c_ole_s	$8, $f18
	movf	$8, $f3, $fcc0
	.loc	8 88 17
	c_olt_s	$8, $f3
	bc1f	.trax_main.194.d
	.loc	8 93 17
	c_olt_s	$8, $f3
.trax_main.191:
	.loc	5 71 75
	LOAD	$f4, $f6, 8
	.loc	5 72 79
	LOAD	$f15, $f5, 8
	.loc	5 71 29
	LOAD	$f18, $f10, 8
	.loc	5 73 79
	LOAD	$f14, $f8, 8
	.loc	5 72 34
	LOAD	$12, $9, 9
	.loc	5 73 34
	LOAD	$11, $19, 10
	.loc	5 71 81
	sub_s	$1, $f4, $f27
	.loc	5 72 85
	sub_s	$f15, $f15, $f29
	.loc	5 71 35
	sub_s	$24, $f18, $f27
	.loc	5 73 85
	sub_s	$f18, $f14, $f30
	.loc	5 71 92
	mul_s	$f14, $1, $10
	.loc	5 72 39
	sub_s	$12, $12, $f29
	.loc	5 72 96
	mul_s	$f15, $f15, $f21
	.loc	5 73 39
	sub_s	$11, $11, $f30
	.loc	5 71 46
	mul_s	$24, $24, $10
	.loc	5 73 96
	mul_s	$1, $f18, $f23
	mul_s	$f18, $f14, $f12
	.loc	5 72 50
	mul_s	$12, $12, $f21
	mul_s	$f15, $f15, $f12
	.loc	5 73 50
	mul_s	$11, $11, $f23
	FPMAX	$f4, $24, $zero
	mul_s	$24, $1, $f12
	.loc	5 76 36
	FPMIN	$1, $f18, $f13
	.loc	5 75 36
	FPMAX	$12, $12, $f4
	.loc	5 76 36
	FPMIN	$1, $f15, $1
	.loc	5 75 36
	FPMAX	$f18, $11, $12
	.loc	5 76 36
	FPMIN	$11, $24, $1
	c_ole_s	$f18, $11
	movf	$f18, $f3, $fcc0
	.loc	8 88 23
	c_olt_s	$f18, $f3
	bc1f	.trax_main.194
	addiu	$11, $f2, 1
.trax_main.193:
	sll	$8, $f11, 2
	.loc	8 89 23
	addu	$8, $f0, $8
	sw	$11, 0($8)
	addiu	$f11, $f11, 1
	.loc	8 90 24
	j	.trax_main.188
	move	$11, $f2
.trax_main.194:
	.loc	8 93 17
	c_olt_s	$8, $f3
.trax_main.194.d:
	bc1t	.trax_main.199.d
	addiu	$11, $f2, 1
.trax_main.196:
	LOAD	$f4, $f6, 8
	LOAD	$f15, $f5, 8
	LOAD	$12, $f10, 8
	LOAD	$f14, $f8, 8
	LOAD	$11, $9, 9
	LOAD	$9, $19, 10
	sub_s	$f5, $f4, $f27
	sub_s	$f15, $f15, $f29
	sub_s	$12, $12, $f27
	sub_s	$f18, $f14, $f30
	mul_s	$f8, $f5, $10
	sub_s	$11, $11, $f29
	mul_s	$f15, $f15, $f21
	sub_s	$9, $9, $f30
	mul_s	$12, $12, $10
	mul_s	$24, $f18, $f23
	mul_s	$f14, $f8, $f12
	mul_s	$11, $11, $f21
	mul_s	$f15, $f15, $f12
	mul_s	$9, $9, $f23
	FPMAX	$12, $12, $zero
	mul_s	$f18, $24, $f12
	FPMIN	$24, $f14, $f13
	FPMAX	$11, $11, $12
	FPMIN	$12, $f15, $24
	FPMAX	$f14, $9, $11
	FPMIN	$f18, $f18, $12
	c_ole_s	$f14, $f18
	movf	$f14, $f3, $fcc0
	.loc	8 93 23
	c_olt_s	$f14, $f3
	bc1t	.trax_main.199.d
	addiu	$11, $f2, 1
.trax_main.198:
	lw	$9, 64($sp)
	j	.trax_main.245
	lw	$f31, 72($sp)
.trax_main.199:
	addiu	$11, $f2, 1
.trax_main.199.d:
	c_olt_s	$8, $f3
	.loc	8 94 24
	j	.trax_main.188
	movt	$11, $f2, $fcc0
.trax_main.200:
	.loc	8 98 33
	blez	$8, .trax_main.202
	.loc	8 84 27
	LOAD	$f5, $f14, 7
.trax_main.201:
	move	$f2, $f5
	move	$f8, $f5
	move	$f10, $f5
	move	$f20, $f5
	.loc	8 98 33
	j	.trax_main.203
	lw	$f22, 40($sp)
.trax_main.202:
	lw	$9, 64($sp)
	j	.trax_main.245
	lw	$f31, 72($sp)
.trax_main.203:
	.loc	7 184 34
	addu	$24, $f20, $25
	.loc	7 184 50
	addu	$1, $f20, $f17
	.loc	7 184 18
	addu	$9, $f20, $f1
	.loc	7 187 43
	LOAD	$f6, $24, 6
	.loc	7 185 43
	LOAD	$f4, $24, 0
	.loc	7 186 63
	LOAD	$f14, $1, 3
	.loc	7 185 63
	LOAD	$f15, $1, 0
	.loc	7 187 63
	LOAD	$f18, $1, 6
	.loc	7 186 43
	LOAD	$1, $24, 3
	.loc	7 186 23
	LOAD	$11, $9, 3
	.loc	7 185 23
	LOAD	$16, $9, 0
	.loc	7 187 23
	LOAD	$19, $9, 6
	.loc	7 191 54
	sub_s	$9, $f6, $f4
	.loc	7 191 102
	sub_s	$24, $f14, $f15
	.loc	7 191 65
	sub_s	$f6, $f18, $f15
	.loc	7 191 91
	sub_s	$12, $1, $f4
	.loc	7 191 80
	sub_s	$11, $11, $16
	.loc	7 191 43
	sub_s	$1, $19, $16
	.loc	4 31 21
	mul_s	$f4, $9, $24
	.loc	4 31 33
	mul_s	$f14, $f6, $12
	.loc	4 31 44
	mul_s	$f6, $f6, $11
	.loc	4 31 56
	mul_s	$f15, $1, $24
	.loc	4 31 33
	sub_s	$f4, $f4, $f14
	.loc	4 31 56
	sub_s	$f6, $f6, $f15
	.loc	4 31 67
	mul_s	$24, $1, $12
	.loc	4 31 79
	mul_s	$1, $9, $11
	.loc	4 27 73
	mul_s	$f4, $f4, $f4
	.loc	4 27 85
	mul_s	$f6, $f6, $f6
	.loc	4 31 79
	sub_s	$1, $24, $1
	.loc	4 27 85
	add_s	$f4, $f4, $f6
	.loc	4 27 97
	mul_s	$1, $1, $1
	add_s	$1, $f4, $1
	.loc	7 192 29
	c_eq_s	$1, $zero
	bc1f	.trax_main.205.d
	addu	$24, $f10, $f17
.trax_main.204:
	lw	$9, 64($sp)
	j	.trax_main.242
	lw	$f31, 72($sp)
.trax_main.205:
	addu	$24, $f10, $f17
.trax_main.205.d:
	LOAD	$f4, $24, 6
	LOAD	$1, $24, 3
	addu	$11, $f10, $f1
	addu	$24, $f10, $25
	LOAD	$f14, $11, 6
	LOAD	$f15, $24, 3
	LOAD	$f6, $24, 6
	LOAD	$24, $11, 3
	.loc	7 197 58
	sub_s	$f18, $f4, $26
	.loc	7 196 58
	sub_s	$1, $1, $26
	.loc	7 197 22
	sub_s	$f4, $f14, $15
	.loc	7 200 29
	mul_s	$f14, $f9, $f18
	.loc	7 196 40
	sub_s	$f15, $f15, $27
	.loc	7 199 51
	mul_s	$9, $13, $1
	.loc	7 197 40
	sub_s	$11, $f6, $27
	.loc	7 200 51
	mul_s	$f18, $13, $f18
	.loc	7 196 22
	sub_s	$12, $24, $15
	.loc	7 199 29
	mul_s	$24, $f9, $1
	.loc	7 200 29
	sub_s	$19, $f4, $f14
	.loc	7 199 51
	sub_s	$f6, $f15, $9
	.loc	7 200 51
	sub_s	$f31, $11, $f18
	.loc	7 199 29
	sub_s	$9, $12, $24
	.loc	7 143 19
	mul_s	$16, $19, $f6
	.loc	7 143 27
	mul_s	$f18, $f31, $9
	sub_s	$f28, $16, $f18
	.loc	7 144 23
	c_eq_s	$f28, $zero
	bc1f	.trax_main.208
	.loc	7 133 26
	mul_s	$f4, $18, $19
.trax_main.207:
	.loc	7 133 44
	mul_s	$f14, $18, $f6
	.loc	7 133 26
	mul_s	$12, $18, $f31
	.loc	7 133 44
	mul_s	$11, $18, $9
	.loc	7 134 27
	sub_s	$f15, $f4, $19
	.loc	7 134 47
	sub_s	$24, $f14, $f6
	.loc	7 134 27
	sub_s	$1, $12, $f31
	.loc	7 134 47
	sub_s	$20, $11, $9
	.loc	7 134 27
	sub_s	$fp, $f4, $f15
	.loc	7 134 47
	sub_s	$f14, $f14, $24
	.loc	7 134 27
	sub_s	$f26, $12, $1
	.loc	7 134 47
	sub_s	$f4, $11, $20
	.loc	7 135 20
	sub_s	$19, $19, $fp
	.loc	7 136 34
	mul_s	$f15, $fp, $f14
	.loc	7 135 20
	sub_s	$21, $f31, $f26
	.loc	7 136 34
	mul_s	$11, $f26, $f4
	.loc	7 135 33
	sub_s	$f6, $f6, $f14
	.loc	7 136 34
	sub_s	$f15, $16, $f15
	.loc	7 136 45
	mul_s	$f14, $19, $f14
	.loc	7 135 33
	sub_s	$1, $9, $f4
	.loc	7 136 34
	sub_s	$f18, $f18, $11
	.loc	7 136 45
	mul_s	$f4, $21, $f4
	sub_s	$f14, $f15, $f14
	.loc	7 136 56
	mul_s	$f15, $fp, $f6
	.loc	7 136 45
	sub_s	$f4, $f18, $f4
	.loc	7 136 56
	mul_s	$9, $f26, $1
	.loc	7 136 17
	mul_s	$f18, $19, $f6
	.loc	7 136 56
	sub_s	$f14, $f14, $f15
	.loc	7 136 17
	mul_s	$f6, $21, $1
	.loc	7 136 56
	sub_s	$f4, $f4, $9
	sub_s	$f14, $f18, $f14
	sub_s	$f4, $f6, $f4
	.loc	7 145 60
	sub_s	$f28, $f14, $f4
.trax_main.208:
	addu	$1, $f8, $f17
	LOAD	$f4, $1, 0
	LOAD	$f6, $1, 6
	addu	$24, $f8, $f1
	addu	$1, $f8, $25
	LOAD	$f15, $24, 0
	LOAD	$f18, $1, 6
	LOAD	$f14, $1, 0
	LOAD	$1, $24, 6
	.loc	7 195 58
	sub_s	$9, $f4, $26
	sub_s	$f4, $f6, $26
	.loc	7 195 22
	sub_s	$f6, $f15, $15
	.loc	7 198 29
	mul_s	$f15, $f9, $9
	sub_s	$f18, $f18, $27
	mul_s	$11, $13, $f4
	.loc	7 195 40
	sub_s	$f14, $f14, $27
	.loc	7 198 51
	mul_s	$9, $13, $9
	sub_s	$12, $1, $15
	mul_s	$f4, $f9, $f4
	.loc	7 198 29
	sub_s	$fp, $f6, $f15
	sub_s	$f6, $f18, $11
	.loc	7 198 51
	sub_s	$f26, $f14, $9
	sub_s	$9, $12, $f4
	.loc	7 143 19
	mul_s	$16, $fp, $f6
	.loc	7 143 27
	mul_s	$f18, $f26, $9
	sub_s	$19, $16, $f18
	.loc	7 144 23
	c_eq_s	$19, $zero
	bc1f	.trax_main.211
	.loc	7 133 26
	mul_s	$f4, $18, $fp
.trax_main.210:
	mul_s	$f14, $18, $f6
	mul_s	$24, $18, $f26
	mul_s	$1, $18, $9
	.loc	7 134 27
	sub_s	$f15, $f4, $fp
	sub_s	$11, $f14, $f6
	sub_s	$12, $24, $f26
	sub_s	$20, $1, $9
	sub_s	$19, $f4, $f15
	sub_s	$f15, $f14, $11
	sub_s	$f31, $24, $12
	sub_s	$f4, $1, $20
	.loc	7 135 20
	sub_s	$21, $fp, $19
	.loc	7 136 34
	mul_s	$11, $19, $f15
	.loc	7 135 20
	sub_s	$fp, $f26, $f31
	.loc	7 136 34
	mul_s	$12, $f31, $f4
	sub_s	$f14, $f6, $f15
	sub_s	$11, $16, $11
	.loc	7 136 45
	mul_s	$f15, $21, $f15
	sub_s	$f6, $9, $f4
	.loc	7 136 34
	sub_s	$9, $f18, $12
	.loc	7 136 45
	mul_s	$f4, $fp, $f4
	sub_s	$f15, $11, $f15
	.loc	7 136 56
	mul_s	$f18, $19, $f14
	.loc	7 136 45
	sub_s	$f4, $9, $f4
	.loc	7 136 56
	mul_s	$9, $f31, $f6
	.loc	7 136 17
	mul_s	$f14, $21, $f14
	.loc	7 136 56
	sub_s	$f18, $f15, $f18
	.loc	7 136 17
	mul_s	$f6, $fp, $f6
	.loc	7 136 56
	sub_s	$f4, $f4, $9
	sub_s	$f14, $f14, $f18
	sub_s	$f4, $f6, $f4
	.loc	7 145 60
	sub_s	$19, $f14, $f4
.trax_main.211:
	addu	$f6, $f2, $f17
	LOAD	$f4, $f6, 3
	LOAD	$f6, $f6, 0
	addu	$24, $f2, $f1
	addu	$f15, $f2, $25
	LOAD	$f14, $24, 3
	LOAD	$9, $f15, 0
	LOAD	$f15, $f15, 3
	LOAD	$1, $24, 0
	sub_s	$11, $f4, $26
	sub_s	$f4, $f6, $26
	sub_s	$f14, $f14, $15
	mul_s	$f18, $f9, $11
	sub_s	$f6, $9, $27
	mul_s	$9, $13, $f4
	sub_s	$f15, $f15, $27
	mul_s	$11, $13, $11
	sub_s	$12, $1, $15
	mul_s	$f4, $f9, $f4
	sub_s	$f26, $f14, $f18
	sub_s	$f18, $f6, $9
	sub_s	$f31, $f15, $11
	sub_s	$f6, $12, $f4
	.loc	7 143 19
	mul_s	$fp, $f26, $f18
	.loc	7 143 27
	mul_s	$16, $f31, $f6
	sub_s	$9, $fp, $16
	.loc	7 144 23
	c_eq_s	$9, $zero
	bc1f	.trax_main.214
	mul_s	$f14, $18, $f26
.trax_main.213:
	mul_s	$f15, $18, $f18
	mul_s	$1, $18, $f31
	mul_s	$24, $18, $f6
	sub_s	$9, $f14, $f26
	sub_s	$11, $f15, $f18
	sub_s	$f4, $1, $f31
	sub_s	$12, $24, $f6
	sub_s	$9, $f14, $9
	sub_s	$f15, $f15, $11
	sub_s	$21, $1, $f4
	sub_s	$f4, $24, $12
	sub_s	$f26, $f26, $9
	.loc	7 136 34
	mul_s	$12, $9, $f15
	sub_s	$f31, $f31, $21
	mul_s	$11, $21, $f4
	sub_s	$f14, $f18, $f15
	sub_s	$f18, $fp, $12
	.loc	7 136 45
	mul_s	$12, $f26, $f15
	sub_s	$f6, $f6, $f4
	.loc	7 136 34
	sub_s	$11, $16, $11
	.loc	7 136 45
	mul_s	$f4, $f31, $f4
	sub_s	$f15, $f18, $12
	.loc	7 136 56
	mul_s	$f18, $9, $f14
	.loc	7 136 45
	sub_s	$f4, $11, $f4
	.loc	7 136 56
	mul_s	$11, $21, $f6
	.loc	7 136 17
	mul_s	$9, $f26, $f14
	.loc	7 136 56
	sub_s	$12, $f15, $f18
	.loc	7 136 17
	mul_s	$f6, $f31, $f6
	.loc	7 136 56
	sub_s	$f4, $f4, $11
	sub_s	$f14, $9, $12
	sub_s	$f4, $f6, $f4
	.loc	7 145 60
	sub_s	$9, $f14, $f4
.trax_main.214:
	.loc	7 204 14
	c_olt_s	$f28, $zero
	bc1t	.trax_main.221
	.loc	7 204 26
	c_olt_s	$19, $zero
.trax_main.216:
	bc1t	.trax_main.221
	.loc	7 204 38
	c_olt_s	$9, $zero
.trax_main.218:
	bc1f	.trax_main.228.d
	.loc	7 206 21
	add_s	$f18, $f28, $19
.trax_main.221:
	.loc	7 204 52
	c_olt_s	$zero, $f28
	bc1f	.trax_main.223.d
	.loc	7 204 64
	c_olt_s	$zero, $19
.trax_main.222:
	lw	$9, 64($sp)
	.loc	7 204 52
	j	.trax_main.242
	lw	$f31, 72($sp)
.trax_main.223:
	.loc	7 204 64
	c_olt_s	$zero, $19
.trax_main.223.d:
	bc1f	.trax_main.225.d
	.loc	7 204 76
	c_olt_s	$zero, $9
.trax_main.224:
	lw	$9, 64($sp)
	.loc	7 204 64
	j	.trax_main.242
	lw	$f31, 72($sp)
.trax_main.225:
	.loc	7 204 76
	c_olt_s	$zero, $9
.trax_main.225.d:
	bc1f	.trax_main.228.d
	.loc	7 206 21
	add_s	$f18, $f28, $19
.trax_main.226:
	lw	$9, 64($sp)
	.loc	7 204 76
	j	.trax_main.242
	lw	$f31, 72($sp)
.trax_main.228:
	.loc	7 206 21
	add_s	$f18, $f28, $19
.trax_main.228.d:
	.loc	7 206 25
	add_s	$f6, $f18, $9
	.loc	7 207 17
	and_m	$f18, $f6, $f16
	.loc	7 207 24
	c_olt_s	$zero, $f18
	bc1t	.trax_main.230.d
	.loc	7 211 22
	c_olt_s	$f6, $zero
.trax_main.229:
	lw	$9, 64($sp)
	.loc	7 207 24
	j	.trax_main.242
	lw	$f31, 72($sp)
.trax_main.230:
	.loc	7 211 22
	c_olt_s	$f6, $zero
.trax_main.230.d:
	bc1f	.trax_main.232
	mul	$f4, $f22, $17
.trax_main.231:
	addu	$f4, $f5, $f4
	addu	$f4, $f4, $f17
	LOAD	$f14, $f4, 0
	LOAD	$f15, $f4, 3
	LOAD	$f4, $f4, 6
	sub_s	$f14, $f14, $26
	sub_s	$f15, $f15, $26
	mul_s	$f14, $14, $f14
	mul_s	$f15, $14, $f15
	sub_s	$f4, $f4, $26
	mul_s	$f14, $f28, $f14
	mul_s	$f15, $19, $f15
	mul_s	$f4, $14, $f4
	add_s	$f14, $f14, $f15
	mul_s	$f4, $9, $f4
	add_s	$f4, $f14, $f4
	.loc	7 211 30
	j	.trax_main.233
	neg_s	$11, $f4
.trax_main.232:
	mul	$11, $f22, $17
	addu	$11, $f5, $11
	addu	$11, $11, $f17
	LOAD	$12, $11, 0
	LOAD	$24, $11, 3
	LOAD	$11, $11, 6
	sub_s	$12, $12, $26
	sub_s	$24, $24, $26
	.loc	7 209 24
	mul_s	$12, $14, $12
	.loc	7 209 41
	mul_s	$24, $14, $24
	sub_s	$1, $11, $26
	.loc	7 210 26
	mul_s	$11, $f28, $12
	.loc	7 210 35
	mul_s	$12, $19, $24
	.loc	7 209 58
	mul_s	$24, $14, $1
	.loc	7 210 35
	add_s	$11, $11, $12
	.loc	7 210 44
	mul_s	$12, $9, $24
	add_s	$11, $11, $12
.trax_main.233:
	.loc	7 212 30
	neg_s	$12, $f6
	c_olt_s	$f6, $zero
	movf	$12, $f6, $fcc0
	mul_s	$24, $zero, $12
	.loc	7 213 23
	c_olt_s	$24, $11
	bc1t	.trax_main.235.d
	.loc	7 213 42
	mul_s	$12, $f13, $12
.trax_main.234:
	lw	$9, 64($sp)
	.loc	7 213 23
	j	.trax_main.242
	lw	$f31, 72($sp)
.trax_main.235:
	.loc	7 213 42
	mul_s	$12, $f13, $12
.trax_main.235.d:
	c_ole_s	$11, $12
	bc1t	.trax_main.237.d
	mul	$11, $f22, $17
.trax_main.236:
	lw	$9, 64($sp)
	j	.trax_main.242
	lw	$f31, 72($sp)
.trax_main.237:
	mul	$11, $f22, $17
.trax_main.237.d:
	addu	$f4, $f5, $11
	addu	$11, $f4, $f17
	LOAD	$24, $11, 0
	LOAD	$1, $11, 3
	LOAD	$11, $11, 6
	addu	$f18, $f4, $25
	LOAD	$12, $f18, 0
	LOAD	$f15, $f18, 3
	addu	$f14, $f4, $f1
	LOAD	$20, $f18, 6
	sub_s	$21, $24, $26
	sub_s	$f18, $1, $26
	LOAD	$f4, $f14, 0
	LOAD	$22, $f14, 3
	sub_s	$f31, $11, $26
	LOAD	$16, $f14, 6
	sub_s	$23, $12, $27
	mul_s	$f14, $13, $21
	sub_s	$11, $f15, $27
	mul_s	$1, $13, $f18
	sub_s	$20, $20, $27
	mul_s	$f15, $13, $f31
	mul_s	$fp, $14, $21
	mul_s	$f26, $14, $f18
	sub_s	$f4, $f4, $15
	mul_s	$21, $f9, $21
	sub_s	$22, $22, $15
	mul_s	$12, $f9, $f18
	sub_s	$24, $23, $f14
	sub_s	$1, $11, $1
	mul_s	$f18, $14, $f31
	sub_s	$16, $16, $15
	mul_s	$23, $f9, $f31
	sub_s	$f14, $20, $f15
	.loc	7 219 38
	and_m	$f15, $fp, $f16
	.loc	7 219 49
	and_m	$20, $f26, $f16
	sub_s	$11, $f4, $21
	sub_s	$12, $22, $12
	.loc	7 221 38
	and_m	$f4, $24, $f16
	.loc	7 221 49
	and_m	$21, $1, $f16
	.loc	7 219 49
	FPMAX	$1, $f15, $20
	.loc	7 219 61
	and_m	$f15, $f18, $f16
	sub_s	$24, $16, $23
	.loc	7 221 49
	FPMAX	$f4, $f4, $21
	.loc	7 221 61
	and_m	$f14, $f14, $f16
	.loc	7 219 61
	FPMAX	$16, $1, $f15
	.loc	7 220 38
	and_m	$11, $11, $f16
	.loc	7 220 49
	and_m	$12, $12, $f16
	.loc	7 221 61
	FPMAX	$20, $f4, $f14
	.loc	7 220 49
	FPMAX	$11, $11, $12
	.loc	7 220 61
	and_m	$12, $24, $f16
	.loc	7 224 49
	add_s	$f15, $20, $16
	.loc	7 220 61
	FPMAX	$f4, $11, $12
	lw	$f31, 72($sp)
	mul_s	$f14, $f31, $f4
	mul_s	$f15, $f25, $f15
	.loc	7 223 49
	add_s	$11, $f4, $16
	FPINV	$f6, $f6
	.loc	7 225 56
	mul_s	$f14, $f14, $20
	.loc	7 225 75
	mul_s	$f15, $f15, $f4
	mul_s	$11, $f25, $11
	add_s	$f14, $f14, $f15
	.loc	7 225 94
	mul_s	$f15, $11, $20
	.loc	7 226 37
	and_m	$11, $f28, $f16
	.loc	7 226 47
	and_m	$12, $19, $f16
	FPMAX	$11, $11, $12
	.loc	7 226 58
	and_m	$12, $9, $f16
	.loc	7 225 94
	add_s	$f14, $f14, $f15
	.loc	7 226 58
	FPMAX	$f4, $11, $12
	mul_s	$f15, $f19, $f4
	lw	$11, 68($sp)
	mul_s	$11, $11, $f14
	.loc	7 227 55
	mul_s	$f14, $f15, $16
	.loc	7 227 74
	mul_s	$f15, $11, $16
	mul_s	$12, $f19, $16
	mul_s	$11, $f28, $fp
	mul_s	$24, $19, $f26
	add_s	$f14, $f14, $f15
	.loc	7 227 93
	mul_s	$f15, $12, $f4
	add_s	$11, $11, $24
	mul_s	$9, $9, $f18
	add_s	$f14, $f14, $f15
	add_s	$11, $11, $9
	lw	$9, 64($sp)
	mul_s	$f14, $9, $f14
	.loc	7 227 108
	and_m	$f18, $f6, $f16
	.loc	7 216 26
	mul_s	$f15, $11, $f6
	.loc	7 227 108
	mul_s	$f14, $f14, $f18
	.loc	7 228 19
	c_olt_s	$f14, $f15
	bc1f	.trax_main.242
	.loc	6 10 25
	c_olt_s	$f15, $f3
.trax_main.239:
	bc1f	.trax_main.242.d
	addiu	$f22, $f22, 1
.trax_main.240:
	lw	$11, 4($sp)
	lw	$13, 60($sp)
	j	.trax_main.248
	lw	$4, 40($sp)
.trax_main.242:
	addiu	$f22, $f22, 1
.trax_main.242.d:
	addiu	$f20, $f20, 11
	addiu	$f10, $f10, 11
	addiu	$f8, $f8, 11
	.loc	8 98 33
	beq	$f22, $8, .trax_main.245
	addiu	$f2, $f2, 11
.trax_main.243:
	sw	$9, 64($sp)
	j	.trax_main.203
	sw	$f31, 72($sp)
.trax_main.245:
	.loc	8 103 19
	bnez	$f11, .trax_main.247.d
	sll	$f4, $f11, 2
.trax_main.246:
	lw	$11, 4($sp)
	lw	$13, 40($sp)
	j	.trax_main.248
	lw	$4, 40($sp)
.trax_main.247:
	sll	$f4, $f11, 2
.trax_main.247.d:
	addu	$f4, $f0, $f4
	.loc	8 105 22
	lw	$11, -4($f4)
	addiu	$f11, $f11, -1
	sw	$9, 64($sp)
	j	.trax_main.188
	sw	$f31, 72($sp)
.trax_main.248:
	lw	$4, 40($sp)
	movn	$11, $4, $13
.trax_main.249:
	.loc	7 70 54
	LOAD	$12, $f24, 10
	lw	$f10, 28($sp)
	mul_s	$10, $f10, $11
	lw	$8, 36($sp)
	mul	$11, $12, $8
	lw	$f0, 32($sp)
	.loc	3 28 90
	addu	$13, $f0, $11
	.loc	4 53 63
	LOAD	$11, $13, 4
	.loc	4 53 79
	LOAD	$12, $13, 5
	.loc	4 53 95
	LOAD	$13, $13, 6
	lw	$f9, 24($sp)
	add_s	$10, $f9, $10
	.loc	4 25 78
	mul_s	$6, $11, $10
	.loc	4 25 87
	mul_s	$f1, $12, $10
	.loc	4 25 96
	mul_s	$f2, $13, $10
	lw	$20, 12($sp)
.trax_main.250:
	lw	$20, 12($sp)
	FPMIN	$10, $6, $20
	lw	$f6, 0($sp)
	lw	$f18, 20($sp)
	mul	$13, $f6, $f18
	FPMAX	$12, $10, $zero
	lw	$11, 16($sp)
	.loc	4 58 22
	addu	$10, $11, $13
	FPMIN	$13, $f1, $20
	.loc	4 59 20
	STORE	$10, $12, 0
	FPMAX	$12, $13, $zero
	FPMIN	$13, $f2, $20
	.loc	4 60 20
	STORE	$10, $12, 1
	FPMAX	$12, $13, $zero
	.loc	4 61 20
	STORE	$10, $12, 2
	.loc	1 15 69
	ATOMIC_INC	$f6, $zero
	lw	$f20, 8($sp)
	.loc	1 15 47
	slt	$10, $f6, $f20
	beqz	$10, .trax_main.253
	sw	$f6, 0($sp)
.trax_main.251:
	lw	$f5, 204($sp)
	lw	$f6, 0($sp)
	sw	$f20, 8($sp)
	sw	$11, 16($sp)
	sw	$f9, 24($sp)
	sw	$f10, 28($sp)
	sw	$f0, 32($sp)
	sw	$8, 36($sp)
	sw	$9, 64($sp)
	sw	$f31, 72($sp)
	j	.trax_main.3
	sw	$f7, 104($sp)
.trax_main.253:
	jr	$ra
	addiu	$sp, $sp, 976
.TRaX_INIT:
