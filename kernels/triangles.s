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
	LOAD	$12, $zero, 10
	.loc	3 32 67
	LOAD	$14, $zero, 11
	.loc	2 92 49
	LOAD	$13, $zero, 12
	.loc	2 84 48
	LOAD	$f21, $zero, 1
	.loc	2 85 48
	LOAD	$8, $zero, 4
	.loc	4 53 63
	LOAD	$f11, $12, 12
	sw	$f11, 112($sp)
	LOAD	$f14, $12, 15
	sw	$f14, 116($sp)
	.loc	2 86 53
	LOAD	$f7, $zero, 2
	sw	$f7, 120($sp)
	.loc	4 53 63
	LOAD	$f6, $12, 18
	sw	$f6, 100($sp)
	.loc	2 87 53
	LOAD	$f11, $zero, 5
	sw	$f11, 104($sp)
	.loc	4 53 79
	LOAD	$f3, $12, 13
	sw	$f3, 92($sp)
	LOAD	$f7, $12, 16
	sw	$f7, 96($sp)
	LOAD	$f5, $12, 19
	sw	$f5, 88($sp)
	.loc	4 53 95
	LOAD	$f5, $12, 14
	sw	$f5, 80($sp)
	LOAD	$f5, $12, 17
	sw	$f5, 84($sp)
	LOAD	$4, $12, 20
	sw	$4, 76($sp)
	.loc	2 94 56
	LOAD	$f19, $zero, 29
	.loc	2 93 53
	LOAD	$10, $zero, 28
	sw	$10, 36($sp)
	.loc	4 53 63
	LOAD	$10, $12, 0
	.loc	4 53 79
	LOAD	$11, $12, 1
	.loc	4 53 95
	LOAD	$12, $12, 2
	.loc	4 53 63
	LOAD	$15, $14, 0
	sw	$15, 60($sp)
	.loc	4 53 79
	LOAD	$15, $14, 1
	sw	$15, 64($sp)
	.loc	4 53 95
	LOAD	$18, $14, 2
	sw	$18, 68($sp)
	.loc	4 53 63
	LOAD	$f15, $13, 0
	sw	$f15, 52($sp)
	.loc	4 53 79
	LOAD	$f16, $13, 1
	sw	$f16, 48($sp)
	.loc	4 53 95
	LOAD	$f17, $13, 2
	sw	$f17, 44($sp)
	.loc	2 90 53
	LOAD	$26, $zero, 9
	sw	$26, 20($sp)
	.loc	2 88 55
	LOAD	$f9, $zero, 7
	sw	$f9, 4($sp)
	.loc	5 10 25
	LOADIMM	$25, 1
	.loc	1 14 47
	mul	$f17, $f21, $8
	sw	$f17, 0($sp)
	sw	$f21, 124($sp)
	LOADIMM	$f8, 1065353216
	LOADIMM	$f18, 3
	sw	$f18, 8($sp)
	LOADIMM	$1, 1045220557
	sw	$1, 12($sp)
	LOADIMM	$24, 1061997773
	sw	$24, 16($sp)
	LOADIMM	$4, 25
	sw	$4, 24($sp)
	LOADIMM	$2, 0
	.loc	5 10 25
	LOADIMM	$3, 2139095040
	.loc	6 227 108
	LOADIMM	$6, 2147483647
	LOADIMM	$17, 1077936128
	sw	$17, 28($sp)
	LOADIMM	$f4, 876609538
	LOADIMM	$f12, 1073741824
	LOADIMM	$16, 882900995
	LOADIMM	$8, 872415233
	sw	$8, 32($sp)
	LOADIMM	$f24, 1166018560
	.loc	1 14 47
	slt	$7, $9, $f17
	LOADIMM	$20, 2
	sw	$20, 40($sp)
	.loc	5 27 14
	negu	$4, $25
	sw	$4, 72($sp)
	LOADIMM	$19, 528482304
	LOADIMM	$21, 864026625
	LOADIMM	$22, 1602224128
	.loc	3 47 13
	LOADIMM	$23, 226492416
	.loc	3 45 13
	LOADIMM	$fp, 16777216
	LOADIMM	$20, 887095302
	sw	$20, 56($sp)
	LOADIMM	$f0, 1056964608
	.loc	1 14 47
	beqz	$7, .trax_main.201
	sw	$f0, 108($sp)
.trax_main.1:
	lw	$f21, 124($sp)
.trax_main.3:
	.loc	1 15 23
	div	$zero, $9, $f21
	sw	$f21, 124($sp)
	mfhi	$f9
	.loc	5 53 24
	cvt_s_w	$f9, $f9
	.loc	1 15 39
	mflo	$f2
	lw	$f0, 108($sp)
	add_s	$f10, $f9, $f0
	.loc	5 54 24
	cvt_s_w	$f2, $f2
	mul_s	$f10, $f10, $f12
	add_s	$f3, $f2, $f0
	lw	$f7, 120($sp)
	.loc	5 53 43
	mul_s	$f11, $f10, $f7
	mul_s	$f3, $f3, $f12
	sub_s	$26, $f11, $f8
	lw	$f11, 104($sp)
	.loc	5 54 43
	mul_s	$f5, $f3, $f11
	lw	$f14, 116($sp)
	.loc	4 25 78
	mul_s	$f13, $f14, $26
	sub_s	$1, $f5, $f8
	lw	$f7, 96($sp)
	.loc	4 25 87
	mul_s	$f2, $f7, $26
	lw	$f11, 112($sp)
	.loc	4 22 82
	add_s	$f5, $f11, $f13
	lw	$f6, 100($sp)
	.loc	4 25 78
	mul_s	$f7, $f6, $1
	lw	$f3, 92($sp)
	.loc	4 22 93
	add_s	$f1, $f3, $f2
	lw	$14, 88($sp)
	.loc	4 25 87
	mul_s	$f3, $14, $1
	lw	$f0, 84($sp)
	.loc	4 25 96
	mul_s	$7, $f0, $26
	.loc	4 22 82
	add_s	$26, $f5, $f7
	.loc	4 22 93
	add_s	$27, $f1, $f3
	lw	$f5, 80($sp)
	.loc	4 22 104
	add_s	$4, $f5, $7
	lw	$13, 76($sp)
	.loc	4 25 96
	mul_s	$7, $13, $1
	.loc	4 27 73
	mul_s	$f6, $26, $26
	.loc	4 27 85
	mul_s	$f9, $27, $27
	.loc	4 22 104
	add_s	$f23, $4, $7
	.loc	4 27 85
	add_s	$7, $f6, $f9
	.loc	4 27 97
	mul_s	$f1, $f23, $f23
	add_s	$f0, $7, $f1
	FPINVSQRT	$f25, $f0
	.loc	4 25 78
	mul_s	$f27, $26, $f25
	.loc	4 25 87
	mul_s	$f28, $27, $f25
	.loc	6 94 22
	and_m	$f30, $f27, $6
	.loc	6 94 43
	and_m	$f29, $f28, $6
	.loc	6 95 18
	c_ole_s	$f29, $f30
	bc1f	.trax_main.8
	.loc	4 25 96
	mul_s	$f5, $f23, $f25
.trax_main.5:
	.loc	6 94 64
	and_m	$f5, $f5, $6
	.loc	6 95 30
	c_ole_s	$f5, $f30
	bc1t	.trax_main.9
	move	$8, $2
.trax_main.8:
	mul_s	$f9, $f23, $f25
	and_m	$f9, $f9, $6
	c_ole_s	$f9, $f29
	lw	$20, 40($sp)
	move	$8, $20
	movt	$8, $25, $fcc0
.trax_main.9:
	.loc	6 89 64
	beqz	$8, .trax_main.12
	move	$15, $f27
.trax_main.11:
	mul_s	$15, $f23, $f25
	xori	$f13, $8, 1
	movz	$15, $f28, $f13
.trax_main.12:
	addiu	$f5, $8, 1
	xori	$f14, $8, 2
	movz	$f5, $2, $f14
	addiu	$5, $f5, 1
	xori	$f15, $f5, 2
	movz	$5, $2, $f15
	c_olt_s	$15, $zero
	move	$f2, $f5
	movt	$f2, $5, $fcc0
	beqz	$f2, .trax_main.15
	move	$13, $f27
.trax_main.14:
	mul_s	$13, $f23, $f25
	xori	$14, $f2, 1
	movz	$13, $f28, $14
.trax_main.15:
	c_olt_s	$15, $zero
	movt	$5, $f5, $fcc0
	beqz	$5, .trax_main.18
	move	$26, $f27
.trax_main.17:
	mul_s	$26, $f23, $f25
	xori	$14, $5, 1
	movz	$26, $f28, $14
.trax_main.18:
	.loc	7 48 16
	div_s	$13, $13, $15
	div_s	$14, $26, $15
	FPINV	$15, $15
	xori	$24, $f2, 1
	xori	$26, $8, 1
	xori	$27, $5, 1
	move	$f3, $12
	movz	$f3, $11, $24
	move	$f26, $12
	movz	$f26, $11, $26
	move	$f31, $12
	movz	$f31, $11, $27
	movz	$f3, $10, $f2
	movz	$f26, $10, $8
	.loc	6 262 25
	blez	$f19, .trax_main.20
	movz	$f31, $10, $5
.trax_main.19:
	move	$f10, $2
	lw	$f13, 36($sp)
	move	$18, $3
	j	.trax_main.21
	lw	$f22, 72($sp)
.trax_main.20:
	move	$18, $3
	j	.trax_main.57
	lw	$f22, 72($sp)
.trax_main.21:
	.loc	6 184 50
	addu	$26, $f13, $8
	.loc	6 187 63
	LOAD	$27, $26, 6
	.loc	6 186 63
	LOAD	$1, $26, 3
	.loc	6 184 18
	addu	$f5, $f13, $f2
	.loc	6 184 34
	addu	$f15, $f13, $5
	.loc	6 187 23
	LOAD	$f1, $f5, 6
	.loc	6 186 43
	LOAD	$f6, $f15, 3
	.loc	6 187 43
	LOAD	$4, $f15, 6
	.loc	6 186 23
	LOAD	$24, $f5, 3
	.loc	6 197 58
	sub_s	$27, $27, $f26
	.loc	6 196 58
	sub_s	$7, $1, $f26
	.loc	6 197 22
	sub_s	$1, $f1, $f3
	.loc	6 200 29
	mul_s	$f1, $13, $27
	.loc	6 196 40
	sub_s	$f6, $f6, $f31
	.loc	6 199 51
	mul_s	$f7, $14, $7
	.loc	6 197 40
	sub_s	$f9, $4, $f31
	.loc	6 200 51
	mul_s	$f11, $14, $27
	.loc	6 196 22
	sub_s	$24, $24, $f3
	.loc	6 199 29
	mul_s	$f0, $13, $7
	.loc	6 200 29
	sub_s	$4, $1, $f1
	.loc	6 199 51
	sub_s	$1, $f6, $f7
	.loc	6 200 51
	sub_s	$f16, $f9, $f11
	.loc	6 199 29
	sub_s	$f14, $24, $f0
	.loc	6 143 19
	mul_s	$f18, $4, $1
	.loc	6 143 27
	mul_s	$f6, $f16, $f14
	sub_s	$24, $f18, $f6
	.loc	6 144 23
	c_eq_s	$24, $zero
	bc1f	.trax_main.24
	nop
.trax_main.23:
	mul_s	$24, $f24, $4
	mul_s	$f1, $f24, $1
	mul_s	$f7, $f24, $f16
	mul_s	$f9, $f24, $f14
	.loc	6 134 27
	sub_s	$f0, $24, $4
	.loc	6 134 47
	sub_s	$f11, $f1, $1
	.loc	6 134 27
	sub_s	$f17, $f7, $f16
	.loc	6 134 47
	sub_s	$17, $f9, $f14
	.loc	6 134 27
	sub_s	$24, $24, $f0
	.loc	6 134 47
	sub_s	$f21, $f1, $f11
	.loc	6 134 27
	sub_s	$f7, $f7, $f17
	.loc	6 134 47
	sub_s	$f17, $f9, $17
	.loc	6 135 20
	sub_s	$f9, $4, $24
	.loc	6 136 34
	mul_s	$f0, $24, $f21
	.loc	6 135 20
	sub_s	$f11, $f16, $f7
	.loc	6 136 34
	mul_s	$17, $f7, $f17
	.loc	6 135 33
	sub_s	$f1, $1, $f21
	.loc	6 136 34
	sub_s	$f0, $f18, $f0
	.loc	6 136 45
	mul_s	$f21, $f9, $f21
	.loc	6 135 33
	sub_s	$f18, $f14, $f17
	.loc	6 136 34
	sub_s	$17, $f6, $17
	.loc	6 136 45
	mul_s	$f17, $f11, $f17
	sub_s	$f0, $f0, $f21
	.loc	6 136 56
	mul_s	$f6, $24, $f1
	.loc	6 136 45
	sub_s	$24, $17, $f17
	.loc	6 136 56
	mul_s	$f7, $f7, $f18
	.loc	6 136 17
	mul_s	$f1, $f9, $f1
	.loc	6 136 56
	sub_s	$f0, $f0, $f6
	.loc	6 136 17
	mul_s	$f6, $f11, $f18
	.loc	6 136 56
	sub_s	$24, $24, $f7
	sub_s	$f0, $f1, $f0
	sub_s	$24, $f6, $24
	.loc	6 145 60
	sub_s	$24, $f0, $24
.trax_main.24:
	.loc	6 185 63
	LOAD	$26, $26, 0
	.loc	6 185 23
	LOAD	$f0, $f5, 0
	.loc	6 185 43
	LOAD	$f1, $f15, 0
	.loc	6 195 58
	sub_s	$26, $26, $f26
	.loc	6 195 22
	sub_s	$f0, $f0, $f3
	.loc	6 198 29
	mul_s	$f5, $13, $26
	.loc	6 195 40
	sub_s	$f1, $f1, $f31
	.loc	6 198 51
	mul_s	$f6, $14, $26
	.loc	6 198 29
	sub_s	$f5, $f0, $f5
	.loc	6 198 51
	sub_s	$f6, $f1, $f6
	.loc	6 143 19
	mul_s	$f7, $f5, $f16
	.loc	6 143 27
	mul_s	$f18, $f6, $4
	sub_s	$f15, $f7, $f18
	.loc	6 144 23
	c_eq_s	$f15, $zero
	bc1f	.trax_main.27
	mul_s	$f1, $f24, $f5
.trax_main.26:
	mul_s	$f9, $f24, $f16
	mul_s	$f11, $f24, $f6
	mul_s	$f17, $f24, $4
	.loc	6 134 27
	sub_s	$f0, $f1, $f5
	sub_s	$17, $f9, $f16
	sub_s	$f20, $f11, $f6
	sub_s	$20, $f17, $4
	sub_s	$f15, $f1, $f0
	sub_s	$f21, $f9, $17
	sub_s	$f9, $f11, $f20
	sub_s	$f17, $f17, $20
	.loc	6 135 20
	sub_s	$f11, $f5, $f15
	.loc	6 136 34
	mul_s	$f0, $f15, $f21
	.loc	6 135 20
	sub_s	$f1, $f6, $f9
	.loc	6 136 34
	mul_s	$17, $f9, $f17
	sub_s	$f16, $f16, $f21
	sub_s	$f0, $f7, $f0
	.loc	6 136 45
	mul_s	$f7, $f11, $f21
	sub_s	$4, $4, $f17
	.loc	6 136 34
	sub_s	$f18, $f18, $17
	.loc	6 136 45
	mul_s	$f17, $f1, $f17
	sub_s	$f0, $f0, $f7
	.loc	6 136 56
	mul_s	$f15, $f15, $f16
	.loc	6 136 45
	sub_s	$f7, $f18, $f17
	.loc	6 136 56
	mul_s	$f17, $f9, $4
	.loc	6 136 17
	mul_s	$f9, $f11, $f16
	.loc	6 136 56
	sub_s	$f0, $f0, $f15
	.loc	6 136 17
	mul_s	$4, $f1, $4
	.loc	6 136 56
	sub_s	$f1, $f7, $f17
	sub_s	$f0, $f9, $f0
	sub_s	$4, $4, $f1
	.loc	6 145 60
	sub_s	$f15, $f0, $4
.trax_main.27:
	.loc	6 143 19
	mul_s	$4, $f14, $f6
	.loc	6 143 27
	mul_s	$f18, $1, $f5
	sub_s	$f16, $4, $f18
	.loc	6 144 23
	c_eq_s	$f16, $zero
	bc1f	.trax_main.30
	mul_s	$f1, $f24, $f14
.trax_main.29:
	mul_s	$f9, $f24, $f6
	mul_s	$f11, $f24, $1
	mul_s	$f17, $f24, $f5
	sub_s	$f0, $f1, $f14
	sub_s	$f16, $f9, $f6
	sub_s	$f20, $f11, $1
	sub_s	$f21, $f17, $f5
	sub_s	$f7, $f1, $f0
	sub_s	$f16, $f9, $f16
	sub_s	$f9, $f11, $f20
	sub_s	$f11, $f17, $f21
	sub_s	$f1, $f14, $f7
	.loc	6 136 34
	mul_s	$f0, $f7, $f16
	sub_s	$1, $1, $f9
	mul_s	$f14, $f9, $f11
	sub_s	$f6, $f6, $f16
	sub_s	$f0, $4, $f0
	.loc	6 136 45
	mul_s	$f16, $f1, $f16
	sub_s	$4, $f5, $f11
	.loc	6 136 34
	sub_s	$f5, $f18, $f14
	.loc	6 136 45
	mul_s	$f11, $1, $f11
	sub_s	$f0, $f0, $f16
	.loc	6 136 56
	mul_s	$f7, $f7, $f6
	.loc	6 136 45
	sub_s	$f5, $f5, $f11
	.loc	6 136 56
	mul_s	$f9, $f9, $4
	.loc	6 136 17
	mul_s	$f1, $f1, $f6
	.loc	6 136 56
	sub_s	$f0, $f0, $f7
	.loc	6 136 17
	mul_s	$1, $1, $4
	.loc	6 136 56
	sub_s	$4, $f5, $f9
	sub_s	$f0, $f1, $f0
	sub_s	$1, $1, $4
	.loc	6 145 60
	sub_s	$f16, $f0, $1
.trax_main.30:
	.loc	6 204 14
	c_olt_s	$24, $zero
	bc1t	.trax_main.37
	.loc	6 204 26
	c_olt_s	$f15, $zero
.trax_main.32:
	bc1t	.trax_main.37
	.loc	6 204 38
	c_olt_s	$f16, $zero
.trax_main.34:
	bc1f	.trax_main.44.d
	.loc	6 206 21
	add_s	$1, $24, $f15
.trax_main.37:
	.loc	6 204 52
	c_olt_s	$zero, $24
	bc1f	.trax_main.39.d
	.loc	6 204 64
	c_olt_s	$zero, $f15
.trax_main.38:
	move	$24, $2
	move	$26, $3
	move	$27, $2
	.loc	6 204 52
	j	.trax_main.54
	move	$1, $2
.trax_main.39:
	.loc	6 204 64
	c_olt_s	$zero, $f15
.trax_main.39.d:
	bc1f	.trax_main.41.d
	.loc	6 204 76
	c_olt_s	$zero, $f16
.trax_main.40:
	move	$24, $2
	move	$26, $3
	move	$27, $2
	.loc	6 204 64
	j	.trax_main.54
	move	$1, $2
.trax_main.41:
	.loc	6 204 76
	c_olt_s	$zero, $f16
.trax_main.41.d:
	bc1f	.trax_main.44.d
	.loc	6 206 21
	add_s	$1, $24, $f15
.trax_main.42:
	move	$24, $2
	move	$26, $3
	move	$27, $2
	.loc	6 204 76
	j	.trax_main.54
	move	$1, $2
.trax_main.44:
	.loc	6 206 21
	add_s	$1, $24, $f15
.trax_main.44.d:
	.loc	6 206 25
	add_s	$1, $1, $f16
	.loc	6 207 17
	and_m	$4, $1, $6
	.loc	6 207 24
	c_olt_s	$zero, $4
	bc1t	.trax_main.46.d
	.loc	6 211 22
	c_olt_s	$1, $zero
.trax_main.45:
	move	$24, $2
	move	$26, $3
	move	$27, $2
	.loc	6 207 24
	j	.trax_main.54
	move	$1, $2
.trax_main.46:
	.loc	6 211 22
	c_olt_s	$1, $zero
.trax_main.46.d:
	bc1f	.trax_main.48
	mul_s	$4, $15, $26
.trax_main.47:
	mul_s	$f0, $15, $7
	mul_s	$4, $24, $4
	mul_s	$f0, $f15, $f0
	mul_s	$f1, $15, $27
	add_s	$4, $4, $f0
	mul_s	$f0, $f16, $f1
	add_s	$4, $4, $f0
	.loc	6 211 30
	j	.trax_main.49
	neg_s	$f6, $4
.trax_main.48:
	.loc	6 209 24
	mul_s	$f1, $15, $26
	.loc	6 209 41
	mul_s	$f5, $15, $7
	.loc	6 210 26
	mul_s	$f0, $24, $f1
	.loc	6 210 35
	mul_s	$f5, $f15, $f5
	.loc	6 209 58
	mul_s	$f1, $15, $27
	.loc	6 210 35
	add_s	$f0, $f0, $f5
	.loc	6 210 44
	mul_s	$f5, $f16, $f1
	add_s	$f6, $f0, $f5
.trax_main.49:
	.loc	6 212 30
	neg_s	$4, $1
	c_olt_s	$1, $zero
	movf	$4, $1, $fcc0
	mul_s	$f0, $zero, $4
	.loc	6 213 23
	c_olt_s	$f0, $f6
	bc1t	.trax_main.51.d
	.loc	6 213 42
	mul_s	$4, $18, $4
.trax_main.50:
	move	$24, $2
	move	$26, $3
	move	$27, $2
	.loc	6 213 23
	j	.trax_main.54
	move	$1, $2
.trax_main.51:
	.loc	6 213 42
	mul_s	$4, $18, $4
.trax_main.51.d:
	c_ole_s	$f6, $4
	bc1t	.trax_main.53.d
	FPINV	$1, $1
.trax_main.52:
	move	$24, $2
	move	$26, $3
	move	$27, $2
	j	.trax_main.54
	move	$1, $2
.trax_main.53:
	FPINV	$1, $1
.trax_main.53.d:
	mul_s	$f0, $15, $26
	mul_s	$7, $15, $7
	mul_s	$4, $24, $f0
	mul_s	$7, $f15, $7
	mul_s	$f0, $15, $27
	add_s	$4, $4, $7
	mul_s	$7, $f16, $f0
	add_s	$4, $4, $7
	.loc	6 216 26
	mul_s	$26, $4, $1
	.loc	6 232 16
	mul_s	$24, $24, $1
	.loc	6 233 16
	mul_s	$27, $f15, $1
	.loc	6 234 16
	mul_s	$1, $f16, $1
.trax_main.54:
	c_olt_s	$26, $18
	addiu	$f10, $f10, 1
	FPMIN	$18, $26, $18
	movt	$f22, $f13, $fcc0
	.loc	6 262 25
	bne	$f10, $f19, .trax_main.21
	addiu	$f13, $f13, 11
.trax_main.57:
	.loc	1 19 22
	bgez	$f22, .trax_main.59
	nop
.trax_main.58:
	lw	$8, 68($sp)
	lw	$13, 64($sp)
	lw	$24, 16($sp)
	lw	$26, 20($sp)
	lw	$27, 60($sp)
	lw	$1, 12($sp)
	lw	$4, 24($sp)
	lw	$f0, 28($sp)
	lw	$f1, 32($sp)
	lw	$f7, 44($sp)
	lw	$f15, 52($sp)
	lw	$f16, 48($sp)
	j	.trax_main.198
	lw	$f20, 56($sp)
.trax_main.59:
	.loc	4 53 79
	LOAD	$15, $f22, 4
	LOAD	$18, $f22, 1
	.loc	4 53 95
	LOAD	$f31, $f22, 8
	LOAD	$8, $f22, 2
	LOAD	$13, $f22, 5
	.loc	4 53 79
	LOAD	$14, $f22, 7
	.loc	4 53 63
	LOAD	$5, $f22, 6
	LOAD	$f2, $f22, 0
	LOAD	$f3, $f22, 3
	.loc	4 23 93
	sub_s	$4, $15, $18
	.loc	4 23 104
	sub_s	$f7, $f31, $8
	sub_s	$f10, $13, $8
	.loc	4 23 93
	sub_s	$f5, $14, $18
	.loc	4 23 82
	sub_s	$f6, $5, $f2
	sub_s	$f9, $f3, $f2
	.loc	4 31 21
	mul_s	$f11, $4, $f7
	.loc	4 31 33
	mul_s	$f13, $f10, $f5
	.loc	4 31 44
	mul_s	$f10, $f10, $f6
	.loc	4 31 56
	mul_s	$f14, $f9, $f7
	.loc	4 31 33
	sub_s	$7, $f11, $f13
	.loc	4 31 56
	sub_s	$f1, $f10, $f14
	.loc	4 31 67
	mul_s	$f5, $f9, $f5
	.loc	4 31 79
	mul_s	$f7, $4, $f6
	.loc	4 27 73
	mul_s	$f13, $7, $7
	.loc	4 27 85
	mul_s	$f15, $f1, $f1
	.loc	4 31 79
	sub_s	$f5, $f5, $f7
	.loc	4 27 85
	add_s	$f9, $f13, $f15
	.loc	4 27 97
	mul_s	$f10, $f5, $f5
	mul_s	$24, $f23, $f25
	add_s	$f10, $f9, $f10
	FPINVSQRT	$f6, $f10
	.loc	4 25 78
	mul_s	$f26, $7, $f6
	.loc	4 25 87
	mul_s	$f25, $f1, $f6
	.loc	4 27 73
	mul_s	$f10, $f26, $f27
	.loc	4 27 85
	mul_s	$f13, $f25, $f28
	.loc	4 25 96
	mul_s	$f23, $f5, $f6
	.loc	4 27 85
	add_s	$f7, $f10, $f13
	.loc	4 27 97
	mul_s	$f9, $f23, $24
	add_s	$f9, $f7, $f9
	.loc	3 35 98
	c_olt_s	$zero, $f9
	bc1f	.trax_main.62.d
	.loc	6 95 18
	c_ole_s	$f29, $f30
.trax_main.61:
	.loc	4 26 62
	neg_s	$f26, $f26
	.loc	4 26 68
	neg_s	$f25, $f25
	.loc	4 26 74
	neg_s	$f23, $f23
.trax_main.62:
	.loc	6 95 18
	c_ole_s	$f29, $f30
.trax_main.62.d:
	bc1f	.trax_main.67
	and_m	$f10, $24, $6
.trax_main.64:
	.loc	6 95 30
	c_ole_s	$f10, $f30
	bc1t	.trax_main.68
	move	$26, $2
.trax_main.67:
	and_m	$f13, $24, $6
	c_ole_s	$f13, $f29
	lw	$20, 40($sp)
	move	$26, $20
	movt	$26, $25, $fcc0
.trax_main.68:
	xori	$f13, $26, 1
	addiu	$4, $26, 1
	xori	$f14, $26, 2
	move	$f29, $24
	movz	$f29, $f28, $f13
	movz	$4, $2, $f14
	movz	$f29, $f27, $26
	addiu	$27, $4, 1
	xori	$f16, $4, 2
	movz	$27, $2, $f16
	c_olt_s	$f29, $zero
	move	$f16, $4
	movt	$f16, $27, $fcc0
	movt	$27, $4, $fcc0
	xori	$f17, $f16, 1
	xori	$f0, $27, 1
	move	$f15, $24
	movz	$f15, $f28, $f17
	movz	$24, $f28, $f0
	movz	$f15, $f27, $f16
	movz	$24, $f27, $27
	.loc	7 48 16
	div_s	$f15, $f15, $f29
	div_s	$f14, $24, $f29
	.loc	6 184 50
	addu	$24, $f22, $26
	.loc	6 187 63
	LOAD	$4, $24, 6
	.loc	6 186 63
	LOAD	$f7, $24, 3
	.loc	6 184 18
	addu	$7, $f22, $f16
	xori	$f0, $26, 1
	.loc	6 184 34
	addu	$f27, $f22, $27
	.loc	6 187 23
	LOAD	$1, $7, 6
	move	$f28, $12
	movz	$f28, $11, $f0
	.loc	6 186 43
	LOAD	$f18, $f27, 3
	.loc	6 187 43
	LOAD	$f9, $f27, 6
	.loc	6 186 23
	LOAD	$f6, $7, 3
	xori	$f0, $f16, 1
	movz	$f28, $10, $26
	xori	$26, $27, 1
	move	$f5, $12
	movz	$f5, $11, $f0
	.loc	6 197 58
	sub_s	$f10, $4, $f28
	move	$f30, $12
	movz	$f30, $11, $26
	.loc	6 196 58
	sub_s	$f13, $f7, $f28
	movz	$f5, $10, $f16
	movz	$f30, $10, $27
	.loc	6 197 22
	sub_s	$26, $1, $f5
	.loc	6 200 29
	mul_s	$27, $f15, $f10
	.loc	6 196 40
	sub_s	$1, $f18, $f30
	.loc	6 199 51
	mul_s	$4, $f14, $f13
	.loc	6 197 40
	sub_s	$f1, $f9, $f30
	.loc	6 200 51
	mul_s	$f0, $f14, $f10
	.loc	6 196 22
	sub_s	$f18, $f6, $f5
	.loc	6 199 29
	mul_s	$f6, $f15, $f13
	.loc	6 200 29
	sub_s	$f16, $26, $27
	.loc	6 199 51
	sub_s	$26, $1, $4
	.loc	6 200 51
	sub_s	$4, $f1, $f0
	.loc	6 199 29
	sub_s	$1, $f18, $f6
	.loc	6 143 19
	mul_s	$f18, $f16, $26
	.loc	6 143 27
	mul_s	$f6, $4, $1
	sub_s	$27, $f18, $f6
	.loc	6 144 23
	c_eq_s	$27, $zero
	bc1f	.trax_main.71
	nop
.trax_main.70:
	mul_s	$27, $f24, $f16
	mul_s	$f1, $f24, $26
	mul_s	$f17, $f24, $4
	mul_s	$f11, $f24, $1
	.loc	6 134 27
	sub_s	$f0, $27, $f16
	.loc	6 134 47
	sub_s	$f7, $f1, $26
	.loc	6 134 27
	sub_s	$f9, $f17, $4
	.loc	6 134 47
	sub_s	$17, $f11, $1
	.loc	6 134 27
	sub_s	$27, $27, $f0
	.loc	6 134 47
	sub_s	$f21, $f1, $f7
	.loc	6 134 27
	sub_s	$f7, $f17, $f9
	.loc	6 134 47
	sub_s	$f17, $f11, $17
	.loc	6 135 20
	sub_s	$f1, $f16, $27
	.loc	6 136 34
	mul_s	$f0, $27, $f21
	.loc	6 135 20
	sub_s	$f9, $4, $f7
	.loc	6 136 34
	mul_s	$17, $f7, $f17
	.loc	6 135 33
	sub_s	$f11, $26, $f21
	.loc	6 136 34
	sub_s	$f0, $f18, $f0
	.loc	6 136 45
	mul_s	$20, $f1, $f21
	.loc	6 135 33
	sub_s	$f18, $1, $f17
	.loc	6 136 34
	sub_s	$f20, $f6, $17
	.loc	6 136 45
	mul_s	$f17, $f9, $f17
	sub_s	$f0, $f0, $20
	.loc	6 136 56
	mul_s	$f6, $27, $f11
	.loc	6 136 45
	sub_s	$27, $f20, $f17
	.loc	6 136 56
	mul_s	$f7, $f7, $f18
	.loc	6 136 17
	mul_s	$f1, $f1, $f11
	.loc	6 136 56
	sub_s	$f0, $f0, $f6
	.loc	6 136 17
	mul_s	$f6, $f9, $f18
	.loc	6 136 56
	sub_s	$27, $27, $f7
	sub_s	$f0, $f1, $f0
	sub_s	$27, $f6, $27
	.loc	6 145 60
	sub_s	$27, $f0, $27
.trax_main.71:
	.loc	6 185 63
	LOAD	$24, $24, 0
	.loc	6 185 23
	LOAD	$7, $7, 0
	.loc	6 185 43
	LOAD	$f17, $f27, 0
	.loc	6 195 58
	sub_s	$24, $24, $f28
	.loc	6 195 22
	sub_s	$7, $7, $f5
	.loc	6 198 29
	mul_s	$f0, $f15, $24
	.loc	6 195 40
	sub_s	$f18, $f17, $f30
	.loc	6 198 51
	mul_s	$f1, $f14, $24
	.loc	6 198 29
	sub_s	$f5, $7, $f0
	.loc	6 198 51
	sub_s	$f6, $f18, $f1
	.loc	6 143 19
	mul_s	$f15, $f5, $4
	.loc	6 143 27
	mul_s	$f14, $f6, $f16
	sub_s	$7, $f15, $f14
	.loc	6 144 23
	c_eq_s	$7, $zero
	bc1f	.trax_main.74
	nop
.trax_main.73:
	mul_s	$7, $f24, $f5
	mul_s	$f1, $f24, $4
	mul_s	$f11, $f24, $f6
	mul_s	$f17, $f24, $f16
	.loc	6 134 27
	sub_s	$f0, $7, $f5
	sub_s	$f7, $f1, $4
	sub_s	$f18, $f11, $f6
	sub_s	$17, $f17, $f16
	sub_s	$7, $7, $f0
	sub_s	$f9, $f1, $f7
	sub_s	$f7, $f11, $f18
	sub_s	$f17, $f17, $17
	.loc	6 135 20
	sub_s	$f1, $f5, $7
	.loc	6 136 34
	mul_s	$f0, $7, $f9
	.loc	6 135 20
	sub_s	$f18, $f6, $f7
	.loc	6 136 34
	mul_s	$f11, $f7, $f17
	sub_s	$4, $4, $f9
	sub_s	$f0, $f15, $f0
	.loc	6 136 45
	mul_s	$f9, $f1, $f9
	sub_s	$f16, $f16, $f17
	.loc	6 136 34
	sub_s	$f11, $f14, $f11
	.loc	6 136 45
	mul_s	$f14, $f18, $f17
	sub_s	$f0, $f0, $f9
	.loc	6 136 56
	mul_s	$f9, $7, $4
	.loc	6 136 45
	sub_s	$7, $f11, $f14
	.loc	6 136 56
	mul_s	$f7, $f7, $f16
	.loc	6 136 17
	mul_s	$4, $f1, $4
	.loc	6 136 56
	sub_s	$f0, $f0, $f9
	.loc	6 136 17
	mul_s	$f1, $f18, $f16
	.loc	6 136 56
	sub_s	$7, $7, $f7
	sub_s	$4, $4, $f0
	sub_s	$7, $f1, $7
	.loc	6 145 60
	sub_s	$7, $4, $7
.trax_main.74:
	.loc	6 143 19
	mul_s	$f16, $1, $f6
	.loc	6 143 27
	mul_s	$f15, $26, $f5
	sub_s	$f14, $f16, $f15
	.loc	6 144 23
	c_eq_s	$f14, $zero
	bc1f	.trax_main.77
	mul_s	$4, $f24, $1
.trax_main.76:
	mul_s	$f1, $f24, $f6
	mul_s	$f9, $f24, $26
	mul_s	$f11, $f24, $f5
	sub_s	$f0, $4, $1
	sub_s	$f7, $f1, $f6
	sub_s	$f14, $f9, $26
	sub_s	$f17, $f11, $f5
	sub_s	$4, $4, $f0
	sub_s	$f1, $f1, $f7
	sub_s	$f7, $f9, $f14
	sub_s	$f11, $f11, $f17
	sub_s	$1, $1, $4
	.loc	6 136 34
	mul_s	$f0, $4, $f1
	sub_s	$f14, $26, $f7
	mul_s	$f17, $f7, $f11
	sub_s	$26, $f6, $f1
	sub_s	$f0, $f16, $f0
	.loc	6 136 45
	mul_s	$f1, $1, $f1
	sub_s	$f16, $f5, $f11
	.loc	6 136 34
	sub_s	$f17, $f15, $f17
	.loc	6 136 45
	mul_s	$f5, $f14, $f11
	sub_s	$f0, $f0, $f1
	.loc	6 136 56
	mul_s	$4, $4, $26
	.loc	6 136 45
	sub_s	$f17, $f17, $f5
	.loc	6 136 56
	mul_s	$f1, $f7, $f16
	.loc	6 136 17
	mul_s	$26, $1, $26
	.loc	6 136 56
	sub_s	$1, $f0, $4
	.loc	6 136 17
	mul_s	$4, $f14, $f16
	.loc	6 136 56
	sub_s	$f0, $f17, $f1
	sub_s	$26, $26, $1
	sub_s	$1, $4, $f0
	.loc	6 145 60
	sub_s	$f14, $26, $1
.trax_main.77:
	.loc	6 204 14
	c_olt_s	$27, $zero
	bc1t	.trax_main.84
	.loc	6 204 26
	c_olt_s	$7, $zero
.trax_main.79:
	bc1t	.trax_main.84
	.loc	6 204 38
	c_olt_s	$f14, $zero
.trax_main.81:
	bc1f	.trax_main.91.d
	.loc	6 206 21
	add_s	$26, $27, $7
.trax_main.84:
	.loc	6 204 52
	c_olt_s	$zero, $27
	bc1f	.trax_main.86.d
	.loc	6 204 64
	c_olt_s	$zero, $7
.trax_main.85:
	move	$24, $3
	move	$7, $2
	move	$f5, $2
	.loc	6 204 52
	j	.trax_main.101
	move	$f6, $2
.trax_main.86:
	.loc	6 204 64
	c_olt_s	$zero, $7
.trax_main.86.d:
	bc1f	.trax_main.88.d
	.loc	6 204 76
	c_olt_s	$zero, $f14
.trax_main.87:
	move	$24, $3
	move	$7, $2
	move	$f5, $2
	.loc	6 204 64
	j	.trax_main.101
	move	$f6, $2
.trax_main.88:
	.loc	6 204 76
	c_olt_s	$zero, $f14
.trax_main.88.d:
	bc1f	.trax_main.91.d
	.loc	6 206 21
	add_s	$26, $27, $7
.trax_main.89:
	move	$24, $3
	move	$7, $2
	move	$f5, $2
	.loc	6 204 76
	j	.trax_main.101
	move	$f6, $2
.trax_main.91:
	.loc	6 206 21
	add_s	$26, $27, $7
.trax_main.91.d:
	.loc	6 206 25
	add_s	$f5, $26, $f14
	.loc	6 207 17
	and_m	$26, $f5, $6
	.loc	6 207 24
	c_olt_s	$zero, $26
	bc1t	.trax_main.93.d
	.loc	6 211 22
	c_olt_s	$f5, $zero
.trax_main.92:
	move	$24, $3
	move	$7, $2
	move	$f5, $2
	.loc	6 207 24
	j	.trax_main.101
	move	$f6, $2
.trax_main.93:
	.loc	6 211 22
	c_olt_s	$f5, $zero
.trax_main.93.d:
	bc1f	.trax_main.95
	FPINV	$26, $f29
.trax_main.94:
	mul_s	$1, $26, $24
	mul_s	$4, $26, $f13
	mul_s	$1, $27, $1
	mul_s	$4, $7, $4
	mul_s	$26, $26, $f10
	add_s	$1, $1, $4
	mul_s	$26, $f14, $26
	add_s	$26, $1, $26
	.loc	6 211 30
	j	.trax_main.96
	neg_s	$f15, $26
.trax_main.95:
	FPINV	$26, $f29
	.loc	6 209 24
	mul_s	$1, $26, $24
	.loc	6 209 41
	mul_s	$4, $26, $f13
	.loc	6 210 26
	mul_s	$1, $27, $1
	.loc	6 210 35
	mul_s	$4, $7, $4
	.loc	6 209 58
	mul_s	$26, $26, $f10
	.loc	6 210 35
	add_s	$1, $1, $4
	.loc	6 210 44
	mul_s	$26, $f14, $26
	add_s	$f15, $1, $26
.trax_main.96:
	.loc	6 212 30
	neg_s	$26, $f5
	c_olt_s	$f5, $zero
	movf	$26, $f5, $fcc0
	mul_s	$1, $zero, $26
	.loc	6 213 23
	c_olt_s	$1, $f15
	bc1t	.trax_main.98.d
	mul_s	$26, $3, $26
.trax_main.97:
	move	$24, $3
	move	$7, $2
	move	$f5, $2
	j	.trax_main.101
	move	$f6, $2
.trax_main.98:
	mul_s	$26, $3, $26
.trax_main.98.d:
	.loc	6 213 42
	c_ole_s	$f15, $26
	bc1t	.trax_main.100.d
	FPINV	$1, $f29
.trax_main.99:
	move	$24, $3
	move	$7, $2
	move	$f5, $2
	j	.trax_main.101
	move	$f6, $2
.trax_main.100:
	FPINV	$1, $f29
.trax_main.100.d:
	FPINV	$26, $f5
	mul_s	$24, $1, $24
	mul_s	$4, $1, $f13
	mul_s	$24, $27, $24
	mul_s	$4, $7, $4
	mul_s	$1, $1, $f10
	add_s	$24, $24, $4
	mul_s	$1, $f14, $1
	.loc	6 232 16
	mul_s	$f6, $27, $26
	add_s	$24, $24, $1
	.loc	6 233 16
	mul_s	$7, $7, $26
	.loc	6 216 26
	mul_s	$24, $24, $26
	.loc	6 234 16
	mul_s	$f5, $f14, $26
.trax_main.101:
	.loc	4 25 78
	mul_s	$27, $f2, $f6
	mul_s	$1, $f3, $7
	.loc	4 25 87
	mul_s	$24, $18, $f6
	mul_s	$26, $15, $7
	.loc	3 81 37
	and_m	$15, $27, $6
	.loc	3 81 51
	and_m	$f1, $1, $6
	.loc	4 25 78
	mul_s	$4, $5, $f5
	.loc	3 82 37
	and_m	$f2, $24, $6
	.loc	3 82 51
	and_m	$f0, $26, $6
	.loc	4 25 87
	mul_s	$14, $14, $f5
	.loc	4 25 96
	mul_s	$5, $8, $f6
	mul_s	$7, $13, $7
	.loc	3 81 51
	add_s	$13, $15, $f1
	.loc	3 82 51
	add_s	$8, $f2, $f0
	.loc	3 81 65
	and_m	$15, $4, $6
	.loc	3 82 65
	and_m	$f0, $14, $6
	.loc	3 83 37
	and_m	$f1, $5, $6
	.loc	3 83 51
	and_m	$f6, $7, $6
	.loc	4 25 96
	mul_s	$f2, $f31, $f5
	.loc	3 81 65
	add_s	$f3, $13, $15
	.loc	3 82 65
	add_s	$13, $8, $f0
	.loc	3 83 51
	add_s	$8, $f1, $f6
	.loc	3 83 65
	and_m	$15, $f2, $6
	lw	$f20, 56($sp)
	mul_s	$f0, $f20, $f3
	mul_s	$13, $f20, $13
	add_s	$8, $8, $15
	.loc	3 84 21
	and_m	$f1, $f26, $6
	.loc	3 84 39
	and_m	$f3, $f25, $6
	.loc	3 84 28
	mul_s	$15, $f1, $f0
	.loc	3 84 46
	mul_s	$f0, $f3, $13
	mul_s	$8, $f20, $8
	.loc	3 84 57
	and_m	$13, $f23, $6
	.loc	3 84 46
	add_s	$15, $15, $f0
	.loc	3 84 64
	mul_s	$8, $13, $8
	add_s	$8, $15, $8
	.loc	3 85 37
	mul_s	$13, $8, $f26
	.loc	3 60 18
	c_olt_s	$zero, $13
	bc1f	.trax_main.107
	add_s	$15, $27, $1
.trax_main.102:
	add_s	$15, $15, $4
	add_s	$f15, $15, $13
	.loc	3 44 21
	and_m	$13, $f15, $6
	.loc	3 45 13
	c_olt_s	$13, $fp
	bc1t	.trax_main.115
	add_s	$15, $f15, $25
.trax_main.104:
	.loc	3 47 13
	c_olt_s	$13, $23
	bc1f	.trax_main.106.d
	mul_s	$13, $13, $21
.trax_main.105:
	mul_s	$13, $f15, $22
	.loc	3 49 27
	and_m	$15, $13, $6
	mul_s	$15, $15, $21
	.loc	3 49 32
	add_s	$13, $13, $15
	.loc	3 49 50
	j	.trax_main.115
	mul_s	$15, $13, $19
.trax_main.106:
	mul_s	$13, $13, $21
.trax_main.106.d:
	.loc	3 51 20
	j	.trax_main.115
	add_s	$15, $f15, $13
.trax_main.107:
	.loc	3 60 51
	c_olt_s	$13, $zero
	bc1f	.trax_main.114
	add_s	$f0, $27, $1
.trax_main.108:
	add_s	$4, $f0, $4
	add_s	$4, $4, $13
	.loc	3 54 71
	neg_s	$15, $4
	.loc	3 44 21
	and_m	$f0, $15, $6
	.loc	3 45 13
	c_olt_s	$f0, $fp
	bc1f	.trax_main.110.d
	.loc	3 47 13
	c_olt_s	$f0, $23
.trax_main.109:
	.loc	3 46 20
	j	.trax_main.113
	add_s	$15, $15, $25
.trax_main.110:
	.loc	3 47 13
	c_olt_s	$f0, $23
.trax_main.110.d:
	bc1f	.trax_main.112.d
	mul_s	$f7, $f0, $21
.trax_main.111:
	mul_s	$f0, $15, $22
	.loc	3 49 27
	and_m	$f1, $f0, $6
	mul_s	$f1, $f1, $21
	.loc	3 49 32
	add_s	$f0, $f0, $f1
	.loc	3 49 50
	j	.trax_main.113
	mul_s	$15, $f0, $19
.trax_main.112:
	mul_s	$f7, $f0, $21
.trax_main.112.d:
	.loc	3 51 20
	add_s	$15, $15, $f7
.trax_main.113:
	.loc	3 60 74
	j	.trax_main.115
	.loc	3 54 71
	neg_s	$15, $15
.trax_main.114:
	.loc	4 22 82
	add_s	$15, $27, $1
	add_s	$15, $15, $4
	.loc	3 59 19
	add_s	$15, $15, $13
.trax_main.115:
	.loc	3 85 65
	mul_s	$13, $8, $f25
	.loc	3 60 18
	c_olt_s	$zero, $13
	bc1f	.trax_main.121.d
	.loc	3 60 51
	c_olt_s	$13, $zero
.trax_main.116:
	add_s	$24, $24, $26
	add_s	$14, $24, $14
	add_s	$13, $14, $13
	.loc	3 44 21
	and_m	$14, $13, $6
	.loc	3 45 13
	c_olt_s	$14, $fp
	bc1t	.trax_main.129
	add_s	$24, $13, $25
.trax_main.118:
	.loc	3 47 13
	c_olt_s	$14, $23
	bc1f	.trax_main.120.d
	mul_s	$14, $14, $21
.trax_main.119:
	mul_s	$13, $13, $22
	.loc	3 49 27
	and_m	$14, $13, $6
	mul_s	$14, $14, $21
	.loc	3 49 32
	add_s	$13, $13, $14
	.loc	3 49 50
	j	.trax_main.129
	mul_s	$24, $13, $19
.trax_main.120:
	mul_s	$14, $14, $21
.trax_main.120.d:
	.loc	3 51 20
	j	.trax_main.129
	add_s	$24, $13, $14
.trax_main.121:
	.loc	3 60 51
	c_olt_s	$13, $zero
.trax_main.121.d:
	bc1f	.trax_main.128
	add_s	$f7, $24, $26
.trax_main.122:
	add_s	$f7, $f7, $14
	add_s	$f7, $f7, $13
	.loc	3 54 71
	neg_s	$f0, $f7
	.loc	3 44 21
	and_m	$f9, $f0, $6
	.loc	3 45 13
	c_olt_s	$f9, $fp
	bc1t	.trax_main.127
	add_s	$13, $f0, $25
.trax_main.124:
	.loc	3 47 13
	c_olt_s	$f9, $23
	bc1f	.trax_main.126.d
	mul_s	$f18, $f9, $21
.trax_main.125:
	mul_s	$f9, $f0, $22
	.loc	3 49 27
	and_m	$f11, $f9, $6
	mul_s	$f11, $f11, $21
	.loc	3 49 32
	add_s	$f10, $f9, $f11
	.loc	3 49 50
	j	.trax_main.127
	mul_s	$13, $f10, $19
.trax_main.126:
	mul_s	$f18, $f9, $21
.trax_main.126.d:
	.loc	3 51 20
	add_s	$13, $f0, $f18
.trax_main.127:
	.loc	3 60 74
	j	.trax_main.129
	.loc	3 54 71
	neg_s	$24, $13
.trax_main.128:
	.loc	4 22 93
	add_s	$24, $24, $26
	add_s	$14, $24, $14
	.loc	3 59 19
	add_s	$24, $14, $13
.trax_main.129:
	.loc	3 85 93
	mul_s	$8, $8, $f23
	.loc	3 60 18
	c_olt_s	$zero, $8
	bc1f	.trax_main.135
	add_s	$13, $5, $7
.trax_main.130:
	add_s	$13, $13, $f2
	add_s	$8, $13, $8
	.loc	3 44 21
	and_m	$13, $8, $6
	.loc	3 45 13
	c_olt_s	$13, $fp
	bc1f	.trax_main.132
	add_s	$f27, $8, $25
.trax_main.131:
	.loc	3 46 20
	j	.trax_main.143
	lw	$f15, 52($sp)
.trax_main.132:
	.loc	3 47 13
	c_olt_s	$13, $23
	bc1f	.trax_main.134.d
	mul_s	$26, $13, $21
.trax_main.133:
	mul_s	$8, $8, $22
	.loc	3 49 27
	and_m	$13, $8, $6
	mul_s	$13, $13, $21
	.loc	3 49 32
	add_s	$8, $8, $13
	mul_s	$f27, $8, $19
	.loc	3 49 50
	j	.trax_main.143
	lw	$f15, 52($sp)
.trax_main.134:
	mul_s	$26, $13, $21
.trax_main.134.d:
	.loc	3 51 20
	add_s	$f27, $8, $26
	j	.trax_main.143
	lw	$f15, 52($sp)
.trax_main.135:
	.loc	3 60 51
	c_olt_s	$8, $zero
	bc1f	.trax_main.142
	add_s	$f17, $5, $7
.trax_main.136:
	add_s	$f17, $f17, $f2
	add_s	$f17, $f17, $8
	.loc	3 54 71
	neg_s	$f9, $f17
	.loc	3 44 21
	and_m	$f18, $f9, $6
	.loc	3 45 13
	c_olt_s	$f18, $fp
	bc1t	.trax_main.141
	add_s	$f17, $f9, $25
.trax_main.138:
	.loc	3 47 13
	c_olt_s	$f18, $23
	bc1f	.trax_main.140.d
	mul_s	$8, $f18, $21
.trax_main.139:
	mul_s	$f18, $f9, $22
	.loc	3 49 27
	and_m	$8, $f18, $6
	mul_s	$8, $8, $21
	.loc	3 49 32
	add_s	$8, $f18, $8
	.loc	3 49 50
	j	.trax_main.141
	mul_s	$f17, $8, $19
.trax_main.140:
	mul_s	$8, $f18, $21
.trax_main.140.d:
	.loc	3 51 20
	add_s	$f17, $f9, $8
.trax_main.141:
	.loc	3 54 71
	neg_s	$f27, $f17
	.loc	3 60 74
	j	.trax_main.143
	lw	$f15, 52($sp)
.trax_main.142:
	.loc	4 22 104
	add_s	$13, $5, $7
	add_s	$13, $13, $f2
	.loc	3 59 19
	add_s	$f27, $13, $8
	lw	$f15, 52($sp)
.trax_main.143:
	.loc	4 23 82
	sub_s	$7, $f15, $15
	lw	$f16, 48($sp)
	.loc	4 23 93
	sub_s	$f1, $f16, $24
	.loc	4 27 73
	mul_s	$f5, $7, $7
	.loc	4 27 85
	mul_s	$f9, $f1, $f1
	lw	$f7, 44($sp)
	.loc	4 23 104
	sub_s	$5, $f7, $f27
	.loc	4 27 85
	add_s	$f5, $f5, $f9
	.loc	4 27 97
	mul_s	$f9, $5, $5
	add_s	$f6, $f5, $f9
	FPINVSQRT	$f2, $f6
	.loc	7 58 18
	FPSQRT	$f29, $f6
	.loc	4 25 78
	mul_s	$13, $7, $f2
	.loc	4 25 87
	mul_s	$14, $f1, $f2
	.loc	4 27 73
	mul_s	$f9, $f26, $13
	.loc	4 27 85
	mul_s	$f10, $f25, $14
	.loc	4 25 96
	mul_s	$26, $5, $f2
	.loc	4 27 85
	add_s	$f6, $f9, $f10
	.loc	4 27 97
	mul_s	$f9, $f23, $26
	add_s	$f23, $f6, $f9
	.loc	8 75 16
	c_ole_s	$f23, $zero
	bc1f	.trax_main.145.d
	.loc	6 94 22
	and_m	$f10, $13, $6
.trax_main.144:
	lw	$f0, 28($sp)
	lw	$f1, 32($sp)
	.loc	8 75 16
	j	.trax_main.197
	move	$f23, $2
.trax_main.145:
	.loc	6 94 22
	and_m	$f10, $13, $6
.trax_main.145.d:
	.loc	6 94 43
	and_m	$f9, $14, $6
	.loc	6 95 18
	c_ole_s	$f9, $f10
	bc1f	.trax_main.150
	.loc	6 94 64
	and_m	$f14, $26, $6
.trax_main.147:
	.loc	6 95 30
	c_ole_s	$f14, $f10
	bc1t	.trax_main.151
	move	$f25, $2
.trax_main.150:
	and_m	$f17, $26, $6
	c_ole_s	$f17, $f9
	lw	$20, 40($sp)
	move	$f25, $20
	movt	$f25, $25, $fcc0
.trax_main.151:
	xori	$f17, $f25, 1
	addiu	$f26, $f25, 1
	xori	$f18, $f25, 2
	move	$4, $26
	movz	$4, $14, $f17
	movz	$f26, $2, $f18
	movz	$4, $13, $f25
	addiu	$f17, $f26, 1
	xori	$8, $f26, 2
	movz	$f17, $2, $8
	c_olt_s	$4, $zero
	move	$8, $f17
	movt	$8, $f26, $fcc0
	movt	$f26, $f17, $fcc0
	xori	$27, $f26, 1
	xori	$f13, $8, 1
	move	$f18, $26
	movz	$f18, $14, $27
	movz	$26, $14, $f13
	movz	$f18, $13, $f26
	movz	$26, $13, $8
	.loc	7 48 16
	div_s	$5, $f18, $4
	div_s	$f2, $26, $4
	FPINV	$13, $4
	xori	$14, $f26, 1
	xori	$26, $f25, 1
	xori	$27, $8, 1
	move	$f3, $f27
	movz	$f3, $24, $14
	move	$14, $f27
	movz	$14, $24, $26
	movz	$f27, $24, $27
	movz	$f3, $15, $f26
	movz	$14, $15, $f25
	.loc	8 45 25
	blez	$f19, .trax_main.153
	movz	$f27, $15, $8
.trax_main.152:
	lw	$15, 36($sp)
	j	.trax_main.154
	move	$f31, $2
.trax_main.153:
	lw	$f0, 28($sp)
	lw	$f1, 32($sp)
	j	.trax_main.196
	move	$f13, $2
.trax_main.154:
	.loc	6 184 34
	addu	$26, $15, $8
	.loc	6 184 50
	addu	$27, $15, $f25
	.loc	6 184 18
	addu	$f18, $15, $f26
	.loc	6 187 43
	LOAD	$4, $26, 6
	.loc	6 185 43
	LOAD	$f14, $26, 0
	.loc	6 186 63
	LOAD	$f10, $27, 3
	.loc	6 185 63
	LOAD	$24, $27, 0
	.loc	6 187 63
	LOAD	$f13, $27, 6
	.loc	6 186 43
	LOAD	$f6, $26, 3
	.loc	6 186 23
	LOAD	$f5, $f18, 3
	.loc	6 185 23
	LOAD	$1, $f18, 0
	.loc	6 187 23
	LOAD	$26, $f18, 6
	.loc	6 191 54
	sub_s	$f18, $4, $f14
	.loc	6 191 102
	sub_s	$f1, $f10, $24
	.loc	6 191 65
	sub_s	$f11, $f13, $24
	.loc	6 191 91
	sub_s	$27, $f6, $f14
	.loc	6 191 80
	sub_s	$7, $f5, $1
	.loc	6 191 43
	sub_s	$f9, $26, $1
	.loc	4 31 21
	mul_s	$f0, $f18, $f1
	.loc	4 31 33
	mul_s	$f17, $f11, $27
	.loc	4 31 44
	mul_s	$f11, $f11, $7
	.loc	4 31 56
	mul_s	$f1, $f9, $f1
	.loc	4 31 33
	sub_s	$f0, $f0, $f17
	.loc	4 31 56
	sub_s	$f1, $f11, $f1
	.loc	4 31 67
	mul_s	$27, $f9, $27
	.loc	4 31 79
	mul_s	$f9, $f18, $7
	.loc	4 27 73
	mul_s	$7, $f0, $f0
	.loc	4 27 85
	mul_s	$f0, $f1, $f1
	.loc	4 31 79
	sub_s	$27, $27, $f9
	.loc	4 27 85
	add_s	$7, $7, $f0
	.loc	4 27 97
	mul_s	$27, $27, $27
	add_s	$27, $7, $27
	.loc	6 192 29
	c_eq_s	$27, $zero
	bc1f	.trax_main.156.d
	.loc	6 197 58
	sub_s	$7, $f13, $14
.trax_main.155:
	lw	$f0, 28($sp)
	.loc	6 192 29
	j	.trax_main.193
	lw	$f1, 32($sp)
.trax_main.156:
	.loc	6 197 58
	sub_s	$7, $f13, $14
.trax_main.156.d:
	.loc	6 196 58
	sub_s	$f10, $f10, $14
	.loc	6 197 22
	sub_s	$26, $26, $f3
	.loc	6 200 29
	mul_s	$27, $5, $7
	.loc	6 196 40
	sub_s	$f1, $f6, $f27
	.loc	6 199 51
	mul_s	$f6, $f2, $f10
	.loc	6 197 40
	sub_s	$4, $4, $f27
	.loc	6 200 51
	mul_s	$f0, $f2, $7
	.loc	6 196 22
	sub_s	$f5, $f5, $f3
	.loc	6 199 29
	mul_s	$f9, $5, $f10
	.loc	6 200 29
	sub_s	$27, $26, $27
	.loc	6 199 51
	sub_s	$f28, $f1, $f6
	.loc	6 200 51
	sub_s	$18, $4, $f0
	.loc	6 199 29
	sub_s	$f13, $f5, $f9
	.loc	6 143 19
	mul_s	$26, $27, $f28
	.loc	6 143 27
	mul_s	$f18, $18, $f13
	sub_s	$f30, $26, $f18
	.loc	6 144 23
	c_eq_s	$f30, $zero
	bc1f	.trax_main.159
	mul_s	$4, $f24, $27
.trax_main.158:
	mul_s	$f1, $f24, $f28
	mul_s	$f5, $f24, $18
	mul_s	$f6, $f24, $f13
	.loc	6 134 27
	sub_s	$f0, $4, $27
	.loc	6 134 47
	sub_s	$f9, $f1, $f28
	.loc	6 134 27
	sub_s	$f11, $f5, $18
	.loc	6 134 47
	sub_s	$f21, $f6, $f13
	.loc	6 134 27
	sub_s	$4, $4, $f0
	.loc	6 134 47
	sub_s	$f17, $f1, $f9
	.loc	6 134 27
	sub_s	$f5, $f5, $f11
	.loc	6 134 47
	sub_s	$f11, $f6, $f21
	.loc	6 135 20
	sub_s	$f1, $27, $4
	.loc	6 136 34
	mul_s	$f0, $4, $f17
	.loc	6 135 20
	sub_s	$f6, $18, $f5
	.loc	6 136 34
	mul_s	$f30, $f5, $f11
	.loc	6 135 33
	sub_s	$f9, $f28, $f17
	.loc	6 136 34
	sub_s	$f0, $26, $f0
	.loc	6 136 45
	mul_s	$f17, $f1, $f17
	.loc	6 135 33
	sub_s	$26, $f13, $f11
	.loc	6 136 34
	sub_s	$f18, $f18, $f30
	.loc	6 136 45
	mul_s	$f30, $f6, $f11
	sub_s	$f0, $f0, $f17
	.loc	6 136 56
	mul_s	$f11, $4, $f9
	.loc	6 136 45
	sub_s	$4, $f18, $f30
	.loc	6 136 56
	mul_s	$f5, $f5, $26
	.loc	6 136 17
	mul_s	$f1, $f1, $f9
	.loc	6 136 56
	sub_s	$f0, $f0, $f11
	.loc	6 136 17
	mul_s	$26, $f6, $26
	.loc	6 136 56
	sub_s	$4, $4, $f5
	sub_s	$f0, $f1, $f0
	sub_s	$26, $26, $4
	.loc	6 145 60
	sub_s	$f30, $f0, $26
.trax_main.159:
	.loc	6 195 58
	sub_s	$26, $24, $14
	.loc	6 195 22
	sub_s	$24, $1, $f3
	.loc	6 198 29
	mul_s	$1, $5, $26
	.loc	6 195 40
	sub_s	$4, $f14, $f27
	.loc	6 198 51
	mul_s	$f0, $f2, $26
	.loc	6 198 29
	sub_s	$24, $24, $1
	.loc	6 198 51
	sub_s	$1, $4, $f0
	.loc	6 143 19
	mul_s	$4, $24, $18
	.loc	6 143 27
	mul_s	$f18, $1, $27
	sub_s	$f14, $4, $f18
	.loc	6 144 23
	c_eq_s	$f14, $zero
	bc1f	.trax_main.162
	mul_s	$f1, $f24, $24
.trax_main.161:
	mul_s	$f6, $f24, $18
	mul_s	$f9, $f24, $1
	mul_s	$f11, $f24, $27
	.loc	6 134 27
	sub_s	$f0, $f1, $24
	sub_s	$f14, $f6, $18
	sub_s	$f21, $f9, $1
	sub_s	$20, $f11, $27
	sub_s	$f5, $f1, $f0
	sub_s	$f17, $f6, $f14
	sub_s	$f6, $f9, $f21
	sub_s	$f14, $f11, $20
	.loc	6 135 20
	sub_s	$f1, $24, $f5
	.loc	6 136 34
	mul_s	$f0, $f5, $f17
	.loc	6 135 20
	sub_s	$f9, $1, $f6
	.loc	6 136 34
	mul_s	$f21, $f6, $f14
	sub_s	$f11, $18, $f17
	sub_s	$f0, $4, $f0
	.loc	6 136 45
	mul_s	$f17, $f1, $f17
	sub_s	$4, $27, $f14
	.loc	6 136 34
	sub_s	$f18, $f18, $f21
	.loc	6 136 45
	mul_s	$17, $f9, $f14
	sub_s	$f0, $f0, $f17
	.loc	6 136 56
	mul_s	$f14, $f5, $f11
	.loc	6 136 45
	sub_s	$f5, $f18, $17
	.loc	6 136 56
	mul_s	$f6, $f6, $4
	.loc	6 136 17
	mul_s	$f1, $f1, $f11
	.loc	6 136 56
	sub_s	$f0, $f0, $f14
	.loc	6 136 17
	mul_s	$4, $f9, $4
	.loc	6 136 56
	sub_s	$f5, $f5, $f6
	sub_s	$f0, $f1, $f0
	sub_s	$4, $4, $f5
	.loc	6 145 60
	sub_s	$f14, $f0, $4
.trax_main.162:
	.loc	6 143 19
	mul_s	$f5, $f13, $1
	.loc	6 143 27
	mul_s	$f18, $f28, $24
	sub_s	$4, $f5, $f18
	.loc	6 144 23
	c_eq_s	$4, $zero
	bc1f	.trax_main.165.d
	.loc	6 204 14
	c_olt_s	$f30, $zero
.trax_main.164:
	mul_s	$4, $f24, $f13
	mul_s	$f1, $f24, $1
	mul_s	$f6, $f24, $f28
	mul_s	$f9, $f24, $24
	sub_s	$f0, $4, $f13
	sub_s	$f11, $f1, $1
	sub_s	$f17, $f6, $f28
	sub_s	$17, $f9, $24
	sub_s	$4, $4, $f0
	sub_s	$f21, $f1, $f11
	sub_s	$f6, $f6, $f17
	sub_s	$f17, $f9, $17
	sub_s	$f1, $f13, $4
	.loc	6 136 34
	mul_s	$f0, $4, $f21
	sub_s	$f9, $f28, $f6
	mul_s	$17, $f6, $f17
	sub_s	$f11, $1, $f21
	sub_s	$f0, $f5, $f0
	.loc	6 136 45
	mul_s	$20, $f1, $f21
	sub_s	$f5, $24, $f17
	.loc	6 136 34
	sub_s	$f18, $f18, $17
	.loc	6 136 45
	mul_s	$17, $f9, $f17
	sub_s	$f0, $f0, $20
	.loc	6 136 56
	mul_s	$f17, $4, $f11
	.loc	6 136 45
	sub_s	$4, $f18, $17
	.loc	6 136 56
	mul_s	$f6, $f6, $f5
	.loc	6 136 17
	mul_s	$f1, $f1, $f11
	.loc	6 136 56
	sub_s	$f0, $f0, $f17
	.loc	6 136 17
	mul_s	$f5, $f9, $f5
	.loc	6 136 56
	sub_s	$4, $4, $f6
	sub_s	$f0, $f1, $f0
	sub_s	$4, $f5, $4
	.loc	6 145 60
	sub_s	$4, $f0, $4
.trax_main.165:
	.loc	6 204 14
	c_olt_s	$f30, $zero
.trax_main.165.d:
	bc1t	.trax_main.172
	.loc	6 204 26
	c_olt_s	$f14, $zero
.trax_main.167:
	bc1t	.trax_main.172
	.loc	6 204 38
	c_olt_s	$4, $zero
.trax_main.169:
	bc1f	.trax_main.179.d
	.loc	6 206 21
	add_s	$f0, $f30, $f14
.trax_main.172:
	.loc	6 204 52
	c_olt_s	$zero, $f30
	bc1f	.trax_main.174.d
	.loc	6 204 64
	c_olt_s	$zero, $f14
.trax_main.173:
	lw	$f0, 28($sp)
	.loc	6 204 52
	j	.trax_main.193
	lw	$f1, 32($sp)
.trax_main.174:
	.loc	6 204 64
	c_olt_s	$zero, $f14
.trax_main.174.d:
	bc1f	.trax_main.176.d
	.loc	6 204 76
	c_olt_s	$zero, $4
.trax_main.175:
	lw	$f0, 28($sp)
	.loc	6 204 64
	j	.trax_main.193
	lw	$f1, 32($sp)
.trax_main.176:
	.loc	6 204 76
	c_olt_s	$zero, $4
.trax_main.176.d:
	bc1f	.trax_main.179.d
	.loc	6 206 21
	add_s	$f0, $f30, $f14
.trax_main.177:
	lw	$f0, 28($sp)
	.loc	6 204 76
	j	.trax_main.193
	lw	$f1, 32($sp)
.trax_main.179:
	.loc	6 206 21
	add_s	$f0, $f30, $f14
.trax_main.179.d:
	.loc	6 206 25
	add_s	$f5, $f0, $4
	.loc	6 207 17
	and_m	$f0, $f5, $6
	.loc	6 207 24
	c_olt_s	$zero, $f0
	bc1t	.trax_main.181.d
	.loc	6 211 22
	c_olt_s	$f5, $zero
.trax_main.180:
	lw	$f0, 28($sp)
	.loc	6 207 24
	j	.trax_main.193
	lw	$f1, 32($sp)
.trax_main.181:
	.loc	6 211 22
	c_olt_s	$f5, $zero
.trax_main.181.d:
	bc1f	.trax_main.183
	mul_s	$f0, $13, $26
.trax_main.182:
	mul_s	$f1, $13, $f10
	mul_s	$f0, $f30, $f0
	mul_s	$f1, $f14, $f1
	mul_s	$f6, $13, $7
	add_s	$f0, $f0, $f1
	mul_s	$f1, $4, $f6
	add_s	$f0, $f0, $f1
	.loc	6 211 30
	j	.trax_main.184
	neg_s	$f1, $f0
.trax_main.183:
	.loc	6 209 24
	mul_s	$f1, $13, $26
	.loc	6 209 41
	mul_s	$f6, $13, $f10
	.loc	6 210 26
	mul_s	$f0, $f30, $f1
	.loc	6 210 35
	mul_s	$f6, $f14, $f6
	.loc	6 209 58
	mul_s	$f1, $13, $7
	.loc	6 210 35
	add_s	$f0, $f0, $f6
	.loc	6 210 44
	mul_s	$f6, $4, $f1
	add_s	$f1, $f0, $f6
.trax_main.184:
	.loc	6 212 30
	neg_s	$f0, $f5
	c_olt_s	$f5, $zero
	movf	$f0, $f5, $fcc0
	mul_s	$f6, $zero, $f0
	.loc	6 213 23
	c_olt_s	$f6, $f1
	bc1t	.trax_main.186.d
	.loc	6 213 42
	mul_s	$f0, $f29, $f0
.trax_main.185:
	lw	$f0, 28($sp)
	.loc	6 213 23
	j	.trax_main.193
	lw	$f1, 32($sp)
.trax_main.186:
	.loc	6 213 42
	mul_s	$f0, $f29, $f0
.trax_main.186.d:
	c_ole_s	$f1, $f0
	bc1t	.trax_main.188.d
	mul_s	$f6, $13, $26
.trax_main.187:
	lw	$f0, 28($sp)
	j	.trax_main.193
	lw	$f1, 32($sp)
.trax_main.188:
	mul_s	$f6, $13, $26
.trax_main.188.d:
	mul_s	$f10, $13, $f10
	mul_s	$26, $13, $7
	.loc	6 219 38
	and_m	$7, $f6, $6
	.loc	6 219 49
	and_m	$f1, $f10, $6
	.loc	6 221 38
	and_m	$f0, $1, $6
	.loc	6 221 49
	and_m	$f9, $f28, $6
	.loc	6 219 49
	FPMAX	$1, $7, $f1
	.loc	6 219 61
	and_m	$f1, $26, $6
	.loc	6 221 49
	FPMAX	$7, $f0, $f9
	.loc	6 221 61
	and_m	$f0, $18, $6
	.loc	6 219 61
	FPMAX	$1, $1, $f1
	.loc	6 220 38
	and_m	$24, $24, $6
	.loc	6 220 49
	and_m	$f1, $f13, $6
	.loc	6 221 61
	FPMAX	$7, $7, $f0
	.loc	6 220 49
	FPMAX	$24, $24, $f1
	.loc	6 220 61
	and_m	$27, $27, $6
	.loc	6 224 49
	add_s	$f9, $7, $1
	.loc	6 220 61
	FPMAX	$27, $24, $27
	lw	$f1, 32($sp)
	mul_s	$f0, $f1, $27
	mul_s	$f9, $16, $f9
	.loc	6 223 49
	add_s	$f11, $27, $1
	FPINV	$24, $f5
	.loc	6 225 56
	mul_s	$f0, $f0, $7
	.loc	6 225 75
	mul_s	$27, $f9, $27
	mul_s	$f5, $16, $f11
	add_s	$27, $f0, $27
	.loc	6 225 94
	mul_s	$7, $f5, $7
	.loc	6 226 37
	and_m	$f17, $f30, $6
	.loc	6 226 47
	and_m	$f18, $f14, $6
	FPMAX	$f17, $f17, $f18
	.loc	6 226 58
	and_m	$f18, $4, $6
	.loc	6 225 94
	add_s	$7, $27, $7
	.loc	6 226 58
	FPMAX	$27, $f17, $f18
	mul_s	$f11, $f4, $27
	mul_s	$f0, $f12, $7
	.loc	6 227 55
	mul_s	$7, $f11, $1
	.loc	6 227 74
	mul_s	$f0, $f0, $1
	mul_s	$f5, $f4, $1
	mul_s	$1, $f30, $f6
	mul_s	$f6, $f14, $f10
	add_s	$7, $7, $f0
	.loc	6 227 93
	mul_s	$f0, $f5, $27
	add_s	$27, $1, $f6
	mul_s	$26, $4, $26
	add_s	$1, $7, $f0
	add_s	$26, $27, $26
	lw	$f0, 28($sp)
	mul_s	$27, $f0, $1
	.loc	6 227 108
	and_m	$1, $24, $6
	.loc	6 216 26
	mul_s	$24, $26, $24
	.loc	6 227 108
	mul_s	$26, $27, $1
	.loc	6 228 19
	c_olt_s	$26, $24
	bc1f	.trax_main.193
	.loc	5 10 25
	c_olt_s	$24, $3
.trax_main.190:
	bc1t	.trax_main.196
	move	$f13, $25
.trax_main.193:
	addiu	$f31, $f31, 1
	.loc	8 45 25
	beq	$f31, $f19, .trax_main.195
	addiu	$15, $15, 11
.trax_main.194:
	sw	$f0, 28($sp)
	j	.trax_main.154
	sw	$f1, 32($sp)
.trax_main.195:
	move	$f13, $2
.trax_main.196:
	movn	$f23, $2, $f13
.trax_main.197:
	.loc	6 70 54
	LOAD	$13, $f22, 10
	lw	$24, 16($sp)
	mul_s	$8, $24, $f23
	lw	$4, 24($sp)
	mul	$13, $13, $4
	lw	$26, 20($sp)
	.loc	3 28 90
	addu	$15, $26, $13
	.loc	4 53 63
	LOAD	$13, $15, 4
	.loc	4 53 79
	LOAD	$14, $15, 5
	.loc	4 53 95
	LOAD	$15, $15, 6
	lw	$1, 12($sp)
	add_s	$8, $1, $8
	.loc	4 25 78
	mul_s	$27, $13, $8
	.loc	4 25 87
	mul_s	$13, $14, $8
	.loc	4 25 96
	mul_s	$8, $15, $8
.trax_main.198:
	FPMIN	$14, $27, $f8
	lw	$f18, 8($sp)
	mul	$9, $9, $f18
	FPMAX	$14, $14, $zero
	lw	$f9, 4($sp)
	.loc	4 58 22
	addu	$9, $f9, $9
	FPMIN	$13, $13, $f8
	.loc	4 59 20
	STORE	$9, $14, 0
	FPMAX	$13, $13, $zero
	FPMIN	$8, $8, $f8
	.loc	4 60 20
	STORE	$9, $13, 1
	FPMAX	$8, $8, $zero
	.loc	4 61 20
	STORE	$9, $8, 2
	.loc	1 14 69
	ATOMIC_INC	$9, $zero
	lw	$f17, 0($sp)
	.loc	1 14 47
	slt	$8, $9, $f17
	beqz	$8, .trax_main.201
	nop
.trax_main.199:
	lw	$f21, 124($sp)
	sw	$f17, 0($sp)
	sw	$f9, 4($sp)
	sw	$f18, 8($sp)
	sw	$1, 12($sp)
	sw	$24, 16($sp)
	sw	$26, 20($sp)
	sw	$4, 24($sp)
	sw	$f0, 28($sp)
	sw	$f1, 32($sp)
	sw	$f7, 44($sp)
	sw	$f16, 48($sp)
	sw	$f15, 52($sp)
	j	.trax_main.3
	sw	$f20, 56($sp)
.trax_main.201:
	jr	$ra
	addiu	$sp, $sp, 896
.TRaX_INIT:
