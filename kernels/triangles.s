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
	.file	7 "runtime/fmath.h"
	.file	8 "runtime/scene.h"
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -896
	.loc	1 14 30
	ATOMIC_INC	$9, $zero
	.loc	2 91 50
	LOAD	$f13, $zero, 10
	.loc	3 32 67
	LOAD	$f10, $zero, 11
	.loc	2 92 49
	LOAD	$f9, $zero, 12
	.loc	2 84 48
	LOAD	$22, $zero, 1
	.loc	2 85 48
	LOAD	$f12, $zero, 4
	.loc	4 53 63
	LOAD	$7, $f13, 12
	sw	$7, 112($sp)
	LOAD	$f5, $f13, 15
	sw	$f5, 116($sp)
	.loc	2 86 53
	LOAD	$2, $zero, 2
	sw	$2, 120($sp)
	.loc	4 53 63
	LOAD	$2, $f13, 18
	sw	$2, 100($sp)
	.loc	2 87 53
	LOAD	$7, $zero, 5
	sw	$7, 104($sp)
	.loc	4 53 79
	LOAD	$1, $f13, 13
	sw	$1, 92($sp)
	LOAD	$4, $f13, 16
	sw	$4, 96($sp)
	LOAD	$27, $f13, 19
	sw	$27, 88($sp)
	.loc	4 53 95
	LOAD	$24, $f13, 14
	sw	$24, 80($sp)
	LOAD	$15, $f13, 17
	sw	$15, 84($sp)
	LOAD	$11, $f13, 20
	sw	$11, 76($sp)
	.loc	2 94 56
	LOAD	$8, $zero, 29
	.loc	2 93 53
	LOAD	$f7, $zero, 28
	.loc	4 53 63
	LOAD	$f8, $f13, 0
	.loc	4 53 79
	LOAD	$f11, $f13, 1
	.loc	4 53 95
	LOAD	$f13, $f13, 2
	.loc	4 53 63
	LOAD	$f14, $f10, 0
	sw	$f14, 60($sp)
	.loc	4 53 79
	LOAD	$f16, $f10, 1
	sw	$f16, 64($sp)
	.loc	4 53 95
	LOAD	$18, $f10, 2
	sw	$18, 68($sp)
	.loc	4 53 63
	LOAD	$f0, $f9, 0
	sw	$f0, 52($sp)
	.loc	4 53 79
	LOAD	$f1, $f9, 1
	sw	$f1, 48($sp)
	.loc	4 53 95
	LOAD	$5, $f9, 2
	sw	$5, 44($sp)
	.loc	2 90 53
	LOAD	$24, $zero, 9
	sw	$24, 20($sp)
	.loc	2 88 55
	LOAD	$f19, $zero, 7
	sw	$f19, 4($sp)
	.loc	5 10 25
	LOADIMM	$13, 1
	.loc	1 14 47
	mul	$f4, $22, $f12
	sw	$f4, 0($sp)
	sw	$22, 124($sp)
	LOADIMM	$f17, 1065353216
	LOADIMM	$10, 3
	sw	$10, 8($sp)
	LOADIMM	$10, 1045220557
	sw	$10, 12($sp)
	LOADIMM	$25, 1061997773
	sw	$25, 16($sp)
	LOADIMM	$10, 25
	sw	$10, 24($sp)
	LOADIMM	$3, 0
	.loc	5 10 25
	LOADIMM	$24, 2139095040
	sw	$24, 28($sp)
	.loc	6 227 108
	LOADIMM	$f3, 2147483647
	LOADIMM	$17, 1077936128
	sw	$17, 32($sp)
	LOADIMM	$f10, 876609538
	LOADIMM	$f18, 1073741824
	LOADIMM	$16, 882900995
	LOADIMM	$19, 872415233
	sw	$19, 36($sp)
	LOADIMM	$f26, 11
	lw	$22, 0($sp)
	.loc	1 14 47
	slt	$14, $9, $22
	LOADIMM	$f27, 1166018560
	.loc	5 27 14
	negu	$6, $13
	sw	$6, 72($sp)
	LOADIMM	$f2, 2
	sw	$f2, 40($sp)
	LOADIMM	$fp, 528482304
	LOADIMM	$f24, 864026625
	LOADIMM	$f28, 1602224128
	.loc	3 47 13
	LOADIMM	$f31, 226492416
	.loc	3 45 13
	LOADIMM	$20, 16777216
	LOADIMM	$19, 887095302
	sw	$19, 56($sp)
	LOADIMM	$f4, 1056964608
	.loc	1 14 47
	beqz	$14, .trax_main.201
	sw	$f4, 108($sp)
.trax_main.1:
	lw	$f9, 124($sp)
.trax_main.3:
	.loc	1 15 23
	div	$zero, $9, $f9
	sw	$f9, 124($sp)
	mfhi	$6
	.loc	5 53 24
	cvt_s_w	$6, $6
	.loc	1 15 39
	mflo	$26
	lw	$f4, 108($sp)
	add_s	$7, $6, $f4
	.loc	5 54 24
	cvt_s_w	$26, $26
	mul_s	$7, $7, $f18
	add_s	$27, $26, $f4
	lw	$2, 120($sp)
	.loc	5 53 43
	mul_s	$f0, $7, $2
	mul_s	$27, $27, $f18
	sub_s	$10, $f0, $f17
	lw	$7, 104($sp)
	.loc	5 54 43
	mul_s	$1, $27, $7
	lw	$f5, 116($sp)
	.loc	4 25 78
	mul_s	$f4, $f5, $10
	sub_s	$12, $1, $f17
	lw	$4, 96($sp)
	.loc	4 25 87
	mul_s	$26, $4, $10
	lw	$7, 112($sp)
	.loc	4 22 82
	add_s	$2, $7, $f4
	lw	$5, 100($sp)
	.loc	4 25 78
	mul_s	$4, $5, $12
	lw	$1, 92($sp)
	.loc	4 22 93
	add_s	$25, $1, $26
	lw	$11, 88($sp)
	.loc	4 25 87
	mul_s	$27, $11, $12
	lw	$15, 84($sp)
	.loc	4 25 96
	mul_s	$14, $15, $10
	.loc	4 22 82
	add_s	$10, $2, $4
	.loc	4 22 93
	add_s	$11, $25, $27
	lw	$24, 80($sp)
	.loc	4 22 104
	add_s	$14, $24, $14
	lw	$24, 76($sp)
	.loc	4 25 96
	mul_s	$15, $24, $12
	.loc	4 27 73
	mul_s	$4, $10, $10
	.loc	4 27 85
	mul_s	$5, $11, $11
	.loc	4 22 104
	add_s	$15, $14, $15
	.loc	4 27 85
	add_s	$24, $4, $5
	.loc	4 27 97
	mul_s	$25, $15, $15
	add_s	$24, $24, $25
	FPINVSQRT	$6, $24
	.loc	4 25 78
	mul_s	$f20, $10, $6
	.loc	4 25 87
	mul_s	$f21, $11, $6
	.loc	6 94 22
	and_m	$f14, $f20, $f3
	.loc	6 94 43
	and_m	$f12, $f21, $f3
	.loc	6 95 18
	c_ole_s	$f12, $f14
	bc1f	.trax_main.8
	.loc	4 25 96
	mul_s	$2, $15, $6
.trax_main.5:
	.loc	6 94 64
	and_m	$2, $2, $f3
	.loc	6 95 30
	c_ole_s	$2, $f14
	bc1t	.trax_main.9
	move	$11, $3
.trax_main.8:
	mul_s	$5, $15, $6
	and_m	$5, $5, $f3
	c_ole_s	$5, $f12
	lw	$f2, 40($sp)
	move	$11, $f2
	movt	$11, $13, $fcc0
.trax_main.9:
	.loc	6 89 64
	beqz	$11, .trax_main.12
	move	$10, $f20
.trax_main.11:
	mul_s	$10, $15, $6
	xori	$f2, $11, 1
	movz	$10, $f21, $f2
.trax_main.12:
	addiu	$2, $11, 1
	xori	$f4, $11, 2
	movz	$2, $3, $f4
	addiu	$f16, $2, 1
	xori	$f4, $2, 2
	movz	$f16, $3, $f4
	c_olt_s	$10, $zero
	move	$12, $2
	movt	$12, $f16, $fcc0
	beqz	$12, .trax_main.15
	move	$14, $f20
.trax_main.14:
	mul_s	$14, $15, $6
	xori	$f9, $12, 1
	movz	$14, $f21, $f9
.trax_main.15:
	c_olt_s	$10, $zero
	movt	$f16, $2, $fcc0
	beqz	$f16, .trax_main.18
	move	$26, $f20
.trax_main.17:
	mul_s	$26, $15, $6
	xori	$f15, $f16, 1
	movz	$26, $f21, $f15
.trax_main.18:
	.loc	7 48 16
	div_s	$14, $14, $10
	div_s	$18, $26, $10
	FPINV	$f22, $10
	xori	$f15, $12, 1
	xori	$f19, $11, 1
	xori	$10, $f16, 1
	move	$f23, $f13
	movz	$f23, $f11, $f15
	move	$f25, $f13
	movz	$f25, $f11, $f19
	move	$26, $f13
	movz	$26, $f11, $10
	movz	$f23, $f8, $12
	movz	$f25, $f8, $11
	.loc	6 262 25
	blez	$8, .trax_main.20
	movz	$26, $f8, $f16
.trax_main.19:
	move	$10, $3
	lw	$27, 28($sp)
	move	$f15, $f7
	move	$f19, $f7
	lw	$23, 72($sp)
	move	$f29, $f7
	j	.trax_main.21
	move	$f30, $f7
.trax_main.20:
	lw	$27, 28($sp)
	j	.trax_main.57
	lw	$23, 72($sp)
.trax_main.21:
	.loc	6 184 50
	addu	$24, $f19, $11
	.loc	6 187 63
	LOAD	$25, $24, 6
	.loc	6 186 63
	LOAD	$1, $24, 3
	.loc	6 184 18
	addu	$f9, $f19, $12
	.loc	6 184 34
	addu	$24, $f19, $f16
	.loc	6 187 23
	LOAD	$4, $f9, 6
	.loc	6 186 43
	LOAD	$5, $24, 3
	.loc	6 187 43
	LOAD	$2, $24, 6
	.loc	6 186 23
	LOAD	$24, $f9, 3
	.loc	6 197 58
	sub_s	$7, $25, $f25
	.loc	6 196 58
	sub_s	$1, $1, $f25
	.loc	6 197 22
	sub_s	$25, $4, $f23
	.loc	6 200 29
	mul_s	$4, $14, $7
	.loc	6 196 40
	sub_s	$5, $5, $26
	.loc	6 199 51
	mul_s	$f0, $18, $1
	.loc	6 197 40
	sub_s	$2, $2, $26
	.loc	6 200 51
	mul_s	$7, $18, $7
	.loc	6 196 22
	sub_s	$24, $24, $f23
	.loc	6 199 29
	mul_s	$1, $14, $1
	.loc	6 200 29
	sub_s	$4, $25, $4
	.loc	6 199 51
	sub_s	$25, $5, $f0
	.loc	6 200 51
	sub_s	$5, $2, $7
	.loc	6 199 29
	sub_s	$f6, $24, $1
	.loc	6 143 19
	mul_s	$2, $4, $25
	.loc	6 143 27
	mul_s	$1, $5, $f6
	sub_s	$24, $2, $1
	.loc	6 144 23
	c_eq_s	$24, $zero
	bc1f	.trax_main.24
	nop
.trax_main.23:
	mul_s	$24, $f27, $4
	mul_s	$7, $f27, $25
	mul_s	$f0, $f27, $5
	mul_s	$f9, $f27, $f6
	.loc	6 134 27
	sub_s	$f1, $24, $4
	.loc	6 134 47
	sub_s	$f4, $7, $25
	.loc	6 134 27
	sub_s	$f5, $f0, $5
	.loc	6 134 47
	sub_s	$17, $f9, $f6
	.loc	6 134 27
	sub_s	$24, $24, $f1
	.loc	6 134 47
	sub_s	$f1, $7, $f4
	.loc	6 134 27
	sub_s	$7, $f0, $f5
	.loc	6 134 47
	sub_s	$f0, $f9, $17
	.loc	6 135 20
	sub_s	$4, $4, $24
	.loc	6 136 34
	mul_s	$f4, $24, $f1
	.loc	6 135 20
	sub_s	$5, $5, $7
	.loc	6 136 34
	mul_s	$f5, $7, $f0
	.loc	6 135 33
	sub_s	$25, $25, $f1
	.loc	6 136 34
	sub_s	$f4, $2, $f4
	.loc	6 136 45
	mul_s	$f1, $4, $f1
	.loc	6 135 33
	sub_s	$2, $f6, $f0
	.loc	6 136 34
	sub_s	$f5, $1, $f5
	.loc	6 136 45
	mul_s	$f6, $5, $f0
	sub_s	$1, $f4, $f1
	.loc	6 136 56
	mul_s	$f0, $24, $25
	.loc	6 136 45
	sub_s	$24, $f5, $f6
	.loc	6 136 56
	mul_s	$7, $7, $2
	.loc	6 136 17
	mul_s	$25, $4, $25
	.loc	6 136 56
	sub_s	$1, $1, $f0
	.loc	6 136 17
	mul_s	$2, $5, $2
	.loc	6 136 56
	sub_s	$24, $24, $7
	sub_s	$25, $25, $1
	sub_s	$24, $2, $24
	.loc	6 145 60
	sub_s	$24, $25, $24
.trax_main.24:
	addu	$25, $f15, $11
	.loc	6 185 63
	LOAD	$1, $25, 0
	LOAD	$2, $25, 6
	addu	$25, $f15, $12
	addu	$4, $f15, $f16
	.loc	6 185 23
	LOAD	$5, $25, 0
	LOAD	$7, $4, 6
	.loc	6 185 43
	LOAD	$4, $4, 0
	LOAD	$25, $25, 6
	.loc	6 195 58
	sub_s	$f0, $1, $f25
	sub_s	$2, $2, $f25
	.loc	6 195 22
	sub_s	$1, $5, $f23
	.loc	6 198 29
	mul_s	$5, $14, $f0
	sub_s	$7, $7, $26
	mul_s	$f1, $18, $2
	.loc	6 195 40
	sub_s	$4, $4, $26
	.loc	6 198 51
	mul_s	$f0, $18, $f0
	sub_s	$25, $25, $f23
	mul_s	$2, $14, $2
	.loc	6 198 29
	sub_s	$5, $1, $5
	sub_s	$1, $7, $f1
	.loc	6 198 51
	sub_s	$7, $4, $f0
	sub_s	$f6, $25, $2
	.loc	6 143 19
	mul_s	$4, $5, $1
	.loc	6 143 27
	mul_s	$2, $7, $f6
	sub_s	$25, $4, $2
	.loc	6 144 23
	c_eq_s	$25, $zero
	bc1f	.trax_main.27
	nop
.trax_main.26:
	mul_s	$25, $f27, $5
	mul_s	$f0, $f27, $1
	mul_s	$f1, $f27, $7
	mul_s	$f5, $f27, $f6
	.loc	6 134 27
	sub_s	$f4, $25, $5
	sub_s	$f9, $f0, $1
	sub_s	$17, $f1, $7
	sub_s	$19, $f5, $f6
	sub_s	$25, $25, $f4
	sub_s	$f4, $f0, $f9
	sub_s	$f0, $f1, $17
	sub_s	$f1, $f5, $19
	.loc	6 135 20
	sub_s	$5, $5, $25
	.loc	6 136 34
	mul_s	$f5, $25, $f4
	.loc	6 135 20
	sub_s	$7, $7, $f0
	.loc	6 136 34
	mul_s	$f9, $f0, $f1
	sub_s	$1, $1, $f4
	sub_s	$f5, $4, $f5
	.loc	6 136 45
	mul_s	$f4, $5, $f4
	sub_s	$4, $f6, $f1
	.loc	6 136 34
	sub_s	$f6, $2, $f9
	.loc	6 136 45
	mul_s	$f9, $7, $f1
	sub_s	$2, $f5, $f4
	.loc	6 136 56
	mul_s	$f1, $25, $1
	.loc	6 136 45
	sub_s	$25, $f6, $f9
	.loc	6 136 56
	mul_s	$f0, $f0, $4
	.loc	6 136 17
	mul_s	$1, $5, $1
	.loc	6 136 56
	sub_s	$2, $2, $f1
	.loc	6 136 17
	mul_s	$4, $7, $4
	.loc	6 136 56
	sub_s	$25, $25, $f0
	sub_s	$1, $1, $2
	sub_s	$25, $4, $25
	.loc	6 145 60
	sub_s	$25, $1, $25
.trax_main.27:
	addu	$1, $f30, $11
	LOAD	$2, $1, 3
	LOAD	$4, $1, 0
	addu	$1, $f30, $12
	addu	$5, $f30, $f16
	LOAD	$7, $1, 3
	LOAD	$f0, $5, 0
	LOAD	$5, $5, 3
	LOAD	$1, $1, 0
	sub_s	$f1, $2, $f25
	sub_s	$4, $4, $f25
	sub_s	$2, $7, $f23
	mul_s	$7, $14, $f1
	sub_s	$f0, $f0, $26
	mul_s	$f4, $18, $4
	sub_s	$5, $5, $26
	mul_s	$f1, $18, $f1
	sub_s	$1, $1, $f23
	mul_s	$4, $14, $4
	sub_s	$7, $2, $7
	sub_s	$2, $f0, $f4
	sub_s	$f0, $5, $f1
	sub_s	$f6, $1, $4
	.loc	6 143 19
	mul_s	$5, $7, $2
	.loc	6 143 27
	mul_s	$4, $f0, $f6
	sub_s	$1, $5, $4
	.loc	6 144 23
	c_eq_s	$1, $zero
	bc1f	.trax_main.30.d
	.loc	6 204 14
	c_olt_s	$24, $zero
.trax_main.29:
	mul_s	$1, $f27, $7
	mul_s	$f1, $f27, $2
	mul_s	$f5, $f27, $f0
	mul_s	$f9, $f27, $f6
	sub_s	$f4, $1, $7
	sub_s	$17, $f1, $2
	sub_s	$19, $f5, $f0
	sub_s	$21, $f9, $f6
	sub_s	$1, $1, $f4
	sub_s	$f4, $f1, $17
	sub_s	$f1, $f5, $19
	sub_s	$f5, $f9, $21
	sub_s	$7, $7, $1
	.loc	6 136 34
	mul_s	$f9, $1, $f4
	sub_s	$f0, $f0, $f1
	mul_s	$17, $f1, $f5
	sub_s	$2, $2, $f4
	sub_s	$f9, $5, $f9
	.loc	6 136 45
	mul_s	$f4, $7, $f4
	sub_s	$5, $f6, $f5
	.loc	6 136 34
	sub_s	$f6, $4, $17
	.loc	6 136 45
	mul_s	$f5, $f0, $f5
	sub_s	$4, $f9, $f4
	.loc	6 136 56
	mul_s	$f4, $1, $2
	.loc	6 136 45
	sub_s	$1, $f6, $f5
	.loc	6 136 56
	mul_s	$f1, $f1, $5
	.loc	6 136 17
	mul_s	$2, $7, $2
	.loc	6 136 56
	sub_s	$4, $4, $f4
	.loc	6 136 17
	mul_s	$5, $f0, $5
	.loc	6 136 56
	sub_s	$1, $1, $f1
	sub_s	$2, $2, $4
	sub_s	$1, $5, $1
	.loc	6 145 60
	sub_s	$1, $2, $1
.trax_main.30:
	.loc	6 204 14
	c_olt_s	$24, $zero
.trax_main.30.d:
	bc1t	.trax_main.37
	.loc	6 204 26
	c_olt_s	$25, $zero
.trax_main.32:
	bc1t	.trax_main.37
	.loc	6 204 38
	c_olt_s	$1, $zero
.trax_main.34:
	bc1f	.trax_main.44.d
	.loc	6 206 21
	add_s	$2, $24, $25
.trax_main.37:
	.loc	6 204 52
	c_olt_s	$zero, $24
	bc1f	.trax_main.39.d
	.loc	6 204 64
	c_olt_s	$zero, $25
.trax_main.38:
	lw	$24, 28($sp)
	move	$25, $3
	move	$1, $3
	.loc	6 204 52
	j	.trax_main.54
	move	$4, $3
.trax_main.39:
	.loc	6 204 64
	c_olt_s	$zero, $25
.trax_main.39.d:
	bc1f	.trax_main.41.d
	.loc	6 204 76
	c_olt_s	$zero, $1
.trax_main.40:
	lw	$24, 28($sp)
	move	$25, $3
	move	$1, $3
	.loc	6 204 64
	j	.trax_main.54
	move	$4, $3
.trax_main.41:
	.loc	6 204 76
	c_olt_s	$zero, $1
.trax_main.41.d:
	bc1f	.trax_main.44.d
	.loc	6 206 21
	add_s	$2, $24, $25
.trax_main.42:
	lw	$24, 28($sp)
	move	$25, $3
	move	$1, $3
	.loc	6 204 76
	j	.trax_main.54
	move	$4, $3
.trax_main.44:
	.loc	6 206 21
	add_s	$2, $24, $25
.trax_main.44.d:
	.loc	6 206 25
	add_s	$2, $2, $1
	.loc	6 207 17
	and_m	$4, $2, $f3
	.loc	6 207 24
	c_olt_s	$zero, $4
	bc1t	.trax_main.46.d
	.loc	6 211 22
	c_olt_s	$2, $zero
.trax_main.45:
	lw	$24, 28($sp)
	move	$25, $3
	move	$1, $3
	.loc	6 207 24
	j	.trax_main.54
	move	$4, $3
.trax_main.46:
	.loc	6 211 22
	c_olt_s	$2, $zero
.trax_main.46.d:
	bc1f	.trax_main.48
	addu	$4, $f29, $11
.trax_main.47:
	LOAD	$5, $4, 0
	LOAD	$7, $4, 3
	LOAD	$4, $4, 6
	sub_s	$5, $5, $f25
	sub_s	$7, $7, $f25
	mul_s	$5, $f22, $5
	mul_s	$7, $f22, $7
	sub_s	$f0, $4, $f25
	mul_s	$4, $24, $5
	mul_s	$5, $25, $7
	mul_s	$7, $f22, $f0
	add_s	$4, $4, $5
	mul_s	$5, $1, $7
	add_s	$4, $4, $5
	.loc	6 211 30
	j	.trax_main.49
	neg_s	$4, $4
.trax_main.48:
	mul	$4, $10, $f26
	addu	$4, $f7, $4
	addu	$4, $4, $11
	LOAD	$5, $4, 0
	LOAD	$7, $4, 3
	LOAD	$4, $4, 6
	sub_s	$f0, $5, $f25
	sub_s	$5, $7, $f25
	.loc	6 209 24
	mul_s	$7, $f22, $f0
	.loc	6 209 41
	mul_s	$5, $f22, $5
	sub_s	$4, $4, $f25
	.loc	6 210 26
	mul_s	$7, $24, $7
	.loc	6 210 35
	mul_s	$f0, $25, $5
	.loc	6 209 58
	mul_s	$4, $f22, $4
	.loc	6 210 35
	add_s	$5, $7, $f0
	.loc	6 210 44
	mul_s	$4, $1, $4
	add_s	$4, $5, $4
.trax_main.49:
	.loc	6 212 30
	neg_s	$5, $2
	c_olt_s	$2, $zero
	movf	$5, $2, $fcc0
	mul_s	$7, $zero, $5
	.loc	6 213 23
	c_olt_s	$7, $4
	bc1t	.trax_main.51.d
	.loc	6 213 42
	mul_s	$5, $27, $5
.trax_main.50:
	lw	$24, 28($sp)
	move	$25, $3
	move	$1, $3
	.loc	6 213 23
	j	.trax_main.54
	move	$4, $3
.trax_main.51:
	.loc	6 213 42
	mul_s	$5, $27, $5
.trax_main.51.d:
	c_ole_s	$4, $5
	bc1t	.trax_main.53.d
	mul	$4, $10, $f26
.trax_main.52:
	lw	$24, 28($sp)
	move	$25, $3
	move	$1, $3
	j	.trax_main.54
	move	$4, $3
.trax_main.53:
	mul	$4, $10, $f26
.trax_main.53.d:
	addu	$4, $f7, $4
	FPINV	$2, $2
	addu	$4, $4, $11
	LOAD	$5, $4, 0
	LOAD	$7, $4, 3
	LOAD	$4, $4, 6
	sub_s	$5, $5, $f25
	sub_s	$7, $7, $f25
	mul_s	$5, $f22, $5
	mul_s	$7, $f22, $7
	sub_s	$f0, $4, $f25
	mul_s	$4, $24, $5
	mul_s	$5, $25, $7
	mul_s	$7, $f22, $f0
	add_s	$5, $4, $5
	mul_s	$7, $1, $7
	.loc	6 232 16
	mul_s	$4, $24, $2
	add_s	$24, $5, $7
	.loc	6 233 16
	mul_s	$25, $25, $2
	.loc	6 216 26
	mul_s	$24, $24, $2
	.loc	6 234 16
	mul_s	$1, $1, $2
.trax_main.54:
	mul	$25, $10, $f26
	addu	$25, $f7, $25
	c_olt_s	$24, $27
	addiu	$10, $10, 1
	FPMIN	$27, $24, $27
	movt	$23, $25, $fcc0
	addiu	$f19, $f19, 11
	addiu	$f15, $f15, 11
	addiu	$f30, $f30, 11
	.loc	6 262 25
	bne	$10, $8, .trax_main.21
	addiu	$f29, $f29, 11
.trax_main.57:
	.loc	1 19 22
	bgez	$23, .trax_main.59
	nop
.trax_main.58:
	lw	$10, 24($sp)
	lw	$24, 20($sp)
	lw	$25, 16($sp)
	lw	$26, 32($sp)
	lw	$7, 12($sp)
	lw	$f2, 28($sp)
	lw	$f5, 36($sp)
	lw	$f12, 60($sp)
	lw	$f14, 64($sp)
	lw	$f16, 68($sp)
	j	.trax_main.198
	lw	$21, 56($sp)
.trax_main.59:
	.loc	4 53 79
	LOAD	$f29, $23, 4
	LOAD	$18, $23, 1
	.loc	4 53 95
	LOAD	$11, $23, 8
	LOAD	$12, $23, 2
	LOAD	$14, $23, 5
	.loc	4 53 79
	LOAD	$f16, $23, 7
	.loc	4 53 63
	LOAD	$f22, $23, 6
	LOAD	$26, $23, 0
	LOAD	$27, $23, 3
	.loc	4 23 93
	sub_s	$24, $f29, $18
	.loc	4 23 104
	sub_s	$1, $11, $12
	sub_s	$7, $14, $12
	.loc	4 23 93
	sub_s	$2, $f16, $18
	.loc	4 23 82
	sub_s	$4, $f22, $26
	sub_s	$5, $27, $26
	.loc	4 31 21
	mul_s	$f0, $24, $1
	.loc	4 31 33
	mul_s	$f4, $7, $2
	.loc	4 31 44
	mul_s	$7, $7, $4
	.loc	4 31 56
	mul_s	$f1, $5, $1
	.loc	4 31 33
	sub_s	$25, $f0, $f4
	.loc	4 31 56
	sub_s	$1, $7, $f1
	.loc	4 31 67
	mul_s	$2, $5, $2
	.loc	4 31 79
	mul_s	$4, $24, $4
	.loc	4 27 73
	mul_s	$f4, $25, $25
	.loc	4 27 85
	mul_s	$f5, $1, $1
	.loc	4 31 79
	sub_s	$24, $2, $4
	.loc	4 27 85
	add_s	$5, $f4, $f5
	.loc	4 27 97
	mul_s	$7, $24, $24
	mul_s	$f6, $15, $6
	add_s	$7, $5, $7
	FPINVSQRT	$4, $7
	.loc	4 25 78
	mul_s	$f23, $25, $4
	.loc	4 25 87
	mul_s	$f25, $1, $4
	.loc	4 27 73
	mul_s	$7, $f23, $f20
	.loc	4 27 85
	mul_s	$f1, $f25, $f21
	.loc	4 25 96
	mul_s	$f30, $24, $4
	.loc	4 27 85
	add_s	$4, $7, $f1
	.loc	4 27 97
	mul_s	$6, $f30, $f6
	add_s	$5, $4, $6
	.loc	3 35 98
	c_olt_s	$zero, $5
	bc1f	.trax_main.62.d
	.loc	6 95 18
	c_ole_s	$f12, $f14
.trax_main.61:
	.loc	4 26 62
	neg_s	$f23, $f23
	.loc	4 26 68
	neg_s	$f25, $f25
	.loc	4 26 74
	neg_s	$f30, $f30
.trax_main.62:
	.loc	6 95 18
	c_ole_s	$f12, $f14
.trax_main.62.d:
	bc1f	.trax_main.67
	and_m	$7, $f6, $f3
.trax_main.64:
	.loc	6 95 30
	c_ole_s	$7, $f14
	bc1t	.trax_main.68
	move	$4, $3
.trax_main.67:
	and_m	$f1, $f6, $f3
	c_ole_s	$f1, $f12
	lw	$f2, 40($sp)
	move	$4, $f2
	movt	$4, $13, $fcc0
.trax_main.68:
	xori	$f4, $4, 1
	addiu	$15, $4, 1
	xori	$f5, $4, 2
	move	$6, $f6
	movz	$6, $f21, $f4
	movz	$15, $3, $f5
	movz	$6, $f20, $4
	addiu	$24, $15, 1
	xori	$f5, $15, 2
	movz	$24, $3, $f5
	c_olt_s	$6, $zero
	move	$f12, $15
	movt	$f12, $24, $fcc0
	movt	$24, $15, $fcc0
	xori	$f5, $f12, 1
	xori	$25, $24, 1
	move	$f4, $f6
	movz	$f4, $f21, $f5
	movz	$f6, $f21, $25
	movz	$f4, $f20, $f12
	movz	$f6, $f20, $24
	.loc	7 48 16
	div_s	$f19, $f4, $6
	div_s	$f15, $f6, $6
	.loc	6 184 50
	addu	$25, $23, $4
	.loc	6 187 63
	LOAD	$f14, $25, 6
	.loc	6 186 63
	LOAD	$7, $25, 3
	.loc	6 184 18
	addu	$f21, $23, $f12
	xori	$10, $4, 1
	.loc	6 184 34
	addu	$f6, $23, $24
	.loc	6 187 23
	LOAD	$f1, $f21, 6
	move	$2, $f13
	movz	$2, $f11, $10
	.loc	6 186 43
	LOAD	$f20, $f6, 3
	.loc	6 187 43
	LOAD	$f0, $f6, 6
	.loc	6 186 23
	LOAD	$1, $f21, 3
	xori	$10, $f12, 1
	movz	$2, $f8, $4
	xori	$15, $24, 1
	move	$4, $f13
	movz	$4, $f11, $10
	.loc	6 197 58
	sub_s	$10, $f14, $2
	move	$5, $f13
	movz	$5, $f11, $15
	.loc	6 196 58
	sub_s	$15, $7, $2
	movz	$4, $f8, $f12
	movz	$5, $f8, $24
	.loc	6 197 22
	sub_s	$24, $f1, $4
	.loc	6 200 29
	mul_s	$7, $f19, $10
	.loc	6 196 40
	sub_s	$f9, $f20, $5
	.loc	6 199 51
	mul_s	$f12, $f15, $15
	.loc	6 197 40
	sub_s	$f14, $f0, $5
	.loc	6 200 51
	mul_s	$f0, $f15, $10
	.loc	6 196 22
	sub_s	$f1, $1, $4
	.loc	6 199 29
	mul_s	$f4, $f19, $15
	.loc	6 200 29
	sub_s	$1, $24, $7
	.loc	6 199 51
	sub_s	$f12, $f9, $f12
	.loc	6 200 51
	sub_s	$f20, $f14, $f0
	.loc	6 199 29
	sub_s	$f14, $f1, $f4
	.loc	6 143 19
	mul_s	$f0, $1, $f12
	.loc	6 143 27
	mul_s	$7, $f20, $f14
	sub_s	$24, $f0, $7
	.loc	6 144 23
	c_eq_s	$24, $zero
	bc1f	.trax_main.71
	nop
.trax_main.70:
	mul_s	$24, $f27, $1
	mul_s	$f1, $f27, $f12
	mul_s	$f4, $f27, $f20
	mul_s	$f5, $f27, $f14
	.loc	6 134 27
	sub_s	$f9, $24, $1
	.loc	6 134 47
	sub_s	$17, $f1, $f12
	.loc	6 134 27
	sub_s	$19, $f4, $f20
	.loc	6 134 47
	sub_s	$21, $f5, $f14
	.loc	6 134 27
	sub_s	$24, $24, $f9
	.loc	6 134 47
	sub_s	$17, $f1, $17
	.loc	6 134 27
	sub_s	$f1, $f4, $19
	.loc	6 134 47
	sub_s	$f4, $f5, $21
	.loc	6 135 20
	sub_s	$f5, $1, $24
	.loc	6 136 34
	mul_s	$21, $24, $17
	.loc	6 135 20
	sub_s	$f9, $f20, $f1
	.loc	6 136 34
	mul_s	$19, $f1, $f4
	.loc	6 135 33
	sub_s	$22, $f12, $17
	.loc	6 136 34
	sub_s	$21, $f0, $21
	.loc	6 136 45
	mul_s	$17, $f5, $17
	.loc	6 135 33
	sub_s	$f0, $f14, $f4
	.loc	6 136 34
	sub_s	$19, $7, $19
	.loc	6 136 45
	mul_s	$f2, $f9, $f4
	sub_s	$7, $21, $17
	.loc	6 136 56
	mul_s	$f4, $24, $22
	.loc	6 136 45
	sub_s	$24, $19, $f2
	.loc	6 136 56
	mul_s	$17, $f1, $f0
	.loc	6 136 17
	mul_s	$f1, $f5, $22
	.loc	6 136 56
	sub_s	$7, $7, $f4
	.loc	6 136 17
	mul_s	$f0, $f9, $f0
	.loc	6 136 56
	sub_s	$24, $24, $17
	sub_s	$7, $f1, $7
	sub_s	$24, $f0, $24
	.loc	6 145 60
	sub_s	$24, $7, $24
.trax_main.71:
	.loc	6 185 63
	LOAD	$25, $25, 0
	.loc	6 185 23
	LOAD	$7, $f21, 0
	.loc	6 185 43
	LOAD	$f6, $f6, 0
	.loc	6 195 58
	sub_s	$25, $25, $2
	.loc	6 195 22
	sub_s	$2, $7, $4
	.loc	6 198 29
	mul_s	$f19, $f19, $25
	.loc	6 195 40
	sub_s	$f9, $f6, $5
	.loc	6 198 51
	mul_s	$f15, $f15, $25
	.loc	6 198 29
	sub_s	$f19, $2, $f19
	.loc	6 198 51
	sub_s	$2, $f9, $f15
	.loc	6 143 19
	mul_s	$f6, $f19, $f20
	.loc	6 143 27
	mul_s	$4, $2, $1
	sub_s	$f15, $f6, $4
	.loc	6 144 23
	c_eq_s	$f15, $zero
	bc1f	.trax_main.74
	nop
.trax_main.73:
	mul_s	$f15, $f27, $f19
	mul_s	$5, $f27, $f20
	mul_s	$7, $f27, $2
	mul_s	$f0, $f27, $1
	.loc	6 134 27
	sub_s	$f1, $f15, $f19
	sub_s	$f4, $5, $f20
	sub_s	$f5, $7, $2
	sub_s	$f9, $f0, $1
	sub_s	$f15, $f15, $f1
	sub_s	$f4, $5, $f4
	sub_s	$5, $7, $f5
	sub_s	$f1, $f0, $f9
	.loc	6 135 20
	sub_s	$7, $f19, $f15
	.loc	6 136 34
	mul_s	$f9, $f15, $f4
	.loc	6 135 20
	sub_s	$f5, $2, $5
	.loc	6 136 34
	mul_s	$17, $5, $f1
	sub_s	$f0, $f20, $f4
	sub_s	$f9, $f6, $f9
	.loc	6 136 45
	mul_s	$f4, $7, $f4
	sub_s	$f6, $1, $f1
	.loc	6 136 34
	sub_s	$17, $4, $17
	.loc	6 136 45
	mul_s	$f1, $f5, $f1
	sub_s	$1, $f9, $f4
	.loc	6 136 56
	mul_s	$4, $f15, $f0
	.loc	6 136 45
	sub_s	$f9, $17, $f1
	.loc	6 136 56
	mul_s	$f15, $5, $f6
	.loc	6 136 17
	mul_s	$5, $7, $f0
	.loc	6 136 56
	sub_s	$1, $1, $4
	.loc	6 136 17
	mul_s	$4, $f5, $f6
	.loc	6 136 56
	sub_s	$f15, $f9, $f15
	sub_s	$f9, $5, $1
	sub_s	$f15, $4, $f15
	.loc	6 145 60
	sub_s	$f15, $f9, $f15
.trax_main.74:
	.loc	6 143 19
	mul_s	$f6, $f14, $2
	.loc	6 143 27
	mul_s	$4, $f12, $f19
	sub_s	$1, $f6, $4
	.loc	6 144 23
	c_eq_s	$1, $zero
	bc1f	.trax_main.77.d
	.loc	6 204 14
	c_olt_s	$24, $zero
.trax_main.76:
	mul_s	$1, $f27, $f14
	mul_s	$5, $f27, $2
	mul_s	$7, $f27, $f12
	mul_s	$f0, $f27, $f19
	sub_s	$f1, $1, $f14
	sub_s	$f4, $5, $2
	sub_s	$f5, $7, $f12
	sub_s	$f9, $f0, $f19
	sub_s	$1, $1, $f1
	sub_s	$f1, $5, $f4
	sub_s	$5, $7, $f5
	sub_s	$f0, $f0, $f9
	sub_s	$7, $f14, $1
	.loc	6 136 34
	mul_s	$f4, $1, $f1
	sub_s	$f5, $f12, $5
	mul_s	$f9, $5, $f0
	sub_s	$2, $2, $f1
	sub_s	$f6, $f6, $f4
	.loc	6 136 45
	mul_s	$f1, $7, $f1
	sub_s	$f4, $f19, $f0
	.loc	6 136 34
	sub_s	$f9, $4, $f9
	.loc	6 136 45
	mul_s	$f12, $f5, $f0
	sub_s	$4, $f6, $f1
	.loc	6 136 56
	mul_s	$1, $1, $2
	.loc	6 136 45
	sub_s	$f6, $f9, $f12
	.loc	6 136 56
	mul_s	$f9, $5, $f4
	.loc	6 136 17
	mul_s	$2, $7, $2
	.loc	6 136 56
	sub_s	$1, $4, $1
	.loc	6 136 17
	mul_s	$f12, $f5, $f4
	.loc	6 136 56
	sub_s	$f14, $f6, $f9
	sub_s	$f9, $2, $1
	sub_s	$f12, $f12, $f14
	.loc	6 145 60
	sub_s	$1, $f9, $f12
.trax_main.77:
	.loc	6 204 14
	c_olt_s	$24, $zero
.trax_main.77.d:
	bc1t	.trax_main.84
	.loc	6 204 26
	c_olt_s	$f15, $zero
.trax_main.79:
	bc1t	.trax_main.84
	.loc	6 204 38
	c_olt_s	$1, $zero
.trax_main.81:
	bc1f	.trax_main.91.d
	.loc	6 206 21
	add_s	$2, $24, $f15
.trax_main.84:
	.loc	6 204 52
	c_olt_s	$zero, $24
	bc1f	.trax_main.86.d
	.loc	6 204 64
	c_olt_s	$zero, $f15
.trax_main.85:
	move	$15, $3
	lw	$25, 28($sp)
	move	$2, $3
	move	$4, $3
	.loc	6 204 52
	j	.trax_main.101
	lw	$f2, 28($sp)
.trax_main.86:
	.loc	6 204 64
	c_olt_s	$zero, $f15
.trax_main.86.d:
	bc1f	.trax_main.88.d
	.loc	6 204 76
	c_olt_s	$zero, $1
.trax_main.87:
	move	$15, $3
	lw	$25, 28($sp)
	move	$2, $3
	move	$4, $3
	.loc	6 204 64
	j	.trax_main.101
	lw	$f2, 28($sp)
.trax_main.88:
	.loc	6 204 76
	c_olt_s	$zero, $1
.trax_main.88.d:
	bc1f	.trax_main.91.d
	.loc	6 206 21
	add_s	$2, $24, $f15
.trax_main.89:
	move	$15, $3
	lw	$25, 28($sp)
	move	$2, $3
	move	$4, $3
	.loc	6 204 76
	j	.trax_main.101
	lw	$f2, 28($sp)
.trax_main.91:
	.loc	6 206 21
	add_s	$2, $24, $f15
.trax_main.91.d:
	.loc	6 206 25
	add_s	$2, $2, $1
	.loc	6 207 17
	and_m	$4, $2, $f3
	.loc	6 207 24
	c_olt_s	$zero, $4
	bc1t	.trax_main.93.d
	.loc	6 211 22
	c_olt_s	$2, $zero
.trax_main.92:
	move	$15, $3
	lw	$25, 28($sp)
	move	$2, $3
	move	$4, $3
	.loc	6 207 24
	j	.trax_main.101
	lw	$f2, 28($sp)
.trax_main.93:
	.loc	6 211 22
	c_olt_s	$2, $zero
.trax_main.93.d:
	bc1f	.trax_main.95
	FPINV	$f19, $6
.trax_main.94:
	mul_s	$4, $f19, $25
	mul_s	$5, $f19, $15
	mul_s	$4, $24, $4
	mul_s	$5, $f15, $5
	mul_s	$f19, $f19, $10
	add_s	$4, $4, $5
	mul_s	$5, $1, $f19
	add_s	$f19, $4, $5
	.loc	6 211 30
	j	.trax_main.96
	neg_s	$f19, $f19
.trax_main.95:
	FPINV	$4, $6
	.loc	6 209 24
	mul_s	$5, $4, $25
	.loc	6 209 41
	mul_s	$7, $4, $15
	.loc	6 210 26
	mul_s	$5, $24, $5
	.loc	6 210 35
	mul_s	$7, $f15, $7
	.loc	6 209 58
	mul_s	$4, $4, $10
	.loc	6 210 35
	add_s	$5, $5, $7
	.loc	6 210 44
	mul_s	$4, $1, $4
	add_s	$f19, $5, $4
.trax_main.96:
	.loc	6 212 30
	neg_s	$4, $2
	c_olt_s	$2, $zero
	movf	$4, $2, $fcc0
	mul_s	$5, $zero, $4
	.loc	6 213 23
	c_olt_s	$5, $f19
	bc1t	.trax_main.98
	nop
.trax_main.97:
	move	$15, $3
	lw	$25, 28($sp)
	move	$2, $3
	move	$4, $3
	j	.trax_main.101
	lw	$f2, 28($sp)
.trax_main.98:
	lw	$f2, 28($sp)
	mul_s	$4, $f2, $4
	.loc	6 213 42
	c_ole_s	$f19, $4
	bc1t	.trax_main.100.d
	FPINV	$4, $6
.trax_main.99:
	move	$15, $3
	move	$25, $f2
	move	$2, $3
	j	.trax_main.101
	move	$4, $3
.trax_main.100:
	FPINV	$4, $6
.trax_main.100.d:
	FPINV	$2, $2
	mul_s	$25, $4, $25
	mul_s	$5, $4, $15
	mul_s	$15, $24, $25
	mul_s	$25, $f15, $5
	mul_s	$4, $4, $10
	add_s	$10, $15, $25
	mul_s	$25, $1, $4
	.loc	6 232 16
	mul_s	$15, $24, $2
	add_s	$10, $10, $25
	.loc	6 233 16
	mul_s	$4, $f15, $2
	.loc	6 216 26
	mul_s	$25, $10, $2
	.loc	6 234 16
	mul_s	$2, $1, $2
.trax_main.101:
	.loc	4 25 78
	mul_s	$10, $26, $15
	mul_s	$24, $27, $4
	.loc	4 25 87
	mul_s	$f12, $18, $15
	mul_s	$f14, $f29, $4
	.loc	3 81 37
	and_m	$26, $10, $f3
	.loc	3 81 51
	and_m	$27, $24, $f3
	.loc	4 25 78
	mul_s	$25, $f22, $2
	.loc	3 82 37
	and_m	$1, $f12, $f3
	.loc	3 82 51
	and_m	$5, $f14, $f3
	.loc	4 25 87
	mul_s	$f16, $f16, $2
	.loc	4 25 96
	mul_s	$12, $12, $15
	mul_s	$14, $14, $4
	.loc	3 81 51
	add_s	$15, $26, $27
	.loc	3 82 51
	add_s	$27, $1, $5
	.loc	3 81 65
	and_m	$1, $25, $f3
	.loc	3 82 65
	and_m	$4, $f16, $f3
	.loc	3 83 37
	and_m	$5, $12, $f3
	.loc	3 83 51
	and_m	$6, $14, $f3
	.loc	4 25 96
	mul_s	$26, $11, $2
	.loc	3 81 65
	add_s	$11, $15, $1
	.loc	3 82 65
	add_s	$15, $27, $4
	.loc	3 83 51
	add_s	$27, $5, $6
	.loc	3 83 65
	and_m	$1, $26, $f3
	lw	$21, 56($sp)
	mul_s	$11, $21, $11
	mul_s	$15, $21, $15
	add_s	$27, $27, $1
	.loc	3 84 21
	and_m	$1, $f23, $f3
	.loc	3 84 39
	and_m	$2, $f25, $f3
	.loc	3 84 28
	mul_s	$11, $1, $11
	.loc	3 84 46
	mul_s	$15, $2, $15
	mul_s	$27, $21, $27
	.loc	3 84 57
	and_m	$1, $f30, $f3
	.loc	3 84 46
	add_s	$11, $11, $15
	.loc	3 84 64
	mul_s	$15, $1, $27
	add_s	$15, $11, $15
	.loc	3 85 37
	mul_s	$f15, $15, $f23
	.loc	3 60 18
	c_olt_s	$zero, $f15
	bc1f	.trax_main.107
	add_s	$f19, $10, $24
.trax_main.102:
	add_s	$f19, $f19, $25
	add_s	$f4, $f19, $f15
	.loc	3 44 21
	and_m	$f15, $f4, $f3
	.loc	3 45 13
	c_olt_s	$f15, $20
	bc1t	.trax_main.115
	add_s	$10, $f4, $13
.trax_main.104:
	.loc	3 47 13
	c_olt_s	$f15, $f31
	bc1f	.trax_main.106.d
	mul_s	$10, $f15, $f24
.trax_main.105:
	mul_s	$f15, $f4, $f28
	.loc	3 49 27
	and_m	$f19, $f15, $f3
	mul_s	$f19, $f19, $f24
	.loc	3 49 32
	add_s	$f15, $f15, $f19
	.loc	3 49 50
	j	.trax_main.115
	mul_s	$10, $f15, $fp
.trax_main.106:
	mul_s	$10, $f15, $f24
.trax_main.106.d:
	.loc	3 51 20
	j	.trax_main.115
	add_s	$10, $f4, $10
.trax_main.107:
	.loc	3 60 51
	c_olt_s	$f15, $zero
	bc1f	.trax_main.114.d
	.loc	4 22 82
	add_s	$f9, $10, $24
.trax_main.108:
	add_s	$24, $10, $24
	add_s	$24, $24, $25
	add_s	$24, $24, $f15
	.loc	3 54 71
	neg_s	$10, $24
	.loc	3 44 21
	and_m	$24, $10, $f3
	.loc	3 45 13
	c_olt_s	$24, $20
	bc1t	.trax_main.113
	add_s	$4, $10, $13
.trax_main.110:
	.loc	3 47 13
	c_olt_s	$24, $f31
	bc1f	.trax_main.112.d
	mul_s	$4, $24, $f24
.trax_main.111:
	mul_s	$24, $10, $f28
	.loc	3 49 27
	and_m	$25, $24, $f3
	mul_s	$25, $25, $f24
	.loc	3 49 32
	add_s	$24, $24, $25
	.loc	3 49 50
	j	.trax_main.113
	mul_s	$4, $24, $fp
.trax_main.112:
	mul_s	$4, $24, $f24
.trax_main.112.d:
	.loc	3 51 20
	add_s	$4, $10, $4
.trax_main.113:
	.loc	3 60 74
	j	.trax_main.115
	.loc	3 54 71
	neg_s	$10, $4
.trax_main.114:
	.loc	4 22 82
	add_s	$f9, $10, $24
.trax_main.114.d:
	add_s	$f9, $f9, $25
	.loc	3 59 19
	add_s	$10, $f9, $f15
.trax_main.115:
	.loc	3 85 65
	mul_s	$11, $15, $f25
	.loc	3 60 18
	c_olt_s	$zero, $11
	bc1f	.trax_main.121
	add_s	$24, $f12, $f14
.trax_main.116:
	add_s	$24, $24, $f16
	add_s	$f15, $24, $11
	.loc	3 44 21
	and_m	$11, $f15, $f3
	.loc	3 45 13
	c_olt_s	$11, $20
	bc1f	.trax_main.118.d
	.loc	3 47 13
	c_olt_s	$11, $f31
.trax_main.117:
	.loc	3 46 20
	j	.trax_main.129
	add_s	$11, $f15, $13
.trax_main.118:
	.loc	3 47 13
	c_olt_s	$11, $f31
.trax_main.118.d:
	bc1f	.trax_main.120.d
	mul_s	$11, $11, $f24
.trax_main.119:
	mul_s	$11, $f15, $f28
	.loc	3 49 27
	and_m	$24, $11, $f3
	mul_s	$24, $24, $f24
	.loc	3 49 32
	add_s	$11, $11, $24
	.loc	3 49 50
	j	.trax_main.129
	mul_s	$11, $11, $fp
.trax_main.120:
	mul_s	$11, $11, $f24
.trax_main.120.d:
	.loc	3 51 20
	j	.trax_main.129
	add_s	$11, $f15, $11
.trax_main.121:
	.loc	3 60 51
	c_olt_s	$11, $zero
	bc1f	.trax_main.128
	add_s	$4, $f12, $f14
.trax_main.122:
	add_s	$4, $4, $f16
	add_s	$4, $4, $11
	.loc	3 54 71
	neg_s	$24, $4
	.loc	3 44 21
	and_m	$5, $24, $f3
	.loc	3 45 13
	c_olt_s	$5, $20
	bc1t	.trax_main.127
	add_s	$11, $24, $13
.trax_main.124:
	.loc	3 47 13
	c_olt_s	$5, $f31
	bc1f	.trax_main.126.d
	mul_s	$f9, $5, $f24
.trax_main.125:
	mul_s	$5, $24, $f28
	.loc	3 49 27
	and_m	$f0, $5, $f3
	mul_s	$f0, $f0, $f24
	.loc	3 49 32
	add_s	$7, $5, $f0
	.loc	3 49 50
	j	.trax_main.127
	mul_s	$11, $7, $fp
.trax_main.126:
	mul_s	$f9, $5, $f24
.trax_main.126.d:
	.loc	3 51 20
	add_s	$11, $24, $f9
.trax_main.127:
	.loc	3 60 74
	j	.trax_main.129
	.loc	3 54 71
	neg_s	$11, $11
.trax_main.128:
	.loc	4 22 93
	add_s	$f19, $f12, $f14
	add_s	$f19, $f19, $f16
	.loc	3 59 19
	add_s	$11, $f19, $11
.trax_main.129:
	.loc	3 85 93
	mul_s	$15, $15, $f30
	.loc	3 60 18
	c_olt_s	$zero, $15
	bc1f	.trax_main.135.d
	.loc	3 60 51
	c_olt_s	$15, $zero
.trax_main.130:
	add_s	$12, $12, $14
	add_s	$12, $12, $26
	add_s	$12, $12, $15
	.loc	3 44 21
	and_m	$14, $12, $f3
	.loc	3 45 13
	c_olt_s	$14, $20
	bc1f	.trax_main.132
	add_s	$f29, $12, $13
.trax_main.131:
	.loc	3 46 20
	j	.trax_main.143
	lw	$f0, 52($sp)
.trax_main.132:
	.loc	3 47 13
	c_olt_s	$14, $f31
	bc1f	.trax_main.134.d
	mul_s	$14, $14, $f24
.trax_main.133:
	mul_s	$12, $12, $f28
	.loc	3 49 27
	and_m	$14, $12, $f3
	mul_s	$14, $14, $f24
	.loc	3 49 32
	add_s	$12, $12, $14
	mul_s	$f29, $12, $fp
	.loc	3 49 50
	j	.trax_main.143
	lw	$f0, 52($sp)
.trax_main.134:
	mul_s	$14, $14, $f24
.trax_main.134.d:
	.loc	3 51 20
	add_s	$f29, $12, $14
	j	.trax_main.143
	lw	$f0, 52($sp)
.trax_main.135:
	.loc	3 60 51
	c_olt_s	$15, $zero
.trax_main.135.d:
	bc1f	.trax_main.142
	add_s	$f6, $12, $14
.trax_main.136:
	add_s	$f6, $f6, $26
	add_s	$f6, $f6, $15
	.loc	3 54 71
	neg_s	$6, $f6
	.loc	3 44 21
	and_m	$f9, $6, $f3
	.loc	3 45 13
	c_olt_s	$f9, $20
	bc1t	.trax_main.141
	add_s	$12, $6, $13
.trax_main.138:
	.loc	3 47 13
	c_olt_s	$f9, $f31
	bc1f	.trax_main.140.d
	mul_s	$f19, $f9, $f24
.trax_main.139:
	mul_s	$f9, $6, $f28
	.loc	3 49 27
	and_m	$f12, $f9, $f3
	mul_s	$f12, $f12, $f24
	.loc	3 49 32
	add_s	$f9, $f9, $f12
	.loc	3 49 50
	j	.trax_main.141
	mul_s	$12, $f9, $fp
.trax_main.140:
	mul_s	$f19, $f9, $f24
.trax_main.140.d:
	.loc	3 51 20
	add_s	$12, $6, $f19
.trax_main.141:
	.loc	3 54 71
	neg_s	$f29, $12
	.loc	3 60 74
	j	.trax_main.143
	lw	$f0, 52($sp)
.trax_main.142:
	.loc	4 22 104
	add_s	$12, $12, $14
	add_s	$12, $12, $26
	.loc	3 59 19
	add_s	$f29, $12, $15
	lw	$f0, 52($sp)
.trax_main.143:
	.loc	4 23 82
	sub_s	$14, $f0, $10
	lw	$22, 48($sp)
	.loc	4 23 93
	sub_s	$15, $22, $11
	.loc	4 27 73
	mul_s	$2, $14, $14
	.loc	4 27 85
	mul_s	$4, $15, $15
	lw	$5, 44($sp)
	.loc	4 23 104
	sub_s	$24, $5, $f29
	.loc	4 27 85
	add_s	$2, $2, $4
	.loc	4 27 97
	mul_s	$4, $24, $24
	add_s	$4, $2, $4
	FPINVSQRT	$26, $4
	.loc	7 58 18
	FPSQRT	$f20, $4
	.loc	4 25 78
	mul_s	$12, $14, $26
	.loc	4 25 87
	mul_s	$14, $15, $26
	.loc	4 27 73
	mul_s	$4, $f23, $12
	.loc	4 27 85
	mul_s	$6, $f25, $14
	.loc	4 25 96
	mul_s	$15, $24, $26
	.loc	4 27 85
	add_s	$4, $4, $6
	.loc	4 27 97
	mul_s	$5, $f30, $15
	add_s	$f21, $4, $5
	.loc	8 75 16
	c_ole_s	$f21, $zero
	bc1f	.trax_main.145
	sw	$f0, 52($sp)
.trax_main.144:
	lw	$26, 32($sp)
	lw	$f5, 36($sp)
	j	.trax_main.197
	move	$f21, $3
.trax_main.145:
	.loc	6 94 22
	and_m	$6, $12, $f3
	.loc	6 94 43
	and_m	$5, $14, $f3
	.loc	6 95 18
	c_ole_s	$5, $6
	bc1f	.trax_main.150
	.loc	6 94 64
	and_m	$f4, $15, $f3
.trax_main.147:
	.loc	6 95 30
	c_ole_s	$f4, $6
	bc1t	.trax_main.151
	move	$f22, $3
.trax_main.150:
	and_m	$f5, $15, $f3
	c_ole_s	$f5, $5
	lw	$f16, 40($sp)
	move	$f22, $f16
	movt	$f22, $13, $fcc0
.trax_main.151:
	xori	$f5, $f22, 1
	addiu	$f23, $f22, 1
	xori	$f6, $f22, 2
	move	$24, $15
	movz	$24, $14, $f5
	movz	$f23, $3, $f6
	movz	$24, $12, $f22
	addiu	$f4, $f23, 1
	xori	$f9, $f23, 2
	movz	$f4, $3, $f9
	c_olt_s	$24, $zero
	move	$f25, $f4
	movt	$f25, $f23, $fcc0
	movt	$f23, $f4, $fcc0
	xori	$f12, $f23, 1
	xori	$f1, $f25, 1
	move	$f9, $15
	movz	$f9, $14, $f12
	movz	$15, $14, $f1
	movz	$f9, $12, $f23
	movz	$15, $12, $f25
	.loc	7 48 16
	div_s	$f30, $f9, $24
	div_s	$f12, $15, $24
	FPINV	$f14, $24
	xori	$f19, $f23, 1
	xori	$f15, $f22, 1
	xori	$12, $f25, 1
	move	$f16, $f29
	movz	$f16, $11, $f19
	move	$18, $f29
	movz	$18, $11, $f15
	movz	$f29, $11, $12
	movz	$f16, $10, $f23
	movz	$18, $10, $f22
	.loc	8 45 25
	blez	$8, .trax_main.153
	movz	$f29, $10, $f25
.trax_main.152:
	move	$11, $3
	move	$12, $f7
	move	$14, $f7
	move	$15, $f7
	j	.trax_main.154
	move	$6, $f7
.trax_main.153:
	lw	$26, 32($sp)
	move	$f0, $3
	j	.trax_main.196
	lw	$f5, 36($sp)
.trax_main.154:
	.loc	6 184 34
	addu	$f9, $12, $f25
	.loc	6 184 50
	addu	$25, $12, $f22
	.loc	6 184 18
	addu	$f4, $12, $f23
	.loc	6 187 43
	LOAD	$f19, $f9, 6
	.loc	6 185 43
	LOAD	$f15, $f9, 0
	.loc	6 186 63
	LOAD	$10, $25, 3
	.loc	6 185 63
	LOAD	$24, $25, 0
	.loc	6 187 63
	LOAD	$25, $25, 6
	.loc	6 186 43
	LOAD	$26, $f9, 3
	.loc	6 186 23
	LOAD	$27, $f4, 3
	.loc	6 185 23
	LOAD	$1, $f4, 0
	.loc	6 187 23
	LOAD	$2, $f4, 6
	.loc	6 191 54
	sub_s	$f1, $f19, $f15
	.loc	6 191 102
	sub_s	$f19, $10, $24
	.loc	6 191 65
	sub_s	$10, $25, $24
	.loc	6 191 91
	sub_s	$f9, $26, $f15
	.loc	6 191 80
	sub_s	$f6, $27, $1
	.loc	6 191 43
	sub_s	$f15, $2, $1
	.loc	4 31 21
	mul_s	$24, $f1, $f19
	.loc	4 31 33
	mul_s	$25, $10, $f9
	.loc	4 31 44
	mul_s	$26, $10, $f6
	.loc	4 31 56
	mul_s	$f19, $f15, $f19
	.loc	4 31 33
	sub_s	$10, $24, $25
	.loc	4 31 56
	sub_s	$f19, $26, $f19
	.loc	4 31 67
	mul_s	$f15, $f15, $f9
	.loc	4 31 79
	mul_s	$24, $f1, $f6
	.loc	4 27 73
	mul_s	$10, $10, $10
	.loc	4 27 85
	mul_s	$25, $f19, $f19
	.loc	4 31 79
	sub_s	$f15, $f15, $24
	.loc	4 27 85
	add_s	$f19, $10, $25
	.loc	4 27 97
	mul_s	$f15, $f15, $f15
	add_s	$f15, $f19, $f15
	.loc	6 192 29
	c_eq_s	$f15, $zero
	bc1f	.trax_main.156.d
	addu	$f15, $15, $f22
.trax_main.155:
	lw	$26, 32($sp)
	j	.trax_main.193
	lw	$f5, 36($sp)
.trax_main.156:
	addu	$f15, $15, $f22
.trax_main.156.d:
	LOAD	$f19, $f15, 6
	LOAD	$f15, $f15, 3
	addu	$f5, $15, $f23
	addu	$24, $15, $f25
	LOAD	$10, $f5, 6
	LOAD	$26, $24, 3
	LOAD	$24, $24, 6
	LOAD	$f9, $f5, 3
	.loc	6 197 58
	sub_s	$f19, $f19, $18
	.loc	6 196 58
	sub_s	$f15, $f15, $18
	.loc	6 197 22
	sub_s	$10, $10, $f16
	.loc	6 200 29
	mul_s	$25, $f30, $f19
	.loc	6 196 40
	sub_s	$26, $26, $f29
	.loc	6 199 51
	mul_s	$27, $f12, $f15
	.loc	6 197 40
	sub_s	$1, $24, $f29
	.loc	6 200 51
	mul_s	$2, $f12, $f19
	.loc	6 196 22
	sub_s	$f19, $f9, $f16
	.loc	6 199 29
	mul_s	$4, $f30, $f15
	.loc	6 200 29
	sub_s	$24, $10, $25
	.loc	6 199 51
	sub_s	$f15, $26, $27
	.loc	6 200 51
	sub_s	$f6, $1, $2
	.loc	6 199 29
	sub_s	$4, $f19, $4
	.loc	6 143 19
	mul_s	$10, $24, $f15
	.loc	6 143 27
	mul_s	$7, $f6, $4
	sub_s	$26, $10, $7
	.loc	6 144 23
	c_eq_s	$26, $zero
	bc1f	.trax_main.159
	mul_s	$25, $f27, $24
.trax_main.158:
	mul_s	$26, $f27, $f15
	mul_s	$f9, $f27, $f6
	mul_s	$f5, $f27, $4
	.loc	6 134 27
	sub_s	$27, $25, $24
	.loc	6 134 47
	sub_s	$1, $26, $f15
	.loc	6 134 27
	sub_s	$f19, $f9, $f6
	.loc	6 134 47
	sub_s	$5, $f5, $4
	.loc	6 134 27
	sub_s	$25, $25, $27
	.loc	6 134 47
	sub_s	$2, $26, $1
	.loc	6 134 27
	sub_s	$26, $f9, $f19
	.loc	6 134 47
	sub_s	$f9, $f5, $5
	.loc	6 135 20
	sub_s	$24, $24, $25
	.loc	6 136 34
	mul_s	$5, $25, $2
	.loc	6 135 20
	sub_s	$27, $f6, $26
	.loc	6 136 34
	mul_s	$f19, $26, $f9
	.loc	6 135 33
	sub_s	$1, $f15, $2
	.loc	6 136 34
	sub_s	$10, $10, $5
	.loc	6 136 45
	mul_s	$2, $24, $2
	.loc	6 135 33
	sub_s	$f15, $4, $f9
	.loc	6 136 34
	sub_s	$f19, $7, $f19
	.loc	6 136 45
	mul_s	$4, $27, $f9
	sub_s	$10, $10, $2
	.loc	6 136 56
	mul_s	$25, $25, $1
	.loc	6 136 45
	sub_s	$f19, $f19, $4
	.loc	6 136 56
	mul_s	$26, $26, $f15
	.loc	6 136 17
	mul_s	$24, $24, $1
	.loc	6 136 56
	sub_s	$10, $10, $25
	.loc	6 136 17
	mul_s	$25, $27, $f15
	.loc	6 136 56
	sub_s	$f19, $f19, $26
	sub_s	$10, $24, $10
	sub_s	$f19, $25, $f19
	.loc	6 145 60
	sub_s	$26, $10, $f19
.trax_main.159:
	addu	$f15, $14, $f22
	LOAD	$f19, $f15, 0
	LOAD	$10, $f15, 6
	addu	$f9, $14, $f23
	addu	$f15, $14, $f25
	LOAD	$25, $f9, 0
	LOAD	$27, $f15, 6
	LOAD	$24, $f15, 0
	LOAD	$f15, $f9, 6
	.loc	6 195 58
	sub_s	$1, $f19, $18
	sub_s	$f19, $10, $18
	.loc	6 195 22
	sub_s	$10, $25, $f16
	.loc	6 198 29
	mul_s	$25, $f30, $1
	sub_s	$27, $27, $f29
	mul_s	$2, $f12, $f19
	.loc	6 195 40
	sub_s	$24, $24, $f29
	.loc	6 198 51
	mul_s	$1, $f12, $1
	sub_s	$4, $f15, $f16
	mul_s	$5, $f30, $f19
	.loc	6 198 29
	sub_s	$25, $10, $25
	sub_s	$f15, $27, $2
	.loc	6 198 51
	sub_s	$27, $24, $1
	sub_s	$f6, $4, $5
	.loc	6 143 19
	mul_s	$10, $25, $f15
	.loc	6 143 27
	mul_s	$7, $27, $f6
	sub_s	$24, $10, $7
	.loc	6 144 23
	c_eq_s	$24, $zero
	bc1f	.trax_main.162.d
	addu	$f19, $6, $f22
.trax_main.161:
	mul_s	$24, $f27, $25
	mul_s	$1, $f27, $f15
	mul_s	$f19, $f27, $27
	mul_s	$f9, $f27, $f6
	.loc	6 134 27
	sub_s	$2, $24, $25
	sub_s	$4, $1, $f15
	sub_s	$5, $f19, $27
	sub_s	$f0, $f9, $f6
	sub_s	$24, $24, $2
	sub_s	$4, $1, $4
	sub_s	$1, $f19, $5
	sub_s	$f19, $f9, $f0
	.loc	6 135 20
	sub_s	$25, $25, $24
	.loc	6 136 34
	mul_s	$5, $24, $4
	.loc	6 135 20
	sub_s	$27, $27, $1
	.loc	6 136 34
	mul_s	$f0, $1, $f19
	sub_s	$2, $f15, $4
	sub_s	$5, $10, $5
	.loc	6 136 45
	mul_s	$4, $25, $4
	sub_s	$10, $f6, $f19
	.loc	6 136 34
	sub_s	$7, $7, $f0
	.loc	6 136 45
	mul_s	$f0, $27, $f19
	sub_s	$4, $5, $4
	.loc	6 136 56
	mul_s	$24, $24, $2
	.loc	6 136 45
	sub_s	$f19, $7, $f0
	.loc	6 136 56
	mul_s	$1, $1, $10
	.loc	6 136 17
	mul_s	$25, $25, $2
	.loc	6 136 56
	sub_s	$24, $4, $24
	.loc	6 136 17
	mul_s	$10, $27, $10
	.loc	6 136 56
	sub_s	$27, $f19, $1
	sub_s	$24, $25, $24
	sub_s	$10, $10, $27
	.loc	6 145 60
	sub_s	$24, $24, $10
.trax_main.162:
	addu	$f19, $6, $f22
.trax_main.162.d:
	LOAD	$10, $f19, 3
	LOAD	$f19, $f19, 0
	addu	$f15, $6, $f23
	addu	$25, $6, $f25
	LOAD	$27, $f15, 3
	LOAD	$1, $25, 0
	LOAD	$25, $25, 3
	LOAD	$f15, $f15, 0
	sub_s	$4, $10, $18
	sub_s	$f19, $f19, $18
	sub_s	$10, $27, $f16
	mul_s	$27, $f30, $4
	sub_s	$2, $1, $f29
	mul_s	$5, $f12, $f19
	sub_s	$25, $25, $f29
	mul_s	$4, $f12, $4
	sub_s	$7, $f15, $f16
	mul_s	$f0, $f30, $f19
	sub_s	$1, $10, $27
	sub_s	$10, $2, $5
	sub_s	$2, $25, $4
	sub_s	$f6, $7, $f0
	.loc	6 143 19
	mul_s	$25, $1, $10
	.loc	6 143 27
	mul_s	$f15, $2, $f6
	sub_s	$27, $25, $f15
	.loc	6 144 23
	c_eq_s	$27, $zero
	bc1f	.trax_main.165.d
	.loc	6 204 14
	c_olt_s	$26, $zero
.trax_main.164:
	mul_s	$27, $f27, $1
	mul_s	$4, $f27, $10
	mul_s	$f19, $f27, $2
	mul_s	$7, $f27, $f6
	sub_s	$5, $27, $1
	sub_s	$f0, $4, $10
	sub_s	$f1, $f19, $2
	sub_s	$f4, $7, $f6
	sub_s	$27, $27, $5
	sub_s	$5, $4, $f0
	sub_s	$4, $f19, $f1
	sub_s	$f19, $7, $f4
	sub_s	$1, $1, $27
	.loc	6 136 34
	mul_s	$7, $27, $5
	sub_s	$2, $2, $4
	mul_s	$f0, $4, $f19
	sub_s	$10, $10, $5
	sub_s	$7, $25, $7
	.loc	6 136 45
	mul_s	$5, $1, $5
	sub_s	$25, $f6, $f19
	.loc	6 136 34
	sub_s	$f0, $f15, $f0
	.loc	6 136 45
	mul_s	$f1, $2, $f19
	sub_s	$5, $7, $5
	.loc	6 136 56
	mul_s	$7, $27, $10
	.loc	6 136 45
	sub_s	$27, $f0, $f1
	.loc	6 136 56
	mul_s	$4, $4, $25
	.loc	6 136 17
	mul_s	$10, $1, $10
	.loc	6 136 56
	sub_s	$1, $5, $7
	.loc	6 136 17
	mul_s	$25, $2, $25
	.loc	6 136 56
	sub_s	$27, $27, $4
	sub_s	$10, $10, $1
	sub_s	$25, $25, $27
	.loc	6 145 60
	sub_s	$27, $10, $25
.trax_main.165:
	.loc	6 204 14
	c_olt_s	$26, $zero
.trax_main.165.d:
	bc1t	.trax_main.172
	.loc	6 204 26
	c_olt_s	$24, $zero
.trax_main.167:
	bc1t	.trax_main.172
	.loc	6 204 38
	c_olt_s	$27, $zero
.trax_main.169:
	bc1f	.trax_main.179.d
	.loc	6 206 21
	add_s	$10, $26, $24
.trax_main.172:
	.loc	6 204 52
	c_olt_s	$zero, $26
	bc1f	.trax_main.174.d
	.loc	6 204 64
	c_olt_s	$zero, $24
.trax_main.173:
	lw	$26, 32($sp)
	.loc	6 204 52
	j	.trax_main.193
	lw	$f5, 36($sp)
.trax_main.174:
	.loc	6 204 64
	c_olt_s	$zero, $24
.trax_main.174.d:
	bc1f	.trax_main.176.d
	.loc	6 204 76
	c_olt_s	$zero, $27
.trax_main.175:
	lw	$26, 32($sp)
	.loc	6 204 64
	j	.trax_main.193
	lw	$f5, 36($sp)
.trax_main.176:
	.loc	6 204 76
	c_olt_s	$zero, $27
.trax_main.176.d:
	bc1f	.trax_main.179.d
	.loc	6 206 21
	add_s	$10, $26, $24
.trax_main.177:
	lw	$26, 32($sp)
	.loc	6 204 76
	j	.trax_main.193
	lw	$f5, 36($sp)
.trax_main.179:
	.loc	6 206 21
	add_s	$10, $26, $24
.trax_main.179.d:
	.loc	6 206 25
	add_s	$25, $10, $27
	.loc	6 207 17
	and_m	$10, $25, $f3
	.loc	6 207 24
	c_olt_s	$zero, $10
	bc1t	.trax_main.181.d
	.loc	6 211 22
	c_olt_s	$25, $zero
.trax_main.180:
	lw	$26, 32($sp)
	.loc	6 207 24
	j	.trax_main.193
	lw	$f5, 36($sp)
.trax_main.181:
	.loc	6 211 22
	c_olt_s	$25, $zero
.trax_main.181.d:
	bc1f	.trax_main.183
	mul	$10, $11, $f26
.trax_main.182:
	addu	$10, $f7, $10
	addu	$f19, $10, $f22
	LOAD	$10, $f19, 0
	LOAD	$1, $f19, 3
	LOAD	$f19, $f19, 6
	sub_s	$10, $10, $18
	sub_s	$1, $1, $18
	mul_s	$10, $f14, $10
	mul_s	$1, $f14, $1
	sub_s	$2, $f19, $18
	mul_s	$10, $26, $10
	mul_s	$1, $24, $1
	mul_s	$2, $f14, $2
	add_s	$10, $10, $1
	mul_s	$1, $27, $2
	add_s	$10, $10, $1
	.loc	6 211 30
	j	.trax_main.184
	neg_s	$5, $10
.trax_main.183:
	mul	$7, $11, $f26
	addu	$7, $f7, $7
	addu	$1, $7, $f22
	LOAD	$7, $1, 0
	LOAD	$5, $1, 3
	LOAD	$1, $1, 6
	sub_s	$f1, $7, $18
	sub_s	$7, $5, $18
	.loc	6 209 24
	mul_s	$f4, $f14, $f1
	.loc	6 209 41
	mul_s	$f0, $f14, $7
	sub_s	$4, $1, $18
	.loc	6 210 26
	mul_s	$f1, $26, $f4
	.loc	6 210 35
	mul_s	$f4, $24, $f0
	.loc	6 209 58
	mul_s	$7, $f14, $4
	.loc	6 210 35
	add_s	$5, $f1, $f4
	.loc	6 210 44
	mul_s	$7, $27, $7
	add_s	$5, $5, $7
.trax_main.184:
	.loc	6 212 30
	neg_s	$10, $25
	c_olt_s	$25, $zero
	movf	$10, $25, $fcc0
	mul_s	$1, $zero, $10
	.loc	6 213 23
	c_olt_s	$1, $5
	bc1t	.trax_main.186.d
	.loc	6 213 42
	mul_s	$10, $f20, $10
.trax_main.185:
	lw	$26, 32($sp)
	.loc	6 213 23
	j	.trax_main.193
	lw	$f5, 36($sp)
.trax_main.186:
	.loc	6 213 42
	mul_s	$10, $f20, $10
.trax_main.186.d:
	c_ole_s	$5, $10
	bc1t	.trax_main.188.d
	mul	$1, $11, $f26
.trax_main.187:
	lw	$26, 32($sp)
	j	.trax_main.193
	lw	$f5, 36($sp)
.trax_main.188:
	mul	$1, $11, $f26
.trax_main.188.d:
	addu	$f0, $f7, $1
	addu	$10, $f0, $f22
	LOAD	$1, $10, 0
	LOAD	$4, $10, 3
	LOAD	$10, $10, 6
	addu	$2, $f0, $f25
	LOAD	$f9, $2, 0
	LOAD	$f1, $2, 3
	addu	$f19, $f0, $f23
	LOAD	$2, $2, 6
	sub_s	$f15, $1, $18
	sub_s	$f6, $4, $18
	LOAD	$f5, $f19, 0
	LOAD	$4, $f19, 3
	sub_s	$7, $10, $18
	LOAD	$10, $f19, 6
	sub_s	$f9, $f9, $f29
	mul_s	$f0, $f12, $f15
	sub_s	$22, $f1, $f29
	mul_s	$17, $f12, $f6
	sub_s	$f1, $2, $f29
	mul_s	$f19, $f12, $7
	mul_s	$1, $f14, $f15
	mul_s	$2, $f14, $f6
	sub_s	$f5, $f5, $f16
	mul_s	$f15, $f30, $f15
	sub_s	$5, $4, $f16
	mul_s	$f4, $f30, $f6
	sub_s	$f6, $f9, $f0
	sub_s	$f9, $22, $17
	mul_s	$4, $f14, $7
	sub_s	$10, $10, $f16
	mul_s	$f0, $f30, $7
	sub_s	$f19, $f1, $f19
	.loc	6 219 38
	and_m	$f1, $1, $f3
	.loc	6 219 49
	and_m	$17, $2, $f3
	sub_s	$7, $f5, $f15
	sub_s	$5, $5, $f4
	.loc	6 221 38
	and_m	$f4, $f6, $f3
	.loc	6 221 49
	and_m	$f6, $f9, $f3
	.loc	6 219 49
	FPMAX	$f1, $f1, $17
	.loc	6 219 61
	and_m	$f5, $4, $f3
	sub_s	$f0, $10, $f0
	.loc	6 221 49
	FPMAX	$10, $f4, $f6
	.loc	6 221 61
	and_m	$f4, $f19, $f3
	.loc	6 219 61
	FPMAX	$f6, $f1, $f5
	.loc	6 220 38
	and_m	$7, $7, $f3
	.loc	6 220 49
	and_m	$5, $5, $f3
	.loc	6 221 61
	FPMAX	$10, $10, $f4
	.loc	6 220 49
	FPMAX	$5, $7, $5
	.loc	6 220 61
	and_m	$7, $f0, $f3
	.loc	6 224 49
	add_s	$f0, $10, $f6
	.loc	6 220 61
	FPMAX	$5, $5, $7
	lw	$f5, 36($sp)
	mul_s	$7, $f5, $5
	mul_s	$f0, $16, $f0
	.loc	6 223 49
	add_s	$f1, $5, $f6
	FPINV	$f15, $25
	.loc	6 225 56
	mul_s	$25, $7, $10
	.loc	6 225 75
	mul_s	$5, $f0, $5
	mul_s	$7, $16, $f1
	add_s	$25, $25, $5
	.loc	6 225 94
	mul_s	$10, $7, $10
	.loc	6 226 37
	and_m	$5, $26, $f3
	.loc	6 226 47
	and_m	$7, $24, $f3
	FPMAX	$5, $5, $7
	.loc	6 226 58
	and_m	$7, $27, $f3
	.loc	6 225 94
	add_s	$25, $25, $10
	.loc	6 226 58
	FPMAX	$10, $5, $7
	mul_s	$5, $f10, $10
	mul_s	$7, $f18, $25
	.loc	6 227 55
	mul_s	$25, $5, $f6
	.loc	6 227 74
	mul_s	$5, $7, $f6
	mul_s	$7, $f10, $f6
	mul_s	$26, $26, $1
	mul_s	$1, $24, $2
	add_s	$24, $25, $5
	.loc	6 227 93
	mul_s	$10, $7, $10
	add_s	$25, $26, $1
	mul_s	$26, $27, $4
	add_s	$10, $24, $10
	add_s	$24, $25, $26
	lw	$26, 32($sp)
	mul_s	$10, $26, $10
	.loc	6 227 108
	and_m	$25, $f15, $f3
	.loc	6 216 26
	mul_s	$24, $24, $f15
	.loc	6 227 108
	mul_s	$10, $10, $25
	.loc	6 228 19
	c_olt_s	$10, $24
	bc1f	.trax_main.193
	.loc	5 10 25
	c_olt_s	$24, $f2
.trax_main.190:
	bc1t	.trax_main.196
	move	$f0, $13
.trax_main.193:
	addiu	$11, $11, 1
	addiu	$12, $12, 11
	addiu	$15, $15, 11
	addiu	$14, $14, 11
	.loc	8 45 25
	beq	$11, $8, .trax_main.195
	addiu	$6, $6, 11
.trax_main.194:
	sw	$26, 32($sp)
	j	.trax_main.154
	sw	$f5, 36($sp)
.trax_main.195:
	move	$f0, $3
.trax_main.196:
	movn	$f21, $3, $f0
.trax_main.197:
	.loc	6 70 54
	LOAD	$12, $23, 10
	lw	$25, 16($sp)
	mul_s	$11, $25, $f21
	lw	$10, 24($sp)
	mul	$12, $12, $10
	lw	$24, 20($sp)
	.loc	3 28 90
	addu	$15, $24, $12
	.loc	4 53 63
	LOAD	$12, $15, 4
	.loc	4 53 79
	LOAD	$14, $15, 5
	.loc	4 53 95
	LOAD	$15, $15, 6
	lw	$7, 12($sp)
	add_s	$11, $7, $11
	.loc	4 25 78
	mul_s	$f12, $12, $11
	.loc	4 25 87
	mul_s	$f14, $14, $11
	.loc	4 25 96
	mul_s	$f16, $15, $11
.trax_main.198:
	FPMIN	$12, $f12, $f17
	lw	$11, 8($sp)
	mul	$9, $9, $11
	FPMAX	$14, $12, $zero
	lw	$12, 4($sp)
	.loc	4 58 22
	addu	$9, $12, $9
	FPMIN	$15, $f14, $f17
	.loc	4 59 20
	STORE	$9, $14, 0
	FPMAX	$14, $15, $zero
	FPMIN	$15, $f16, $f17
	.loc	4 60 20
	STORE	$9, $14, 1
	FPMAX	$14, $15, $zero
	.loc	4 61 20
	STORE	$9, $14, 2
	.loc	1 14 69
	ATOMIC_INC	$9, $zero
	lw	$22, 0($sp)
	.loc	1 14 47
	slt	$14, $9, $22
	beqz	$14, .trax_main.201
	nop
.trax_main.199:
	lw	$f9, 124($sp)
	sw	$22, 0($sp)
	sw	$12, 4($sp)
	sw	$11, 8($sp)
	sw	$7, 12($sp)
	sw	$25, 16($sp)
	sw	$24, 20($sp)
	sw	$10, 24($sp)
	sw	$f2, 28($sp)
	sw	$26, 32($sp)
	sw	$f5, 36($sp)
	j	.trax_main.3
	sw	$21, 56($sp)
.trax_main.201:
	jr	$ra
	addiu	$sp, $sp, 896
.TRaX_INIT:
