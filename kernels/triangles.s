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
	.file	1 "runtime/trax.h"
	.file	2 "runtime/ray.h"
	.file	3 "runtime/vec3.h"
	.file	4 "kernels/triangles.c"
	.file	5 "runtime/triangle.h"
	.file	6 "runtime/shade.h"
	.file	7 "runtime/fmath.h"
	.file	8 "runtime/scene.h"
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -880
	.loc	1 91 50
	LOAD	$9, $zero, 10
	.loc	2 10 25
	LOADIMM	$8, 1
	LOADIMM	$f2, 1065353216
	LOADIMM	$f10, 3
	sw	$f10, 8($sp)
	.loc	3 53 63
	LOAD	$26, $9, 0
	sw	$26, 44($sp)
	.loc	3 53 79
	LOAD	$12, $9, 1
	.loc	3 53 95
	LOAD	$15, $9, 2
	.loc	3 53 63
	LOAD	$10, $9, 12
	sw	$10, 92($sp)
	.loc	3 53 79
	LOAD	$f14, $9, 13
	sw	$f14, 72($sp)
	.loc	3 53 95
	LOAD	$f6, $9, 14
	sw	$f6, 60($sp)
	.loc	3 53 63
	LOAD	$24, $9, 15
	sw	$24, 96($sp)
	.loc	3 53 79
	LOAD	$f15, $9, 16
	sw	$f15, 76($sp)
	.loc	3 53 95
	LOAD	$f9, $9, 17
	sw	$f9, 64($sp)
	.loc	3 53 63
	LOAD	$10, $9, 18
	sw	$10, 80($sp)
	.loc	3 53 79
	LOAD	$11, $9, 19
	sw	$11, 68($sp)
	.loc	3 53 95
	LOAD	$f6, $9, 20
	sw	$f6, 56($sp)
	.loc	4 14 30
	ATOMIC_INC	$6, $zero
	LOAD	$23, $zero, 1
	LOAD	$9, $zero, 4
	LOAD	$10, $zero, 2
	sw	$10, 100($sp)
	LOAD	$1, $zero, 5
	sw	$1, 84($sp)
	LOAD	$25, $zero, 29
	LOAD	$20, $zero, 28
	sw	$20, 40($sp)
	LOAD	$f13, $zero, 11
	sw	$f13, 48($sp)
	LOAD	$27, $zero, 12
	LOAD	$2, $zero, 9
	sw	$2, 20($sp)
	LOAD	$4, $zero, 7
	sw	$4, 4($sp)
	.loc	4 14 47
	mul	$11, $23, $9
	sw	$11, 0($sp)
	sw	$23, 104($sp)
	LOADIMM	$7, 1045220557
	sw	$7, 12($sp)
	LOADIMM	$4, 1061997773
	sw	$4, 16($sp)
	LOADIMM	$f0, 25
	sw	$f0, 24($sp)
	LOADIMM	$f1, 0
	sw	$f1, 28($sp)
	.loc	2 10 25
	LOADIMM	$f4, 2139095040
	.loc	5 227 108
	LOADIMM	$f7, 2147483647
	LOADIMM	$f13, 1077936128
	sw	$f13, 32($sp)
	LOADIMM	$f16, 876609538
	LOADIMM	$f11, 1073741824
	LOADIMM	$f12, 882900995
	LOADIMM	$9, 872415233
	sw	$9, 36($sp)
	LOADIMM	$f17, 1166018560
	.loc	5 97 20
	LOADIMM	$f18, 2
	LOADIMM	$16, 528482304
	LOADIMM	$17, 864026625
	LOADIMM	$18, 1602224128
	.loc	4 14 47
	slt	$f6, $6, $11
	.loc	6 47 13
	LOADIMM	$19, 226492416
	.loc	2 27 14
	negu	$f14, $8
	sw	$f14, 52($sp)
	.loc	6 45 13
	LOADIMM	$21, 16777216
	LOADIMM	$22, 887095302
	LOADIMM	$f3, 1056964608
	.loc	4 14 47
	beqz	$f6, .trax_main.282
	sw	$f3, 88($sp)
.trax_main.1:
	lw	$23, 104($sp)
.trax_main.3:
	.loc	4 15 23
	div	$zero, $6, $23
	sw	$23, 104($sp)
	mfhi	$f13
	.loc	2 53 24
	cvt_s_w	$f13, $f13
	.loc	4 15 39
	mflo	$f6
	lw	$f3, 88($sp)
	add_s	$f14, $f13, $f3
	.loc	2 54 24
	cvt_s_w	$f6, $f6
	mul_s	$f14, $f14, $f11
	add_s	$f8, $f6, $f3
	lw	$9, 100($sp)
	.loc	2 53 43
	mul_s	$f15, $f14, $9
	mul_s	$f8, $f8, $f11
	sub_s	$3, $f15, $f2
	lw	$1, 84($sp)
	.loc	2 54 43
	mul_s	$f8, $f8, $1
	lw	$24, 96($sp)
	.loc	3 25 78
	mul_s	$f19, $24, $3
	sub_s	$4, $f8, $f2
	lw	$f15, 76($sp)
	.loc	3 25 87
	mul_s	$f6, $f15, $3
	lw	$10, 92($sp)
	.loc	3 22 82
	add_s	$f9, $10, $f19
	lw	$10, 80($sp)
	.loc	3 25 78
	mul_s	$f13, $10, $4
	lw	$f14, 72($sp)
	.loc	3 22 93
	add_s	$f5, $f14, $f6
	lw	$11, 68($sp)
	.loc	3 25 87
	mul_s	$f8, $11, $4
	lw	$f14, 64($sp)
	.loc	3 25 96
	mul_s	$f3, $f14, $3
	.loc	3 22 82
	add_s	$2, $f9, $f13
	.loc	3 22 93
	add_s	$3, $f5, $f8
	lw	$f6, 60($sp)
	.loc	3 22 104
	add_s	$f0, $f6, $f3
	lw	$f6, 56($sp)
	.loc	3 25 96
	mul_s	$f3, $f6, $4
	.loc	3 27 73
	mul_s	$f10, $2, $2
	.loc	3 27 85
	mul_s	$f13, $3, $3
	.loc	3 22 104
	add_s	$f22, $f0, $f3
	.loc	3 27 85
	add_s	$f3, $f10, $f13
	.loc	3 27 97
	mul_s	$f5, $f22, $f22
	add_s	$f5, $f3, $f5
	FPINVSQRT	$f25, $f5
	.loc	3 25 78
	mul_s	$fp, $2, $f25
	.loc	3 25 87
	mul_s	$f20, $3, $f25
	.loc	5 94 22
	and_m	$f23, $fp, $f7
	.loc	5 94 43
	and_m	$f21, $f20, $f7
	.loc	5 95 18
	c_ole_s	$f21, $f23
	bc1f	.trax_main.8
	.loc	3 25 96
	mul_s	$f9, $f22, $f25
.trax_main.5:
	.loc	5 94 64
	and_m	$f9, $f9, $f7
	.loc	5 95 30
	c_ole_s	$f9, $f23
	bc1t	.trax_main.9
	lw	$13, 28($sp)
.trax_main.8:
	mul_s	$f13, $f22, $f25
	and_m	$f13, $f13, $f7
	c_ole_s	$f13, $f21
	move	$13, $f18
	movt	$13, $8, $fcc0
.trax_main.9:
	.loc	5 96 20
	beq	$13, $f18, .trax_main.12
	lw	$24, 28($sp)
.trax_main.11:
	addiu	$24, $13, 1
.trax_main.12:
	.loc	5 97 20
	beq	$24, $f18, .trax_main.15
	lw	$14, 28($sp)
.trax_main.14:
	addiu	$14, $24, 1
.trax_main.15:
	.loc	5 89 64
	beqz	$13, .trax_main.20
	move	$9, $fp
.trax_main.17:
	.loc	5 89 80
	beq	$13, $8, .trax_main.20
	move	$9, $f20
.trax_main.19:
	mul_s	$9, $f22, $f25
.trax_main.20:
	c_olt_s	$9, $zero
	move	$26, $24
	movt	$26, $14, $fcc0
	.loc	5 89 64
	beqz	$26, .trax_main.25
	move	$10, $fp
.trax_main.22:
	.loc	5 89 80
	beq	$26, $8, .trax_main.25
	move	$10, $f20
.trax_main.24:
	mul_s	$10, $f22, $f25
.trax_main.25:
	c_olt_s	$9, $zero
	movt	$14, $24, $fcc0
	.loc	5 89 64
	beqz	$14, .trax_main.30
	move	$1, $fp
.trax_main.27:
	.loc	5 89 80
	beq	$14, $8, .trax_main.30
	move	$1, $f20
.trax_main.29:
	mul_s	$1, $f22, $f25
.trax_main.30:
	.loc	5 89 64
	beqz	$26, .trax_main.33
	lw	$20, 44($sp)
.trax_main.32:
	xori	$11, $26, 1
	move	$20, $15
	movz	$20, $12, $11
.trax_main.33:
	beqz	$14, .trax_main.36
	lw	$f26, 44($sp)
.trax_main.35:
	xori	$11, $14, 1
	move	$f26, $15
	movz	$f26, $12, $11
.trax_main.36:
	beqz	$13, .trax_main.39
	lw	$f27, 44($sp)
.trax_main.38:
	xori	$11, $13, 1
	move	$f27, $15
	movz	$f27, $12, $11
.trax_main.39:
	.loc	7 48 16
	div_s	$f28, $10, $9
	div_s	$f29, $1, $9
	.loc	5 262 25
	blez	$25, .trax_main.41
	FPINV	$f30, $9
.trax_main.40:
	lw	$9, 40($sp)
	lw	$f19, 28($sp)
	lw	$f24, 52($sp)
	j	.trax_main.42
	move	$f31, $f4
.trax_main.41:
	lw	$f3, 48($sp)
	lw	$f24, 52($sp)
	j	.trax_main.84
	move	$f31, $f4
.trax_main.42:
	.loc	5 184 50
	addu	$1, $9, $13
	.loc	5 186 63
	LOAD	$11, $1, 3
	.loc	5 187 63
	LOAD	$24, $1, 6
	.loc	5 184 18
	addu	$2, $9, $26
	.loc	5 184 34
	addu	$7, $9, $14
	.loc	5 186 23
	LOAD	$3, $2, 3
	.loc	5 186 43
	LOAD	$f0, $7, 3
	.loc	5 187 23
	LOAD	$4, $2, 6
	.loc	5 187 43
	LOAD	$f5, $7, 6
	.loc	5 197 58
	sub_s	$10, $24, $f27
	.loc	5 196 58
	sub_s	$24, $11, $f27
	.loc	5 197 22
	sub_s	$4, $4, $20
	.loc	5 200 29
	mul_s	$5, $f28, $10
	.loc	5 196 40
	sub_s	$f1, $f0, $f26
	.loc	5 199 51
	mul_s	$f6, $f29, $24
	.loc	5 197 40
	sub_s	$f5, $f5, $f26
	.loc	5 200 51
	mul_s	$f8, $f29, $10
	.loc	5 196 22
	sub_s	$3, $3, $20
	.loc	5 199 29
	mul_s	$f3, $f28, $24
	.loc	5 200 29
	sub_s	$f0, $4, $5
	.loc	5 199 51
	sub_s	$4, $f1, $f6
	.loc	5 200 51
	sub_s	$f5, $f5, $f8
	.loc	5 199 29
	sub_s	$5, $3, $f3
	.loc	5 185 23
	LOAD	$f1, $2, 0
	.loc	5 185 63
	LOAD	$2, $1, 0
	.loc	5 143 19
	mul_s	$f9, $f0, $4
	.loc	5 143 27
	mul_s	$f6, $f5, $5
	sub_s	$1, $f9, $f6
	.loc	5 144 23
	c_eq_s	$1, $zero
	bc1f	.trax_main.45
	.loc	5 185 43
	LOAD	$7, $7, 0
.trax_main.44:
	mul_s	$f8, $f17, $f0
	mul_s	$f14, $f17, $4
	mul_s	$1, $f17, $f5
	mul_s	$3, $f17, $5
	.loc	5 134 27
	sub_s	$f10, $f8, $f0
	.loc	5 134 47
	sub_s	$f13, $f14, $4
	.loc	5 134 27
	sub_s	$f3, $1, $f5
	.loc	5 134 47
	sub_s	$f15, $3, $5
	.loc	5 134 27
	sub_s	$f10, $f8, $f10
	.loc	5 134 47
	sub_s	$23, $f14, $f13
	.loc	5 134 27
	sub_s	$1, $1, $f3
	.loc	5 134 47
	sub_s	$11, $3, $f15
	.loc	5 135 20
	sub_s	$f14, $f0, $f10
	.loc	5 136 34
	mul_s	$f13, $f10, $23
	.loc	5 135 20
	sub_s	$f15, $f5, $1
	.loc	5 136 34
	mul_s	$f3, $1, $11
	.loc	5 135 33
	sub_s	$3, $4, $23
	.loc	5 136 34
	sub_s	$f8, $f9, $f13
	.loc	5 136 45
	mul_s	$f13, $f14, $23
	.loc	5 135 33
	sub_s	$f9, $5, $11
	.loc	5 136 34
	sub_s	$f3, $f6, $f3
	.loc	5 136 45
	mul_s	$f6, $f15, $11
	sub_s	$11, $f8, $f13
	.loc	5 136 56
	mul_s	$f13, $f10, $3
	.loc	5 136 45
	sub_s	$f3, $f3, $f6
	.loc	5 136 56
	mul_s	$f6, $1, $f9
	.loc	5 136 17
	mul_s	$f14, $f14, $3
	.loc	5 136 56
	sub_s	$11, $11, $f13
	.loc	5 136 17
	mul_s	$f8, $f15, $f9
	.loc	5 136 56
	sub_s	$f3, $f3, $f6
	sub_s	$f6, $f14, $11
	sub_s	$f3, $f8, $f3
	.loc	5 145 60
	sub_s	$1, $f6, $f3
.trax_main.45:
	.loc	5 195 58
	sub_s	$2, $2, $f27
	.loc	5 195 22
	sub_s	$f1, $f1, $20
	.loc	5 198 29
	mul_s	$f3, $f28, $2
	.loc	5 195 40
	sub_s	$3, $7, $f26
	.loc	5 198 51
	mul_s	$7, $f29, $2
	.loc	5 198 29
	sub_s	$f1, $f1, $f3
	.loc	5 198 51
	sub_s	$f6, $3, $7
	.loc	5 143 19
	mul_s	$f10, $f1, $f5
	.loc	5 143 27
	mul_s	$f9, $f6, $f0
	sub_s	$7, $f10, $f9
	.loc	5 144 23
	c_eq_s	$7, $zero
	bc1f	.trax_main.48
	mul_s	$f8, $f17, $f1
.trax_main.47:
	mul_s	$f14, $f17, $f5
	mul_s	$3, $f17, $f6
	mul_s	$f15, $f17, $f0
	.loc	5 134 27
	sub_s	$f13, $f8, $f1
	sub_s	$11, $f14, $f5
	sub_s	$f3, $3, $f6
	sub_s	$23, $f15, $f0
	sub_s	$7, $f8, $f13
	sub_s	$f8, $f14, $11
	sub_s	$f14, $3, $f3
	sub_s	$23, $f15, $23
	.loc	5 135 20
	sub_s	$f15, $f1, $7
	.loc	5 136 34
	mul_s	$f13, $7, $f8
	.loc	5 135 20
	sub_s	$3, $f6, $f14
	.loc	5 136 34
	mul_s	$f3, $f14, $23
	sub_s	$11, $f5, $f8
	sub_s	$f10, $f10, $f13
	.loc	5 136 45
	mul_s	$f13, $f15, $f8
	sub_s	$f0, $f0, $23
	.loc	5 136 34
	sub_s	$f3, $f9, $f3
	.loc	5 136 45
	mul_s	$f5, $3, $23
	sub_s	$f10, $f10, $f13
	.loc	5 136 56
	mul_s	$f13, $7, $11
	.loc	5 136 45
	sub_s	$7, $f3, $f5
	.loc	5 136 56
	mul_s	$f3, $f14, $f0
	.loc	5 136 17
	mul_s	$f14, $f15, $11
	.loc	5 136 56
	sub_s	$f15, $f10, $f13
	.loc	5 136 17
	mul_s	$f0, $3, $f0
	.loc	5 136 56
	sub_s	$7, $7, $f3
	sub_s	$f3, $f14, $f15
	sub_s	$7, $f0, $7
	.loc	5 145 60
	sub_s	$7, $f3, $7
.trax_main.48:
	.loc	5 143 19
	mul_s	$f9, $5, $f6
	.loc	5 143 27
	mul_s	$f5, $4, $f1
	sub_s	$f0, $f9, $f5
	.loc	5 144 23
	c_eq_s	$f0, $zero
	bc1f	.trax_main.51.d
	.loc	5 204 14
	c_olt_s	$1, $zero
.trax_main.50:
	mul_s	$f8, $f17, $5
	mul_s	$f10, $f17, $f6
	mul_s	$3, $f17, $4
	mul_s	$11, $f17, $f1
	sub_s	$f13, $f8, $5
	sub_s	$f14, $f10, $f6
	sub_s	$f3, $3, $4
	sub_s	$f15, $11, $f1
	sub_s	$f0, $f8, $f13
	sub_s	$f8, $f10, $f14
	sub_s	$f10, $3, $f3
	sub_s	$11, $11, $f15
	sub_s	$f14, $5, $f0
	.loc	5 136 34
	mul_s	$f13, $f0, $f8
	sub_s	$3, $4, $f10
	mul_s	$5, $f10, $11
	sub_s	$f15, $f6, $f8
	sub_s	$f9, $f9, $f13
	.loc	5 136 45
	mul_s	$f13, $f14, $f8
	sub_s	$4, $f1, $11
	.loc	5 136 34
	sub_s	$5, $f5, $5
	.loc	5 136 45
	mul_s	$f1, $3, $11
	sub_s	$11, $f9, $f13
	.loc	5 136 56
	mul_s	$f13, $f0, $f15
	.loc	5 136 45
	sub_s	$5, $5, $f1
	.loc	5 136 56
	mul_s	$f0, $f10, $4
	.loc	5 136 17
	mul_s	$f14, $f14, $f15
	.loc	5 136 56
	sub_s	$f15, $11, $f13
	.loc	5 136 17
	mul_s	$4, $3, $4
	.loc	5 136 56
	sub_s	$f0, $5, $f0
	sub_s	$5, $f14, $f15
	sub_s	$f0, $4, $f0
	.loc	5 145 60
	sub_s	$f0, $5, $f0
.trax_main.51:
	.loc	5 204 14
	c_olt_s	$1, $zero
.trax_main.51.d:
	bc1t	.trax_main.58.d
	.loc	5 204 52
	c_olt_s	$zero, $1
.trax_main.53:
	.loc	5 204 26
	c_olt_s	$7, $zero
	bc1t	.trax_main.58.d
	.loc	5 204 52
	c_olt_s	$zero, $1
.trax_main.55:
	.loc	5 204 38
	c_olt_s	$f0, $zero
	bc1f	.trax_main.65.d
	.loc	5 206 21
	add_s	$f13, $1, $7
.trax_main.58:
	.loc	5 204 52
	c_olt_s	$zero, $1
.trax_main.58.d:
	bc1f	.trax_main.60.d
	.loc	5 204 64
	c_olt_s	$zero, $7
.trax_main.59:
	move	$10, $f4
	lw	$11, 28($sp)
	lw	$24, 28($sp)
	.loc	5 204 52
	j	.trax_main.78
	lw	$1, 28($sp)
.trax_main.60:
	.loc	5 204 64
	c_olt_s	$zero, $7
.trax_main.60.d:
	bc1f	.trax_main.62.d
	.loc	5 204 76
	c_olt_s	$zero, $f0
.trax_main.61:
	move	$10, $f4
	lw	$11, 28($sp)
	lw	$24, 28($sp)
	.loc	5 204 64
	j	.trax_main.78
	lw	$1, 28($sp)
.trax_main.62:
	.loc	5 204 76
	c_olt_s	$zero, $f0
.trax_main.62.d:
	bc1f	.trax_main.65.d
	.loc	5 206 21
	add_s	$f13, $1, $7
.trax_main.63:
	move	$10, $f4
	lw	$11, 28($sp)
	lw	$24, 28($sp)
	.loc	5 204 76
	j	.trax_main.78
	lw	$1, 28($sp)
.trax_main.65:
	.loc	5 206 21
	add_s	$f13, $1, $7
.trax_main.65.d:
	.loc	5 206 25
	add_s	$4, $f13, $f0
	.loc	5 207 17
	and_m	$f13, $4, $f7
	.loc	5 207 24
	c_olt_s	$zero, $f13
	bc1t	.trax_main.67.d
	mul_s	$f15, $f30, $2
.trax_main.66:
	move	$10, $f4
	lw	$11, 28($sp)
	lw	$24, 28($sp)
	j	.trax_main.78
	lw	$1, 28($sp)
.trax_main.67:
	mul_s	$f15, $f30, $2
.trax_main.67.d:
	mul_s	$11, $f30, $24
	mul_s	$f14, $1, $f15
	mul_s	$11, $7, $11
	mul_s	$f15, $f30, $10
	add_s	$f14, $f14, $11
	mul_s	$11, $f0, $f15
	.loc	5 211 22
	c_olt_s	$4, $zero
	bc1f	.trax_main.70
	add_s	$f14, $f14, $11
.trax_main.68:
	.loc	5 211 30
	neg_s	$f14, $f14
.trax_main.70:
	.loc	5 212 22
	c_olt_s	$4, $zero
	bc1f	.trax_main.73
	move	$11, $4
.trax_main.72:
	.loc	5 212 30
	neg_s	$11, $4
.trax_main.73:
	mul_s	$3, $zero, $11
	.loc	5 213 23
	c_olt_s	$3, $f14
	bc1t	.trax_main.75.d
	.loc	5 213 42
	mul_s	$11, $f31, $11
.trax_main.74:
	move	$10, $f4
	lw	$11, 28($sp)
	lw	$24, 28($sp)
	.loc	5 213 23
	j	.trax_main.78
	lw	$1, 28($sp)
.trax_main.75:
	.loc	5 213 42
	mul_s	$11, $f31, $11
.trax_main.75.d:
	c_ole_s	$f14, $11
	bc1t	.trax_main.77.d
	FPINV	$f14, $4
.trax_main.76:
	move	$10, $f4
	lw	$11, 28($sp)
	lw	$24, 28($sp)
	j	.trax_main.78
	lw	$1, 28($sp)
.trax_main.77:
	FPINV	$f14, $4
.trax_main.77.d:
	mul_s	$11, $f30, $2
	mul_s	$24, $f30, $24
	mul_s	$11, $1, $11
	mul_s	$24, $7, $24
	mul_s	$10, $f30, $10
	add_s	$11, $11, $24
	mul_s	$10, $f0, $10
	add_s	$10, $11, $10
	.loc	5 216 26
	mul_s	$10, $10, $f14
	.loc	5 232 16
	mul_s	$11, $1, $f14
	.loc	5 233 16
	mul_s	$24, $7, $f14
	.loc	5 234 16
	mul_s	$1, $f0, $f14
.trax_main.78:
	.loc	5 265 17
	c_olt_s	$10, $f31
	bc1f	.trax_main.81
	nop
.trax_main.80:
	move	$f24, $9
	move	$f31, $10
.trax_main.81:
	addiu	$f19, $f19, 1
	.loc	5 262 25
	bne	$f19, $25, .trax_main.42
	addiu	$9, $9, 11
.trax_main.83:
	lw	$f3, 48($sp)
.trax_main.84:
	.loc	3 53 63
	LOAD	$11, $f3, 0
	.loc	3 53 79
	LOAD	$10, $f3, 1
	.loc	4 19 22
	bgez	$f24, .trax_main.86
	.loc	3 53 95
	LOAD	$9, $f3, 2
.trax_main.85:
	lw	$2, 20($sp)
	lw	$3, 36($sp)
	lw	$4, 16($sp)
	lw	$7, 12($sp)
	lw	$f0, 24($sp)
	lw	$f1, 28($sp)
	.loc	4 19 22
	j	.trax_main.279
	lw	$f5, 32($sp)
.trax_main.86:
	.loc	3 53 63
	LOAD	$14, $f24, 0
	.loc	3 53 79
	LOAD	$f31, $f24, 1
	.loc	3 53 95
	LOAD	$f27, $f24, 2
	.loc	3 53 63
	LOAD	$13, $f24, 3
	.loc	3 53 79
	LOAD	$20, $f24, 4
	.loc	3 53 95
	LOAD	$f29, $f24, 5
	.loc	3 53 63
	LOAD	$26, $f24, 6
	.loc	3 53 79
	LOAD	$f30, $f24, 7
	.loc	3 53 95
	LOAD	$f26, $f24, 8
	.loc	3 23 93
	sub_s	$9, $20, $f31
	.loc	3 23 104
	sub_s	$10, $f29, $f27
	.loc	3 23 93
	sub_s	$11, $f30, $f31
	.loc	3 23 104
	sub_s	$24, $f26, $f27
	.loc	3 23 82
	sub_s	$1, $26, $14
	sub_s	$2, $13, $14
	.loc	3 31 21
	mul_s	$3, $9, $24
	.loc	3 31 33
	mul_s	$4, $10, $11
	.loc	3 31 44
	mul_s	$5, $10, $1
	.loc	3 31 56
	mul_s	$24, $2, $24
	.loc	3 31 33
	sub_s	$10, $3, $4
	.loc	3 31 56
	sub_s	$24, $5, $24
	.loc	3 31 67
	mul_s	$11, $2, $11
	.loc	3 31 79
	mul_s	$1, $9, $1
	.loc	3 27 73
	mul_s	$9, $10, $10
	.loc	3 27 85
	mul_s	$2, $24, $24
	.loc	3 31 79
	sub_s	$11, $11, $1
	.loc	3 27 85
	add_s	$1, $9, $2
	.loc	3 27 97
	mul_s	$2, $11, $11
	mul_s	$9, $f22, $f25
	add_s	$1, $1, $2
	FPINVSQRT	$1, $1
	.loc	3 25 78
	mul_s	$f22, $10, $1
	.loc	3 25 87
	mul_s	$f25, $24, $1
	.loc	3 27 73
	mul_s	$10, $f22, $fp
	.loc	3 27 85
	mul_s	$24, $f25, $f20
	.loc	3 25 96
	mul_s	$f28, $11, $1
	.loc	3 27 85
	add_s	$10, $10, $24
	.loc	3 27 97
	mul_s	$11, $f28, $9
	add_s	$10, $10, $11
	.loc	6 35 98
	c_olt_s	$zero, $10
	bc1f	.trax_main.89.d
	.loc	5 95 18
	c_ole_s	$f21, $f23
.trax_main.88:
	.loc	3 26 62
	neg_s	$f22, $f22
	.loc	3 26 68
	neg_s	$f25, $f25
	.loc	3 26 74
	neg_s	$f28, $f28
.trax_main.89:
	.loc	5 95 18
	c_ole_s	$f21, $f23
.trax_main.89.d:
	bc1f	.trax_main.94
	and_m	$10, $9, $f7
.trax_main.91:
	.loc	5 95 30
	c_ole_s	$10, $f23
	bc1t	.trax_main.95
	lw	$1, 28($sp)
.trax_main.94:
	and_m	$10, $9, $f7
	c_ole_s	$10, $f21
	move	$1, $f18
	movt	$1, $8, $fcc0
.trax_main.95:
	.loc	5 96 20
	beq	$1, $f18, .trax_main.98
	lw	$7, 28($sp)
.trax_main.97:
	addiu	$7, $1, 1
.trax_main.98:
	.loc	5 97 20
	beq	$7, $f18, .trax_main.101
	lw	$10, 28($sp)
.trax_main.100:
	addiu	$10, $7, 1
.trax_main.101:
	.loc	5 89 64
	beqz	$1, .trax_main.104
	move	$f21, $fp
.trax_main.103:
	xori	$24, $1, 1
	move	$f21, $9
	movz	$f21, $f20, $24
.trax_main.104:
	c_olt_s	$f21, $zero
	move	$2, $7
	movt	$2, $10, $fcc0
	beqz	$2, .trax_main.107
	move	$f19, $fp
.trax_main.106:
	xori	$3, $2, 1
	move	$f19, $9
	movz	$f19, $f20, $3
.trax_main.107:
	c_olt_s	$f21, $zero
	movt	$10, $7, $fcc0
	bnez	$10, .trax_main.109.d
	xori	$7, $10, 1
.trax_main.108:
	j	.trax_main.110
	move	$9, $fp
.trax_main.109:
	xori	$7, $10, 1
.trax_main.109.d:
	movz	$9, $f20, $7
.trax_main.110:
	beqz	$2, .trax_main.113
	lw	$4, 44($sp)
.trax_main.112:
	xori	$7, $2, 1
	move	$4, $15
	movz	$4, $12, $7
.trax_main.113:
	beqz	$10, .trax_main.116
	lw	$5, 44($sp)
.trax_main.115:
	xori	$f5, $10, 1
	move	$5, $15
	movz	$5, $12, $f5
.trax_main.116:
	beqz	$1, .trax_main.119
	lw	$24, 44($sp)
.trax_main.118:
	xori	$f5, $1, 1
	move	$24, $15
	movz	$24, $12, $f5
.trax_main.119:
	.loc	7 48 16
	div_s	$fp, $f19, $f21
	div_s	$f5, $9, $f21
	.loc	5 184 50
	addu	$f19, $f24, $1
	.loc	5 186 63
	LOAD	$7, $f19, 3
	.loc	5 187 63
	LOAD	$f1, $f19, 6
	.loc	5 184 18
	addu	$f6, $f24, $2
	.loc	5 184 34
	addu	$f9, $f24, $10
	.loc	5 186 23
	LOAD	$2, $f6, 3
	.loc	5 186 43
	LOAD	$f10, $f9, 3
	.loc	5 187 23
	LOAD	$f8, $f6, 6
	.loc	5 187 43
	LOAD	$f0, $f9, 6
	.loc	5 197 58
	sub_s	$9, $f1, $24
	.loc	5 196 58
	sub_s	$10, $7, $24
	.loc	5 197 22
	sub_s	$f8, $f8, $4
	.loc	5 196 40
	sub_s	$f10, $f10, $5
	.loc	5 197 40
	sub_s	$f14, $f0, $5
	.loc	5 200 29
	mul_s	$f15, $fp, $9
	.loc	5 199 51
	mul_s	$11, $f5, $10
	.loc	5 200 51
	mul_s	$3, $f5, $9
	.loc	5 196 22
	sub_s	$2, $2, $4
	.loc	5 199 29
	mul_s	$f13, $fp, $10
	.loc	5 200 29
	sub_s	$7, $f8, $f15
	.loc	5 199 51
	sub_s	$1, $f10, $11
	.loc	5 200 51
	sub_s	$f0, $f14, $3
	.loc	5 199 29
	sub_s	$2, $2, $f13
	.loc	5 185 43
	LOAD	$f1, $f9, 0
	.loc	5 185 63
	LOAD	$f20, $f19, 0
	.loc	5 143 19
	mul_s	$f10, $7, $1
	.loc	5 143 27
	mul_s	$f9, $f0, $2
	sub_s	$f19, $f10, $f9
	.loc	5 144 23
	c_eq_s	$f19, $zero
	bc1f	.trax_main.122
	.loc	5 185 23
	LOAD	$f6, $f6, 0
.trax_main.121:
	mul_s	$f15, $f17, $7
	mul_s	$f19, $f17, $1
	mul_s	$11, $f17, $f0
	mul_s	$3, $f17, $2
	.loc	5 134 27
	sub_s	$f8, $f15, $7
	.loc	5 134 47
	sub_s	$f13, $f19, $1
	.loc	5 134 27
	sub_s	$23, $11, $f0
	.loc	5 134 47
	sub_s	$f23, $3, $2
	.loc	5 134 27
	sub_s	$f14, $f15, $f8
	.loc	5 134 47
	sub_s	$f8, $f19, $f13
	.loc	5 134 27
	sub_s	$f19, $11, $23
	.loc	5 134 47
	sub_s	$23, $3, $f23
	.loc	5 135 20
	sub_s	$3, $7, $f14
	.loc	5 136 34
	mul_s	$f23, $f14, $f8
	.loc	5 135 20
	sub_s	$f15, $f0, $f19
	.loc	5 136 34
	mul_s	$f13, $f19, $23
	.loc	5 135 33
	sub_s	$11, $1, $f8
	.loc	5 136 34
	sub_s	$f23, $f10, $f23
	.loc	5 136 45
	mul_s	$f8, $3, $f8
	.loc	5 135 33
	sub_s	$f10, $2, $23
	.loc	5 136 34
	sub_s	$f13, $f9, $f13
	.loc	5 136 45
	mul_s	$23, $f15, $23
	sub_s	$f8, $f23, $f8
	.loc	5 136 56
	mul_s	$f9, $f14, $11
	.loc	5 136 45
	sub_s	$f13, $f13, $23
	.loc	5 136 56
	mul_s	$f14, $f19, $f10
	.loc	5 136 17
	mul_s	$11, $3, $11
	.loc	5 136 56
	sub_s	$3, $f8, $f9
	.loc	5 136 17
	mul_s	$f15, $f15, $f10
	.loc	5 136 56
	sub_s	$f19, $f13, $f14
	sub_s	$f13, $11, $3
	sub_s	$f15, $f15, $f19
	.loc	5 145 60
	sub_s	$f19, $f13, $f15
.trax_main.122:
	.loc	5 195 58
	sub_s	$24, $f20, $24
	.loc	5 195 22
	sub_s	$f13, $f6, $4
	.loc	5 198 29
	mul_s	$f14, $fp, $24
	.loc	5 195 40
	sub_s	$f10, $f1, $5
	.loc	5 198 51
	mul_s	$f15, $f5, $24
	.loc	5 198 29
	sub_s	$4, $f13, $f14
	.loc	5 198 51
	sub_s	$f1, $f10, $f15
	.loc	5 143 19
	mul_s	$f6, $4, $f0
	.loc	5 143 27
	mul_s	$f5, $f1, $7
	sub_s	$5, $f6, $f5
	.loc	5 144 23
	c_eq_s	$5, $zero
	bc1f	.trax_main.125
	mul_s	$11, $f17, $4
.trax_main.124:
	mul_s	$f15, $f17, $f0
	mul_s	$f8, $f17, $f1
	mul_s	$f10, $f17, $7
	.loc	5 134 27
	sub_s	$3, $11, $4
	sub_s	$5, $f15, $f0
	sub_s	$f9, $f8, $f1
	sub_s	$f13, $f10, $7
	sub_s	$f14, $11, $3
	sub_s	$5, $f15, $5
	sub_s	$f9, $f8, $f9
	sub_s	$f15, $f10, $f13
	.loc	5 135 20
	sub_s	$3, $4, $f14
	.loc	5 136 34
	mul_s	$f8, $f14, $5
	.loc	5 135 20
	sub_s	$f10, $f1, $f9
	.loc	5 136 34
	mul_s	$f13, $f9, $f15
	sub_s	$11, $f0, $5
	sub_s	$f0, $f6, $f8
	.loc	5 136 45
	mul_s	$5, $3, $5
	sub_s	$f8, $7, $f15
	.loc	5 136 34
	sub_s	$f13, $f5, $f13
	.loc	5 136 45
	mul_s	$f15, $f10, $f15
	sub_s	$5, $f0, $5
	.loc	5 136 56
	mul_s	$7, $f14, $11
	.loc	5 136 45
	sub_s	$f13, $f13, $f15
	.loc	5 136 56
	mul_s	$f14, $f9, $f8
	.loc	5 136 17
	mul_s	$11, $3, $11
	.loc	5 136 56
	sub_s	$3, $5, $7
	.loc	5 136 17
	mul_s	$f15, $f10, $f8
	.loc	5 136 56
	sub_s	$f14, $f13, $f14
	sub_s	$f13, $11, $3
	sub_s	$f14, $f15, $f14
	.loc	5 145 60
	sub_s	$5, $f13, $f14
.trax_main.125:
	.loc	5 143 19
	mul_s	$f6, $2, $f1
	.loc	5 143 27
	mul_s	$f0, $1, $4
	sub_s	$7, $f6, $f0
	.loc	5 144 23
	c_eq_s	$7, $zero
	bc1f	.trax_main.128.d
	.loc	5 204 14
	c_olt_s	$f19, $zero
.trax_main.127:
	mul_s	$11, $f17, $2
	mul_s	$f15, $f17, $f1
	mul_s	$f5, $f17, $1
	mul_s	$f8, $f17, $4
	sub_s	$3, $11, $2
	sub_s	$7, $f15, $f1
	sub_s	$f9, $f5, $1
	sub_s	$f10, $f8, $4
	sub_s	$f14, $11, $3
	sub_s	$3, $f15, $7
	sub_s	$7, $f5, $f9
	sub_s	$f9, $f8, $f10
	sub_s	$2, $2, $f14
	.loc	5 136 34
	mul_s	$f8, $f14, $3
	sub_s	$f5, $1, $7
	mul_s	$f10, $7, $f9
	sub_s	$11, $f1, $3
	sub_s	$1, $f6, $f8
	.loc	5 136 45
	mul_s	$3, $2, $3
	sub_s	$f8, $4, $f9
	.loc	5 136 34
	sub_s	$f10, $f0, $f10
	.loc	5 136 45
	mul_s	$f13, $f5, $f9
	sub_s	$1, $1, $3
	.loc	5 136 56
	mul_s	$3, $f14, $11
	.loc	5 136 45
	sub_s	$f9, $f10, $f13
	.loc	5 136 56
	mul_s	$f13, $7, $f8
	.loc	5 136 17
	mul_s	$11, $2, $11
	.loc	5 136 56
	sub_s	$1, $1, $3
	.loc	5 136 17
	mul_s	$f14, $f5, $f8
	.loc	5 136 56
	sub_s	$f13, $f9, $f13
	sub_s	$f15, $11, $1
	sub_s	$f13, $f14, $f13
	.loc	5 145 60
	sub_s	$7, $f15, $f13
.trax_main.128:
	.loc	5 204 14
	c_olt_s	$f19, $zero
.trax_main.128.d:
	bc1t	.trax_main.135.d
	.loc	5 204 52
	c_olt_s	$zero, $f19
.trax_main.130:
	.loc	5 204 26
	c_olt_s	$5, $zero
	bc1t	.trax_main.135.d
	.loc	5 204 52
	c_olt_s	$zero, $f19
.trax_main.132:
	.loc	5 204 38
	c_olt_s	$7, $zero
	bc1f	.trax_main.142.d
	.loc	5 206 21
	add_s	$11, $f19, $5
.trax_main.135:
	.loc	5 204 52
	c_olt_s	$zero, $f19
.trax_main.135.d:
	bc1f	.trax_main.137
	move	$f5, $f4
.trax_main.136:
	lw	$f9, 28($sp)
	lw	$f10, 28($sp)
	j	.trax_main.155
	lw	$f14, 28($sp)
.trax_main.137:
	.loc	5 204 64
	c_olt_s	$zero, $5
	bc1f	.trax_main.139
	move	$f5, $f4
.trax_main.138:
	lw	$f9, 28($sp)
	lw	$f10, 28($sp)
	j	.trax_main.155
	lw	$f14, 28($sp)
.trax_main.139:
	.loc	5 204 76
	c_olt_s	$zero, $7
	bc1f	.trax_main.142
	move	$f5, $f4
.trax_main.140:
	lw	$f9, 28($sp)
	lw	$f10, 28($sp)
	j	.trax_main.155
	lw	$f14, 28($sp)
.trax_main.142:
	.loc	5 206 21
	add_s	$11, $f19, $5
.trax_main.142.d:
	.loc	5 206 25
	add_s	$f5, $11, $7
	.loc	5 207 17
	and_m	$11, $f5, $f7
	.loc	5 207 24
	c_olt_s	$zero, $11
	bc1t	.trax_main.144.d
	FPINV	$11, $f21
.trax_main.143:
	move	$f5, $f4
	lw	$f9, 28($sp)
	lw	$f10, 28($sp)
	j	.trax_main.155
	lw	$f14, 28($sp)
.trax_main.144:
	FPINV	$11, $f21
.trax_main.144.d:
	mul_s	$1, $11, $24
	mul_s	$2, $11, $10
	mul_s	$1, $f19, $1
	mul_s	$2, $5, $2
	mul_s	$11, $11, $9
	add_s	$1, $1, $2
	mul_s	$11, $7, $11
	.loc	5 211 22
	c_olt_s	$f5, $zero
	bc1f	.trax_main.147
	add_s	$1, $1, $11
.trax_main.145:
	.loc	5 211 30
	neg_s	$1, $1
.trax_main.147:
	.loc	5 212 22
	c_olt_s	$f5, $zero
	bc1f	.trax_main.150
	move	$11, $f5
.trax_main.149:
	.loc	5 212 30
	neg_s	$11, $f5
.trax_main.150:
	mul_s	$2, $zero, $11
	.loc	5 213 23
	c_olt_s	$2, $1
	bc1t	.trax_main.152.d
	mul_s	$11, $f4, $11
.trax_main.151:
	move	$f5, $f4
	lw	$f9, 28($sp)
	lw	$f10, 28($sp)
	j	.trax_main.155
	lw	$f14, 28($sp)
.trax_main.152:
	mul_s	$11, $f4, $11
.trax_main.152.d:
	.loc	5 213 42
	c_ole_s	$1, $11
	bc1t	.trax_main.154.d
	FPINV	$11, $f21
.trax_main.153:
	move	$f5, $f4
	lw	$f9, 28($sp)
	lw	$f10, 28($sp)
	j	.trax_main.155
	lw	$f14, 28($sp)
.trax_main.154:
	FPINV	$11, $f21
.trax_main.154.d:
	FPINV	$1, $f5
	mul_s	$24, $11, $24
	mul_s	$2, $11, $10
	mul_s	$10, $f19, $24
	mul_s	$24, $5, $2
	mul_s	$11, $11, $9
	add_s	$9, $10, $24
	mul_s	$10, $7, $11
	.loc	5 232 16
	mul_s	$f10, $f19, $1
	add_s	$9, $9, $10
	.loc	5 233 16
	mul_s	$f14, $5, $1
	.loc	5 216 26
	mul_s	$f5, $9, $1
	.loc	5 234 16
	mul_s	$f9, $7, $1
.trax_main.155:
	.loc	3 25 78
	mul_s	$f1, $14, $f10
	mul_s	$f5, $13, $f14
	.loc	3 25 87
	mul_s	$9, $f31, $f10
	mul_s	$24, $20, $f14
	.loc	6 81 37
	and_m	$11, $f1, $f7
	.loc	6 81 51
	and_m	$13, $f5, $f7
	.loc	3 25 78
	mul_s	$f6, $26, $f9
	.loc	6 82 37
	and_m	$14, $9, $f7
	.loc	6 82 51
	and_m	$1, $24, $f7
	.loc	3 25 87
	mul_s	$26, $f30, $f9
	.loc	3 25 96
	mul_s	$f19, $f27, $f10
	mul_s	$10, $f29, $f14
	.loc	6 81 51
	add_s	$11, $11, $13
	.loc	6 82 51
	add_s	$14, $14, $1
	.loc	6 81 65
	and_m	$1, $f6, $f7
	.loc	6 82 65
	and_m	$2, $26, $f7
	.loc	6 83 37
	and_m	$3, $f19, $f7
	.loc	6 83 51
	and_m	$4, $10, $f7
	.loc	3 25 96
	mul_s	$13, $f26, $f9
	.loc	6 81 65
	add_s	$1, $11, $1
	.loc	6 82 65
	add_s	$11, $14, $2
	.loc	6 83 51
	add_s	$14, $3, $4
	.loc	6 83 65
	and_m	$2, $13, $f7
	mul_s	$1, $22, $1
	mul_s	$11, $22, $11
	add_s	$14, $14, $2
	.loc	6 84 21
	and_m	$2, $f22, $f7
	.loc	6 84 39
	and_m	$3, $f25, $f7
	.loc	6 84 28
	mul_s	$1, $2, $1
	.loc	6 84 46
	mul_s	$11, $3, $11
	mul_s	$14, $22, $14
	.loc	6 84 57
	and_m	$2, $f28, $f7
	.loc	6 84 46
	add_s	$11, $1, $11
	.loc	6 84 64
	mul_s	$14, $2, $14
	add_s	$1, $f1, $f5
	add_s	$14, $11, $14
	add_s	$1, $1, $f6
	.loc	6 85 37
	mul_s	$11, $14, $f22
	.loc	6 60 18
	c_olt_s	$zero, $11
	bc1f	.trax_main.161
	add_s	$fp, $1, $11
.trax_main.156:
	.loc	6 44 21
	and_m	$11, $fp, $f7
	.loc	6 45 13
	c_olt_s	$11, $21
	bc1f	.trax_main.158.d
	.loc	6 47 13
	c_olt_s	$11, $19
.trax_main.157:
	.loc	6 46 20
	j	.trax_main.169
	add_s	$fp, $fp, $8
.trax_main.158:
	.loc	6 47 13
	c_olt_s	$11, $19
.trax_main.158.d:
	bc1f	.trax_main.160.d
	mul_s	$11, $11, $17
.trax_main.159:
	mul_s	$11, $fp, $18
	.loc	6 49 27
	and_m	$1, $11, $f7
	mul_s	$1, $1, $17
	.loc	6 49 32
	add_s	$11, $11, $1
	.loc	6 49 50
	j	.trax_main.169
	mul_s	$fp, $11, $16
.trax_main.160:
	mul_s	$11, $11, $17
.trax_main.160.d:
	.loc	6 51 20
	j	.trax_main.169
	add_s	$fp, $fp, $11
.trax_main.161:
	.loc	6 60 51
	c_olt_s	$11, $zero
	bc1f	.trax_main.169
	.loc	6 54 71
	neg_s	$11, $fp
.trax_main.162:
	.loc	6 44 21
	and_m	$1, $11, $f7
	.loc	6 45 13
	c_olt_s	$1, $21
	bc1t	.trax_main.167
	add_s	$f8, $11, $8
.trax_main.164:
	.loc	6 47 13
	c_olt_s	$1, $19
	bc1f	.trax_main.166.d
	mul_s	$7, $1, $17
.trax_main.165:
	mul_s	$1, $11, $18
	.loc	6 49 27
	and_m	$2, $1, $f7
	mul_s	$2, $2, $17
	.loc	6 49 32
	add_s	$1, $1, $2
	.loc	6 49 50
	j	.trax_main.167
	mul_s	$f8, $1, $16
.trax_main.166:
	mul_s	$7, $1, $17
.trax_main.166.d:
	.loc	6 51 20
	add_s	$f8, $11, $7
.trax_main.167:
	.loc	6 54 71
	neg_s	$fp, $f8
.trax_main.169:
	add_s	$9, $9, $24
	.loc	6 85 65
	mul_s	$11, $14, $f25
	add_s	$24, $9, $26
	.loc	6 60 18
	c_olt_s	$zero, $11
	bc1f	.trax_main.175
	add_s	$9, $24, $11
.trax_main.170:
	.loc	6 44 21
	and_m	$11, $9, $f7
	.loc	6 45 13
	c_olt_s	$11, $21
	bc1f	.trax_main.172.d
	.loc	6 47 13
	c_olt_s	$11, $19
.trax_main.171:
	.loc	6 46 20
	j	.trax_main.183
	add_s	$9, $9, $8
.trax_main.172:
	.loc	6 47 13
	c_olt_s	$11, $19
.trax_main.172.d:
	bc1f	.trax_main.174.d
	mul_s	$11, $11, $17
.trax_main.173:
	mul_s	$9, $9, $18
	.loc	6 49 27
	and_m	$11, $9, $f7
	mul_s	$11, $11, $17
	.loc	6 49 32
	add_s	$9, $9, $11
	.loc	6 49 50
	j	.trax_main.183
	mul_s	$9, $9, $16
.trax_main.174:
	mul_s	$11, $11, $17
.trax_main.174.d:
	.loc	6 51 20
	j	.trax_main.183
	add_s	$9, $9, $11
.trax_main.175:
	.loc	6 60 51
	c_olt_s	$11, $zero
	bc1f	.trax_main.183
	.loc	6 54 71
	neg_s	$26, $9
.trax_main.176:
	.loc	6 44 21
	and_m	$f0, $26, $f7
	.loc	6 45 13
	c_olt_s	$f0, $21
	bc1t	.trax_main.181
	add_s	$11, $26, $8
.trax_main.178:
	.loc	6 47 13
	c_olt_s	$f0, $19
	bc1f	.trax_main.180.d
	mul_s	$f10, $f0, $17
.trax_main.179:
	mul_s	$f0, $26, $18
	.loc	6 49 27
	and_m	$f5, $f0, $f7
	mul_s	$f5, $f5, $17
	.loc	6 49 32
	add_s	$f5, $f0, $f5
	.loc	6 49 50
	j	.trax_main.181
	mul_s	$11, $f5, $16
.trax_main.180:
	mul_s	$f10, $f0, $17
.trax_main.180.d:
	.loc	6 51 20
	add_s	$11, $26, $f10
.trax_main.181:
	.loc	6 54 71
	neg_s	$9, $11
.trax_main.183:
	add_s	$1, $f19, $10
	.loc	6 85 93
	mul_s	$26, $14, $f28
	add_s	$1, $1, $13
	.loc	6 60 18
	c_olt_s	$zero, $26
	bc1f	.trax_main.189
	add_s	$1, $1, $26
.trax_main.184:
	.loc	6 44 21
	and_m	$10, $1, $f7
	.loc	6 45 13
	c_olt_s	$10, $21
	bc1f	.trax_main.186.d
	.loc	6 47 13
	c_olt_s	$10, $19
.trax_main.185:
	.loc	6 46 20
	j	.trax_main.197
	add_s	$1, $1, $8
.trax_main.186:
	.loc	6 47 13
	c_olt_s	$10, $19
.trax_main.186.d:
	bc1f	.trax_main.188.d
	mul_s	$26, $10, $17
.trax_main.187:
	mul_s	$10, $1, $18
	.loc	6 49 27
	and_m	$11, $10, $f7
	mul_s	$11, $11, $17
	.loc	6 49 32
	add_s	$10, $10, $11
	.loc	6 49 50
	j	.trax_main.197
	mul_s	$1, $10, $16
.trax_main.188:
	mul_s	$26, $10, $17
.trax_main.188.d:
	.loc	6 51 20
	j	.trax_main.197
	add_s	$1, $1, $26
.trax_main.189:
	.loc	6 60 51
	c_olt_s	$26, $zero
	bc1f	.trax_main.197
	.loc	6 54 71
	neg_s	$f1, $1
.trax_main.190:
	.loc	6 44 21
	and_m	$f10, $f1, $f7
	.loc	6 45 13
	c_olt_s	$f10, $21
	bc1t	.trax_main.195
	add_s	$10, $f1, $8
.trax_main.192:
	.loc	6 47 13
	c_olt_s	$f10, $19
	bc1f	.trax_main.194.d
	mul_s	$10, $f10, $17
.trax_main.193:
	mul_s	$f10, $f1, $18
	.loc	6 49 27
	and_m	$f13, $f10, $f7
	mul_s	$f13, $f13, $17
	.loc	6 49 32
	add_s	$f13, $f10, $f13
	.loc	6 49 50
	j	.trax_main.195
	mul_s	$10, $f13, $16
.trax_main.194:
	mul_s	$10, $f10, $17
.trax_main.194.d:
	.loc	6 51 20
	add_s	$10, $f1, $10
.trax_main.195:
	.loc	6 54 71
	neg_s	$1, $10
.trax_main.197:
	.loc	3 53 63
	LOAD	$f0, $27, 0
	.loc	3 53 79
	LOAD	$f1, $27, 1
	.loc	3 53 95
	LOAD	$7, $27, 2
	.loc	3 23 82
	sub_s	$3, $f0, $fp
	.loc	3 23 93
	sub_s	$4, $f1, $9
	.loc	3 27 73
	mul_s	$f5, $3, $3
	.loc	3 27 85
	mul_s	$f6, $4, $4
	.loc	3 23 104
	sub_s	$2, $7, $1
	.loc	3 27 85
	add_s	$f5, $f5, $f6
	.loc	3 27 97
	mul_s	$f6, $2, $2
	add_s	$f5, $f5, $f6
	FPINVSQRT	$7, $f5
	.loc	7 58 18
	FPSQRT	$f20, $f5
	.loc	3 25 78
	mul_s	$13, $3, $7
	.loc	3 25 87
	mul_s	$10, $4, $7
	.loc	3 27 73
	mul_s	$f5, $f22, $13
	.loc	3 27 85
	mul_s	$f6, $f25, $10
	.loc	3 25 96
	mul_s	$f0, $2, $7
	.loc	3 27 85
	add_s	$f5, $f5, $f6
	.loc	3 27 97
	mul_s	$f6, $f28, $f0
	add_s	$f21, $f5, $f6
	.loc	8 85 16
	c_ole_s	$f21, $zero
	bc1f	.trax_main.199
	lw	$3, 36($sp)
.trax_main.198:
	lw	$f1, 28($sp)
	lw	$f5, 32($sp)
	j	.trax_main.278
	lw	$f21, 28($sp)
.trax_main.199:
	.loc	5 94 22
	and_m	$f6, $13, $f7
	.loc	5 94 43
	and_m	$f5, $10, $f7
	.loc	5 95 18
	c_ole_s	$f5, $f6
	bc1f	.trax_main.204
	.loc	5 94 64
	and_m	$f13, $f0, $f7
.trax_main.201:
	.loc	5 95 30
	c_ole_s	$f13, $f6
	bc1t	.trax_main.205
	lw	$f22, 28($sp)
.trax_main.204:
	and_m	$f13, $f0, $f7
	c_ole_s	$f13, $f5
	move	$f22, $f18
	movt	$f22, $8, $fcc0
.trax_main.205:
	.loc	5 96 20
	beq	$f22, $f18, .trax_main.208
	lw	$f19, 28($sp)
.trax_main.207:
	addiu	$f19, $f22, 1
.trax_main.208:
	.loc	5 97 20
	beq	$f19, $f18, .trax_main.211
	lw	$f23, 28($sp)
.trax_main.210:
	addiu	$f23, $f19, 1
.trax_main.211:
	.loc	5 89 64
	beqz	$f22, .trax_main.214
	move	$24, $13
.trax_main.213:
	xori	$11, $f22, 1
	move	$24, $f0
	movz	$24, $10, $11
.trax_main.214:
	c_olt_s	$24, $zero
	move	$14, $f19
	movt	$14, $f23, $fcc0
	beqz	$14, .trax_main.217
	move	$2, $13
.trax_main.216:
	xori	$11, $14, 1
	move	$2, $f0
	movz	$2, $10, $11
.trax_main.217:
	c_olt_s	$24, $zero
	movt	$f23, $f19, $fcc0
	bnez	$f23, .trax_main.219.d
	xori	$11, $f23, 1
.trax_main.218:
	j	.trax_main.220
	move	$f0, $13
.trax_main.219:
	xori	$11, $f23, 1
.trax_main.219.d:
	movz	$f0, $10, $11
.trax_main.220:
	beqz	$14, .trax_main.223
	move	$13, $fp
.trax_main.222:
	xori	$10, $14, 1
	move	$13, $1
	movz	$13, $9, $10
.trax_main.223:
	beqz	$f23, .trax_main.226
	move	$26, $fp
.trax_main.225:
	xori	$10, $f23, 1
	move	$26, $1
	movz	$26, $9, $10
.trax_main.226:
	beqz	$f22, .trax_main.229
	xori	$10, $f22, 1
.trax_main.228:
	movz	$1, $9, $10
	move	$fp, $1
.trax_main.229:
	.loc	7 48 16
	div_s	$20, $2, $24
	div_s	$f25, $f0, $24
	.loc	8 55 25
	blez	$25, .trax_main.231
	FPINV	$f26, $24
.trax_main.230:
	lw	$f27, 40($sp)
	j	.trax_main.232
	lw	$f28, 28($sp)
.trax_main.231:
	lw	$9, 28($sp)
	lw	$3, 36($sp)
	lw	$f1, 28($sp)
	j	.trax_main.277
	lw	$f5, 32($sp)
.trax_main.232:
	.loc	5 184 18
	addu	$9, $f27, $14
	.loc	5 184 34
	addu	$11, $f27, $f23
	.loc	5 184 50
	addu	$3, $f27, $f22
	.loc	5 185 23
	LOAD	$4, $9, 0
	.loc	5 185 43
	LOAD	$1, $11, 0
	.loc	5 185 63
	LOAD	$2, $3, 0
	.loc	5 186 23
	LOAD	$f19, $9, 3
	.loc	5 186 43
	LOAD	$24, $11, 3
	.loc	5 186 63
	LOAD	$10, $3, 3
	.loc	5 187 23
	LOAD	$7, $9, 6
	.loc	5 187 43
	LOAD	$5, $11, 6
	.loc	5 187 63
	LOAD	$9, $3, 6
	.loc	5 191 102
	sub_s	$11, $10, $2
	.loc	5 191 91
	sub_s	$3, $24, $1
	.loc	5 191 54
	sub_s	$f0, $5, $1
	.loc	5 191 65
	sub_s	$f6, $9, $2
	.loc	5 191 80
	sub_s	$f1, $f19, $4
	.loc	5 191 43
	sub_s	$f5, $7, $4
	.loc	3 31 21
	mul_s	$f8, $f0, $11
	.loc	3 31 33
	mul_s	$f9, $f6, $3
	.loc	3 31 44
	mul_s	$f10, $f6, $f1
	.loc	3 31 56
	mul_s	$f13, $f5, $11
	.loc	3 31 33
	sub_s	$f6, $f8, $f9
	.loc	3 31 56
	sub_s	$f8, $f10, $f13
	.loc	3 31 67
	mul_s	$11, $f5, $3
	.loc	3 31 79
	mul_s	$f0, $f0, $f1
	.loc	3 27 73
	mul_s	$3, $f6, $f6
	.loc	3 27 85
	mul_s	$f1, $f8, $f8
	.loc	3 31 79
	sub_s	$f0, $11, $f0
	.loc	3 27 85
	add_s	$3, $3, $f1
	.loc	3 27 97
	mul_s	$f0, $f0, $f0
	add_s	$3, $3, $f0
	.loc	5 192 29
	c_eq_s	$3, $zero
	bc1f	.trax_main.234.d
	.loc	5 197 58
	sub_s	$9, $9, $fp
.trax_main.233:
	lw	$3, 36($sp)
	.loc	5 192 29
	j	.trax_main.274
	lw	$f5, 32($sp)
.trax_main.234:
	.loc	5 197 58
	sub_s	$9, $9, $fp
.trax_main.234.d:
	.loc	5 196 58
	sub_s	$10, $10, $fp
	.loc	5 197 22
	sub_s	$3, $7, $13
	.loc	5 200 29
	mul_s	$7, $20, $9
	.loc	5 196 40
	sub_s	$24, $24, $26
	.loc	5 199 51
	mul_s	$f0, $f25, $10
	.loc	5 197 40
	sub_s	$5, $5, $26
	.loc	5 200 51
	mul_s	$f1, $f25, $9
	.loc	5 196 22
	sub_s	$11, $f19, $13
	.loc	5 199 29
	mul_s	$f5, $20, $10
	.loc	5 200 29
	sub_s	$f19, $3, $7
	.loc	5 199 51
	sub_s	$f30, $24, $f0
	.loc	5 200 51
	sub_s	$f29, $5, $f1
	.loc	5 199 29
	sub_s	$24, $11, $f5
	.loc	5 143 19
	mul_s	$7, $f19, $f30
	.loc	5 143 27
	mul_s	$5, $f29, $24
	sub_s	$f31, $7, $5
	.loc	5 144 23
	c_eq_s	$f31, $zero
	bc1f	.trax_main.237
	mul_s	$3, $f17, $f19
.trax_main.236:
	mul_s	$f1, $f17, $f30
	mul_s	$11, $f17, $f29
	mul_s	$f5, $f17, $24
	.loc	5 134 27
	sub_s	$f0, $3, $f19
	.loc	5 134 47
	sub_s	$f6, $f1, $f30
	.loc	5 134 27
	sub_s	$f9, $11, $f29
	.loc	5 134 47
	sub_s	$f10, $f5, $24
	.loc	5 134 27
	sub_s	$f0, $3, $f0
	.loc	5 134 47
	sub_s	$f8, $f1, $f6
	.loc	5 134 27
	sub_s	$f1, $11, $f9
	.loc	5 134 47
	sub_s	$11, $f5, $f10
	.loc	5 135 20
	sub_s	$f5, $f19, $f0
	.loc	5 136 34
	mul_s	$f9, $f0, $f8
	.loc	5 135 20
	sub_s	$3, $f29, $f1
	.loc	5 136 34
	mul_s	$f10, $f1, $11
	.loc	5 135 33
	sub_s	$f6, $f30, $f8
	.loc	5 136 34
	sub_s	$f9, $7, $f9
	.loc	5 136 45
	mul_s	$f8, $f5, $f8
	.loc	5 135 33
	sub_s	$7, $24, $11
	.loc	5 136 34
	sub_s	$5, $5, $f10
	.loc	5 136 45
	mul_s	$f10, $3, $11
	sub_s	$f8, $f9, $f8
	.loc	5 136 56
	mul_s	$f9, $f0, $f6
	.loc	5 136 45
	sub_s	$5, $5, $f10
	.loc	5 136 56
	mul_s	$f0, $f1, $7
	.loc	5 136 17
	mul_s	$f5, $f5, $f6
	.loc	5 136 56
	sub_s	$f6, $f8, $f9
	.loc	5 136 17
	mul_s	$3, $3, $7
	.loc	5 136 56
	sub_s	$5, $5, $f0
	sub_s	$7, $f5, $f6
	sub_s	$3, $3, $5
	.loc	5 145 60
	sub_s	$f31, $7, $3
.trax_main.237:
	.loc	5 195 58
	sub_s	$2, $2, $fp
	.loc	5 195 22
	sub_s	$3, $4, $13
	.loc	5 198 29
	mul_s	$4, $20, $2
	.loc	5 195 40
	sub_s	$5, $1, $26
	.loc	5 198 51
	mul_s	$7, $f25, $2
	.loc	5 198 29
	sub_s	$1, $3, $4
	.loc	5 198 51
	sub_s	$5, $5, $7
	.loc	5 143 19
	mul_s	$f0, $1, $f29
	.loc	5 143 27
	mul_s	$7, $5, $f19
	sub_s	$4, $f0, $7
	.loc	5 144 23
	c_eq_s	$4, $zero
	bc1f	.trax_main.240.d
	.loc	5 143 19
	mul_s	$f1, $24, $5
.trax_main.239:
	mul_s	$3, $f17, $1
	mul_s	$f1, $f17, $f29
	mul_s	$11, $f17, $5
	mul_s	$f5, $f17, $f19
	.loc	5 134 27
	sub_s	$f6, $3, $1
	sub_s	$f8, $f1, $f29
	sub_s	$f9, $11, $5
	sub_s	$f10, $f5, $f19
	sub_s	$4, $3, $f6
	sub_s	$f8, $f1, $f8
	sub_s	$f1, $11, $f9
	sub_s	$11, $f5, $f10
	.loc	5 135 20
	sub_s	$f5, $1, $4
	.loc	5 136 34
	mul_s	$f9, $4, $f8
	.loc	5 135 20
	sub_s	$3, $5, $f1
	.loc	5 136 34
	mul_s	$f10, $f1, $11
	sub_s	$f6, $f29, $f8
	sub_s	$f9, $f0, $f9
	.loc	5 136 45
	mul_s	$f8, $f5, $f8
	sub_s	$f0, $f19, $11
	.loc	5 136 34
	sub_s	$7, $7, $f10
	.loc	5 136 45
	mul_s	$f10, $3, $11
	sub_s	$f8, $f9, $f8
	.loc	5 136 56
	mul_s	$f9, $4, $f6
	.loc	5 136 45
	sub_s	$4, $7, $f10
	.loc	5 136 56
	mul_s	$7, $f1, $f0
	.loc	5 136 17
	mul_s	$f5, $f5, $f6
	.loc	5 136 56
	sub_s	$f8, $f8, $f9
	.loc	5 136 17
	mul_s	$3, $3, $f0
	.loc	5 136 56
	sub_s	$4, $4, $7
	sub_s	$7, $f5, $f8
	sub_s	$3, $3, $4
	.loc	5 145 60
	sub_s	$4, $7, $3
.trax_main.240:
	.loc	5 143 19
	mul_s	$f1, $24, $5
.trax_main.240.d:
	.loc	5 143 27
	mul_s	$f0, $f30, $1
	sub_s	$7, $f1, $f0
	.loc	5 144 23
	c_eq_s	$7, $zero
	bc1f	.trax_main.243.d
	.loc	5 204 14
	c_olt_s	$f31, $zero
.trax_main.242:
	mul_s	$7, $f17, $24
	mul_s	$3, $f17, $5
	mul_s	$11, $f17, $f30
	mul_s	$f6, $f17, $1
	sub_s	$f5, $7, $24
	sub_s	$f8, $3, $5
	sub_s	$f9, $11, $f30
	sub_s	$f10, $f6, $1
	sub_s	$7, $7, $f5
	sub_s	$f8, $3, $f8
	sub_s	$f5, $11, $f9
	sub_s	$f10, $f6, $f10
	sub_s	$f6, $24, $7
	.loc	5 136 34
	mul_s	$f13, $7, $f8
	sub_s	$3, $f30, $f5
	mul_s	$f14, $f5, $f10
	sub_s	$f9, $5, $f8
	sub_s	$f13, $f1, $f13
	.loc	5 136 45
	mul_s	$f8, $f6, $f8
	sub_s	$f1, $1, $f10
	.loc	5 136 34
	sub_s	$f0, $f0, $f14
	.loc	5 136 45
	mul_s	$f14, $3, $f10
	sub_s	$f8, $f13, $f8
	.loc	5 136 56
	mul_s	$f10, $7, $f9
	.loc	5 136 45
	sub_s	$7, $f0, $f14
	.loc	5 136 56
	mul_s	$f0, $f5, $f1
	.loc	5 136 17
	mul_s	$f9, $f6, $f9
	.loc	5 136 56
	sub_s	$f10, $f8, $f10
	.loc	5 136 17
	mul_s	$3, $3, $f1
	.loc	5 136 56
	sub_s	$7, $7, $f0
	sub_s	$f0, $f9, $f10
	sub_s	$3, $3, $7
	.loc	5 145 60
	sub_s	$7, $f0, $3
.trax_main.243:
	.loc	5 204 14
	c_olt_s	$f31, $zero
.trax_main.243.d:
	bc1t	.trax_main.250.d
	.loc	5 204 52
	c_olt_s	$zero, $f31
.trax_main.245:
	.loc	5 204 26
	c_olt_s	$4, $zero
	bc1t	.trax_main.250.d
	.loc	5 204 52
	c_olt_s	$zero, $f31
.trax_main.247:
	.loc	5 204 38
	c_olt_s	$7, $zero
	bc1f	.trax_main.257.d
	.loc	5 206 21
	add_s	$f9, $f31, $4
.trax_main.250:
	.loc	5 204 52
	c_olt_s	$zero, $f31
.trax_main.250.d:
	bc1f	.trax_main.252
	lw	$3, 36($sp)
.trax_main.251:
	j	.trax_main.274
	lw	$f5, 32($sp)
.trax_main.252:
	.loc	5 204 64
	c_olt_s	$zero, $4
	bc1f	.trax_main.254
	lw	$3, 36($sp)
.trax_main.253:
	j	.trax_main.274
	lw	$f5, 32($sp)
.trax_main.254:
	.loc	5 204 76
	c_olt_s	$zero, $7
	bc1f	.trax_main.257
	lw	$3, 36($sp)
.trax_main.255:
	j	.trax_main.274
	lw	$f5, 32($sp)
.trax_main.257:
	.loc	5 206 21
	add_s	$f9, $f31, $4
.trax_main.257.d:
	.loc	5 206 25
	add_s	$f0, $f9, $7
	.loc	5 207 17
	and_m	$f10, $f0, $f7
	.loc	5 207 24
	c_olt_s	$zero, $f10
	bc1t	.trax_main.259.d
	mul_s	$f13, $f26, $2
.trax_main.258:
	lw	$3, 36($sp)
	j	.trax_main.274
	lw	$f5, 32($sp)
.trax_main.259:
	mul_s	$f13, $f26, $2
.trax_main.259.d:
	mul_s	$f14, $f26, $10
	mul_s	$f13, $f31, $f13
	mul_s	$f14, $4, $f14
	mul_s	$f15, $f26, $9
	add_s	$f13, $f13, $f14
	mul_s	$f14, $7, $f15
	.loc	5 211 22
	c_olt_s	$f0, $zero
	bc1f	.trax_main.262
	add_s	$3, $f13, $f14
.trax_main.260:
	.loc	5 211 30
	neg_s	$3, $3
.trax_main.262:
	.loc	5 212 22
	c_olt_s	$f0, $zero
	bc1f	.trax_main.265
	move	$11, $f0
.trax_main.264:
	.loc	5 212 30
	neg_s	$11, $f0
.trax_main.265:
	mul_s	$f1, $zero, $11
	.loc	5 213 23
	c_olt_s	$f1, $3
	bc1t	.trax_main.267.d
	.loc	5 213 42
	mul_s	$11, $f20, $11
.trax_main.266:
	lw	$3, 36($sp)
	.loc	5 213 23
	j	.trax_main.274
	lw	$f5, 32($sp)
.trax_main.267:
	.loc	5 213 42
	mul_s	$11, $f20, $11
.trax_main.267.d:
	c_ole_s	$3, $11
	bc1t	.trax_main.269.d
	mul_s	$2, $f26, $2
.trax_main.268:
	lw	$3, 36($sp)
	j	.trax_main.274
	lw	$f5, 32($sp)
.trax_main.269:
	mul_s	$2, $f26, $2
.trax_main.269.d:
	mul_s	$10, $f26, $10
	mul_s	$f5, $f26, $9
	.loc	5 219 38
	and_m	$f8, $2, $f7
	.loc	5 219 49
	and_m	$f9, $10, $f7
	.loc	5 221 38
	and_m	$3, $5, $f7
	.loc	5 221 49
	and_m	$5, $f30, $f7
	.loc	5 219 49
	FPMAX	$f8, $f8, $f9
	.loc	5 219 61
	and_m	$f10, $f5, $f7
	.loc	5 221 49
	FPMAX	$3, $3, $5
	.loc	5 221 61
	and_m	$5, $f29, $f7
	.loc	5 219 61
	FPMAX	$9, $f8, $f10
	.loc	5 220 38
	and_m	$f8, $1, $f7
	.loc	5 220 49
	and_m	$f10, $24, $f7
	.loc	5 221 61
	FPMAX	$1, $3, $5
	.loc	5 220 49
	FPMAX	$f8, $f8, $f10
	.loc	5 220 61
	and_m	$f10, $f19, $f7
	.loc	5 224 49
	add_s	$f1, $1, $9
	.loc	5 220 61
	FPMAX	$5, $f8, $f10
	lw	$3, 36($sp)
	mul_s	$f6, $3, $5
	mul_s	$f8, $f12, $f1
	.loc	5 223 49
	add_s	$f1, $5, $9
	FPINV	$24, $f0
	.loc	5 225 56
	mul_s	$f6, $f6, $1
	.loc	5 225 75
	mul_s	$f8, $f8, $5
	mul_s	$f1, $f12, $f1
	add_s	$f0, $f6, $f8
	.loc	5 225 94
	mul_s	$f1, $f1, $1
	.loc	5 226 37
	and_m	$11, $f31, $f7
	.loc	5 226 47
	and_m	$1, $4, $f7
	FPMAX	$11, $11, $1
	.loc	5 226 58
	and_m	$1, $7, $f7
	.loc	5 225 94
	add_s	$f6, $f0, $f1
	.loc	5 226 58
	FPMAX	$f0, $11, $1
	mul_s	$11, $f16, $f0
	mul_s	$f8, $f11, $f6
	.loc	5 227 55
	mul_s	$f6, $11, $9
	.loc	5 227 74
	mul_s	$f8, $f8, $9
	mul_s	$f9, $f16, $9
	mul_s	$2, $f31, $2
	mul_s	$4, $4, $10
	add_s	$f6, $f6, $f8
	.loc	5 227 93
	mul_s	$f8, $f9, $f0
	add_s	$2, $2, $4
	mul_s	$4, $7, $f5
	add_s	$f6, $f6, $f8
	add_s	$4, $2, $4
	lw	$f5, 32($sp)
	mul_s	$f6, $f5, $f6
	.loc	5 227 108
	and_m	$f9, $24, $f7
	.loc	5 216 26
	mul_s	$f8, $4, $24
	.loc	5 227 108
	mul_s	$f6, $f6, $f9
	.loc	5 228 19
	c_olt_s	$f6, $f8
	bc1f	.trax_main.274
	.loc	2 10 25
	c_olt_s	$f8, $f4
.trax_main.271:
	bc1f	.trax_main.274
	move	$9, $8
.trax_main.272:
	j	.trax_main.277
	lw	$f1, 28($sp)
.trax_main.274:
	addiu	$f28, $f28, 1
	.loc	8 55 25
	beq	$f28, $25, .trax_main.276
	addiu	$f27, $f27, 11
.trax_main.275:
	sw	$f5, 32($sp)
	j	.trax_main.232
	sw	$3, 36($sp)
.trax_main.276:
	lw	$9, 28($sp)
	lw	$f1, 28($sp)
.trax_main.277:
	movn	$f21, $f1, $9
.trax_main.278:
	.loc	5 70 54
	LOAD	$f8, $f24, 10
	lw	$4, 16($sp)
	mul_s	$f6, $4, $f21
	lw	$f0, 24($sp)
	mul	$f8, $f8, $f0
	lw	$2, 20($sp)
	.loc	6 28 90
	addu	$f10, $2, $f8
	.loc	3 53 63
	LOAD	$f8, $f10, 4
	.loc	3 53 79
	LOAD	$f9, $f10, 5
	.loc	3 53 95
	LOAD	$f10, $f10, 6
	lw	$7, 12($sp)
	add_s	$f6, $7, $f6
	.loc	3 25 78
	mul_s	$11, $f8, $f6
	.loc	3 25 87
	mul_s	$10, $f9, $f6
	.loc	3 25 96
	mul_s	$9, $f10, $f6
.trax_main.279:
	FPMIN	$f6, $11, $f2
	lw	$f10, 8($sp)
	mul	$f8, $6, $f10
	FPMAX	$f6, $f6, $zero
	lw	$24, 4($sp)
	.loc	3 58 22
	addu	$6, $24, $f8
	FPMIN	$f8, $10, $f2
	.loc	3 59 20
	STORE	$6, $f6, 0
	FPMAX	$f6, $f8, $zero
	FPMIN	$f8, $9, $f2
	.loc	3 60 20
	STORE	$6, $f6, 1
	FPMAX	$f6, $f8, $zero
	.loc	3 61 20
	STORE	$6, $f6, 2
	.loc	4 14 69
	ATOMIC_INC	$6, $zero
	lw	$11, 0($sp)
	.loc	4 14 47
	slt	$f6, $6, $11
	beqz	$f6, .trax_main.282
	lw	$23, 104($sp)
.trax_main.280:
	sw	$11, 0($sp)
	sw	$24, 4($sp)
	sw	$f10, 8($sp)
	sw	$7, 12($sp)
	sw	$4, 16($sp)
	sw	$2, 20($sp)
	sw	$f0, 24($sp)
	sw	$f1, 28($sp)
	sw	$f5, 32($sp)
	sw	$3, 36($sp)
	j	.trax_main.3
	sw	$f3, 48($sp)
.trax_main.282:
	jr	$ra
	addiu	$sp, $sp, 880
.TRaX_INIT:
