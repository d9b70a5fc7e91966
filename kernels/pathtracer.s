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
	.file	1 "kernels/pathtracer.c"
	.file	2 "runtime/trax.h"
	.file	3 "runtime/shade.h"
	.file	4 "runtime/vec3.h"
	.file	5 "runtime/ray.h"
	.file	6 "runtime/triangle.h"
	.file	7 "runtime/rng.h"
	.file	8 "runtime/box.h"
	.file	9 "runtime/bvh.h"
	.file	10 "runtime/fmath.h"
	.file	11 "runtime/scene.h"
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -1128
	.loc	1 51 30
	ATOMIC_INC	$8, $zero
	sw	$8, 0($sp)
	.loc	2 91 50
	LOAD	$24, $zero, 10
	.loc	2 92 49
	LOAD	$9, $zero, 12
	.loc	3 32 67
	LOAD	$8, $zero, 11
	.loc	2 84 48
	LOAD	$26, $zero, 1
	.loc	2 85 48
	LOAD	$11, $zero, 4
	.loc	2 95 54
	LOAD	$15, $zero, 17
	sw	$15, 104($sp)
	.loc	2 96 52
	LOAD	$20, $zero, 16
	sw	$20, 120($sp)
	.loc	4 53 63
	LOAD	$12, $24, 0
	sw	$12, 276($sp)
	.loc	4 53 79
	LOAD	$13, $24, 1
	sw	$13, 280($sp)
	.loc	4 53 95
	LOAD	$25, $24, 2
	sw	$25, 284($sp)
	sw	$24, 348($sp)
	.loc	2 86 53
	LOAD	$21, $zero, 2
	sw	$21, 332($sp)
	.loc	2 87 53
	LOAD	$14, $zero, 5
	sw	$14, 316($sp)
	.loc	2 89 47
	LOAD	$16, $zero, 8
	sw	$16, 236($sp)
	.loc	4 53 63
	LOAD	$f18, $9, 0
	sw	$f18, 264($sp)
	.loc	4 53 79
	LOAD	$3, $9, 1
	sw	$3, 260($sp)
	.loc	4 53 95
	LOAD	$f17, $9, 2
	sw	$f17, 256($sp)
	.loc	2 90 53
	LOAD	$4, $zero, 9
	sw	$4, 124($sp)
	.loc	4 53 63
	LOAD	$f15, $8, 0
	sw	$f15, 116($sp)
	.loc	4 53 79
	LOAD	$6, $8, 1
	sw	$6, 112($sp)
	.loc	4 53 95
	LOAD	$5, $8, 2
	sw	$5, 108($sp)
	.loc	2 88 55
	LOAD	$19, $zero, 7
	sw	$19, 92($sp)
	.loc	1 51 47
	mul	$14, $26, $11
	sw	$14, 84($sp)
	sw	$26, 356($sp)
	.loc	5 10 25
	LOADIMM	$27, 2139095040
	LOADIMM	$f30, 1065353216
	sw	$f30, 88($sp)
	LOADIMM	$f3, 3
	sw	$f3, 96($sp)
	LOADIMM	$f1, 25
	sw	$f1, 128($sp)
	LOADIMM	$f9, 0
	sw	$f9, 132($sp)
	LOADIMM	$f12, 1056964608
	sw	$f12, 140($sp)
	LOADIMM	$f14, 1073741824
	sw	$f14, 144($sp)
	LOADIMM	$7, 864026624
	sw	$7, 148($sp)
	LOADIMM	$f2, 1
	sw	$f2, 152($sp)
	LOADIMM	$f19, 528482304
	sw	$f19, 156($sp)
	LOADIMM	$f0, 864026625
	move	$f30, $f0
	.loc	3 49 27
	LOADIMM	$f16, 2147483647
	LOADIMM	$f6, 1602224128
	sw	$f6, 160($sp)
	.loc	3 47 13
	LOADIMM	$f7, 226492416
	sw	$f7, 164($sp)
	.loc	3 45 13
	LOADIMM	$f11, 16777216
	sw	$f11, 168($sp)
	LOADIMM	$2, 887095302
	sw	$2, 176($sp)
	LOADIMM	$f10, 1166018560
	.loc	6 97 20
	LOADIMM	$1, 2
	sw	$1, 220($sp)
	LOADIMM	$f13, 1065353219
	LOADIMM	$18, 1077936128
	sw	$18, 240($sp)
	LOADIMM	$16, 876609538
	LOADIMM	$17, 882900995
	LOADIMM	$f5, 872415233
	lw	$9, 0($sp)
	sw	$f5, 244($sp)
	.loc	1 51 47
	slt	$8, $9, $14
	LOADIMM	$20, 4
	sw	$20, 248($sp)
	.loc	1 50 41
	cvt_s_w	$23, $15
	sw	$23, 100($sp)
	LOADIMM	$f8, 5
	sw	$f8, 252($sp)
	LOADIMM	$22, -2073254261
	sw	$22, 340($sp)
	LOADIMM	$10, 2146121005
	sw	$10, 344($sp)
	LOADIMM	$9, 9781
	.loc	1 51 47
	beqz	$8, .trax_main.447
	sw	$9, 352($sp)
.trax_main.1:
	lw	$26, 356($sp)
	lw	$f27, 0($sp)
.trax_main.3:
	.loc	1 52 23
	div	$zero, $f27, $26
	lw	$24, 348($sp)
	sw	$26, 356($sp)
	.loc	4 53 63
	LOAD	$f20, $24, 12
	sw	$f20, 324($sp)
	LOAD	$f21, $24, 15
	sw	$f21, 328($sp)
	LOAD	$f22, $24, 18
	sw	$f22, 312($sp)
	.loc	4 53 79
	LOAD	$f23, $24, 13
	sw	$f23, 304($sp)
	LOAD	$f24, $24, 16
	sw	$f24, 308($sp)
	LOAD	$f25, $24, 19
	sw	$f25, 300($sp)
	.loc	4 53 95
	LOAD	$10, $24, 14
	sw	$10, 292($sp)
	LOAD	$f26, $24, 17
	sw	$f26, 296($sp)
	LOAD	$f29, $24, 20
	lw	$9, 352($sp)
	lw	$f27, 0($sp)
	sw	$f29, 288($sp)
	mul	$8, $f27, $9
	lw	$f2, 152($sp)
	sw	$8, 8($sp)
	.loc	5 27 14
	negu	$25, $f2
	sw	$25, 268($sp)
	.loc	1 52 23
	mfhi	$8
	.loc	1 52 39
	mflo	$9
	.loc	5 70 24
	cvt_s_w	$25, $8
	sw	$25, 336($sp)
	.loc	5 71 24
	cvt_s_w	$fp, $9
	lw	$15, 104($sp)
	.loc	1 58 29
	blez	$15, .trax_main.5
	sw	$fp, 320($sp)
.trax_main.4:
	lw	$f17, 8($sp)
	lw	$at, 132($sp)
	sw	$at, 4($sp)
	sw	$at, 72($sp)
	sw	$at, 76($sp)
	j	.trax_main.6
	sw	$at, 80($sp)
.trax_main.5:
	lw	$8, 120($sp)
	lw	$12, 132($sp)
	lw	$14, 244($sp)
	lw	$4, 124($sp)
	lw	$f1, 128($sp)
	lw	$f4, 132($sp)
	lw	$f9, 240($sp)
	lw	$f12, 140($sp)
	move	$f14, $f30
	lw	$23, 100($sp)
	j	.trax_main.444
	lw	$f28, 132($sp)
.trax_main.6:
	addiu	$8, $f17, 1
	sw	$f17, 8($sp)
	srl_m	$9, $8, 16
	.loc	7 17 15
	xor_m	$8, $8, $9
	lw	$13, 344($sp)
	mul	$8, $8, $13
	srl_m	$9, $8, 15
	.loc	7 19 15
	xor_m	$8, $8, $9
	lw	$22, 340($sp)
	mul	$8, $8, $22
	srl_m	$9, $8, 16
	.loc	7 21 15
	xor_m	$8, $8, $9
	ori	$8, $8, 1
	sll	$9, $8, 13
	.loc	7 36 15
	xor_m	$8, $8, $9
	srl_m	$9, $8, 17
	.loc	7 37 15
	xor_m	$8, $8, $9
	sll	$9, $8, 5
	.loc	7 38 15
	xor_m	$8, $8, $9
	sll	$9, $8, 13
	.loc	7 36 15
	xor_m	$9, $8, $9
	srl_m	$10, $9, 17
	.loc	7 37 15
	xor_m	$9, $9, $10
	srl_m	$10, $8, 8
	sll	$8, $9, 5
	.loc	7 40 30
	cvt_s_w	$11, $10
	.loc	7 38 15
	xor_m	$f5, $9, $8
	lw	$7, 148($sp)
	sw	$f5, 56($sp)
	mul_s	$12, $11, $7
	srl_m	$8, $f5, 8
	.loc	7 40 30
	cvt_s_w	$8, $8
	lw	$25, 336($sp)
	.loc	5 70 28
	add_s	$13, $25, $12
	mul_s	$8, $8, $7
	lw	$f0, 144($sp)
	mul_s	$13, $13, $f0
	lw	$fp, 320($sp)
	.loc	5 71 28
	add_s	$8, $fp, $8
	lw	$21, 332($sp)
	.loc	5 70 41
	mul_s	$14, $13, $21
	mul_s	$9, $8, $f0
	lw	$23, 88($sp)
	sub_s	$8, $14, $23
	lw	$14, 316($sp)
	.loc	5 71 41
	mul_s	$9, $9, $14
	lw	$f21, 328($sp)
	.loc	4 25 78
	mul_s	$24, $f21, $8
	sub_s	$10, $9, $23
	lw	$f24, 308($sp)
	.loc	4 25 87
	mul_s	$12, $f24, $8
	lw	$f20, 324($sp)
	.loc	4 22 82
	add_s	$9, $f20, $24
	lw	$f22, 312($sp)
	.loc	4 25 78
	mul_s	$11, $f22, $10
	lw	$f23, 304($sp)
	.loc	4 22 93
	add_s	$12, $f23, $12
	lw	$f25, 300($sp)
	.loc	4 25 87
	mul_s	$13, $f25, $10
	lw	$f26, 296($sp)
	.loc	4 25 96
	mul_s	$14, $f26, $8
	.loc	4 22 82
	add_s	$8, $9, $11
	.loc	4 22 93
	add_s	$9, $12, $13
	lw	$12, 292($sp)
	.loc	4 22 104
	add_s	$11, $12, $14
	lw	$f29, 288($sp)
	.loc	4 25 96
	mul_s	$10, $f29, $10
	.loc	4 27 73
	mul_s	$12, $8, $8
	.loc	4 27 85
	mul_s	$13, $9, $9
	.loc	4 22 104
	add_s	$10, $11, $10
	.loc	4 27 85
	add_s	$11, $12, $13
	.loc	4 27 97
	mul_s	$12, $10, $10
	c_ole_s	$zero, $27
	add_s	$11, $11, $12
	lw	$f24, 152($sp)
	move	$20, $f24
	movf	$20, $zero, $fcc0
	sw	$20, 272($sp)
	FPINVSQRT	$11, $11
	.loc	4 25 78
	mul_s	$f9, $8, $11
	sw	$f9, 52($sp)
	.loc	4 25 87
	mul_s	$f2, $9, $11
	sw	$f2, 12($sp)
	lw	$14, 120($sp)
	.loc	1 64 43
	blez	$14, .trax_main.8
	.loc	4 25 96
	mul_s	$f25, $10, $11
.trax_main.7:
	sw	$14, 120($sp)
	lw	$f20, 276($sp)
	lw	$f21, 280($sp)
	lw	$f22, 284($sp)
	lw	$f23, 52($sp)
	lw	$at, 88($sp)
	sw	$at, 16($sp)
	sw	$at, 20($sp)
	sw	$at, 24($sp)
	lw	$at, 132($sp)
	sw	$at, 28($sp)
	sw	$at, 60($sp)
	sw	$at, 64($sp)
	.loc	1 64 43
	j	.trax_main.9
	sw	$at, 68($sp)
.trax_main.8:
	sw	$14, 120($sp)
	lw	$8, 120($sp)
	lw	$14, 244($sp)
	lw	$26, 132($sp)
	lw	$4, 124($sp)
	lw	$f1, 128($sp)
	lw	$f4, 72($sp)
	lw	$f7, 132($sp)
	lw	$f9, 240($sp)
	lw	$f11, 132($sp)
	lw	$f12, 140($sp)
	j	.trax_main.441
	move	$f14, $f30
.trax_main.9:
	.loc	6 94 22
	and_m	$f9, $f23, $f16
	lw	$f2, 12($sp)
	.loc	6 94 43
	and_m	$f29, $f2, $f16
	.loc	6 95 18
	c_ole_s	$f29, $f9
	bc1t	.trax_main.11
	sw	$f9, 228($sp)
.trax_main.10:
	sw	$f29, 224($sp)
	j	.trax_main.14
	sw	$f9, 228($sp)
.trax_main.11:
	sw	$f29, 224($sp)
	.loc	6 94 64
	and_m	$8, $f25, $f16
	.loc	6 95 30
	c_ole_s	$8, $f9
	bc1f	.trax_main.14
	sw	$f9, 228($sp)
.trax_main.12:
	lw	$8, 132($sp)
	j	.trax_main.15
	lw	$1, 220($sp)
.trax_main.14:
	and_m	$8, $f25, $f16
	lw	$f29, 224($sp)
	c_ole_s	$8, $f29
	lw	$1, 220($sp)
	lw	$f24, 152($sp)
	move	$8, $1
	movt	$8, $f24, $fcc0
.trax_main.15:
	.loc	6 96 20
	bne	$8, $1, .trax_main.17.d
	addiu	$10, $8, 1
.trax_main.16:
	lw	$10, 132($sp)
	j	.trax_main.18
	lw	$1, 220($sp)
.trax_main.17:
	addiu	$10, $8, 1
.trax_main.17.d:
	lw	$1, 220($sp)
.trax_main.18:
	lw	$1, 220($sp)
	.loc	6 97 20
	bne	$10, $1, .trax_main.20
	nop
.trax_main.19:
	j	.trax_main.21
	lw	$9, 132($sp)
.trax_main.20:
	addiu	$9, $10, 1
.trax_main.21:
	.loc	6 89 64
	beqz	$8, .trax_main.24
	move	$1, $f23
.trax_main.23:
	xori	$11, $8, 1
	lw	$f2, 12($sp)
	move	$1, $f25
	movz	$1, $f2, $11
.trax_main.24:
	c_olt_s	$1, $zero
	move	$13, $10
	movt	$13, $9, $fcc0
	beqz	$13, .trax_main.27
	move	$26, $f23
.trax_main.26:
	xori	$24, $13, 1
	lw	$f2, 12($sp)
	move	$26, $f25
	movz	$26, $f2, $24
.trax_main.27:
	c_olt_s	$1, $zero
	movt	$9, $10, $fcc0
	beqz	$9, .trax_main.30
	move	$3, $f23
.trax_main.29:
	xori	$2, $9, 1
	lw	$f2, 12($sp)
	move	$3, $f25
	movz	$3, $f2, $2
.trax_main.30:
	beqz	$13, .trax_main.33
	move	$6, $f20
.trax_main.32:
	xori	$5, $13, 1
	move	$6, $f22
	movz	$6, $f21, $5
.trax_main.33:
	beqz	$9, .trax_main.36
	move	$f4, $f20
.trax_main.35:
	xori	$f0, $9, 1
	move	$f4, $f22
	movz	$f4, $f21, $f0
.trax_main.36:
	beqz	$8, .trax_main.39
	move	$f12, $f20
.trax_main.38:
	xori	$f3, $8, 1
	move	$f12, $f22
	movz	$f12, $f21, $f3
.trax_main.39:
	.loc	8 31 26
	sub_s	$f3, $f20, $f20
	.loc	8 31 48
	sub_s	$f6, $f21, $f21
	.loc	8 31 70
	sub_s	$f5, $f22, $f22
	.loc	8 31 48
	add_s	$f7, $f3, $f6
	.loc	8 31 92
	sub_s	$f6, $f23, $f23
	.loc	8 31 70
	add_s	$f7, $f7, $f5
	lw	$11, 12($sp)
	lw	$f2, 12($sp)
	.loc	8 31 114
	sub_s	$f5, $f2, $11
	.loc	8 31 92
	add_s	$f6, $f7, $f6
	.loc	8 31 136
	sub_s	$f7, $f25, $f25
	.loc	8 31 114
	add_s	$f5, $f6, $f5
	.loc	8 31 136
	add_s	$f5, $f5, $f7
	.loc	8 32 17
	c_eq_s	$f5, $zero
	bc1t	.trax_main.41
	sw	$f23, 52($sp)
.trax_main.40:
	lw	$10, 132($sp)
	lw	$7, 272($sp)
	j	.trax_main.42
	lw	$f26, 132($sp)
.trax_main.41:
	lw	$f9, 228($sp)
	lw	$f29, 224($sp)
	.loc	8 32 48
	add_s	$f5, $f9, $f29
	and_m	$f7, $f25, $f16
	.loc	8 32 65
	add_s	$f6, $f5, $f7
	c_olt_s	$zero, $f6
	lw	$f24, 152($sp)
	move	$10, $f24
	movf	$10, $zero, $fcc0
	lw	$7, 272($sp)
	lw	$f26, 132($sp)
.trax_main.42:
	move	$f7, $7
	movz	$f7, $f26, $10
	sw	$f26, 132($sp)
	.loc	9 30 34
	bnez	$f7, .trax_main.44
	sw	$7, 272($sp)
.trax_main.43:
	move	$f1, $27
	j	.trax_main.108
	lw	$f31, 268($sp)
.trax_main.44:
	FPINV	$5, $f25
	lw	$f2, 12($sp)
	FPINV	$2, $f2
	lw	$f23, 52($sp)
	FPINV	$24, $f23
	c_olt_s	$5, $zero
	lw	$7, 96($sp)
	lw	$f26, 132($sp)
	move	$15, $f26
	movt	$15, $7, $fcc0
	c_olt_s	$2, $zero
	move	$14, $f26
	movt	$14, $7, $fcc0
	c_olt_s	$24, $zero
	move	$25, $f26
	movt	$25, $7, $fcc0
	subu	$10, $7, $25
	lw	$20, 248($sp)
	subu	$11, $20, $14
	lw	$12, 236($sp)
	.loc	8 71 75
	addu	$7, $12, $10
	lw	$4, 252($sp)
	subu	$12, $4, $15
	lw	$4, 236($sp)
	.loc	8 72 79
	addu	$f5, $4, $11
	.loc	8 71 75
	LOAD	$f1, $7, 0
	.loc	8 71 29
	addu	$f18, $4, $25
	.loc	8 73 79
	addu	$f11, $4, $12
	.loc	8 72 79
	LOAD	$f7, $f5, 0
	addu	$4, $4, $14
	.loc	8 71 29
	LOAD	$f3, $f18, 0
	.loc	8 73 79
	LOAD	$f15, $f11, 0
	lw	$7, 236($sp)
	addu	$f0, $7, $15
	.loc	8 72 34
	LOAD	$7, $4, 1
	.loc	8 73 34
	LOAD	$4, $f0, 2
	.loc	8 71 81
	sub_s	$f9, $f1, $f20
	.loc	8 72 85
	sub_s	$f17, $f7, $f21
	.loc	8 71 35
	sub_s	$f1, $f3, $f20
	.loc	8 73 85
	sub_s	$f3, $f15, $f22
	.loc	8 71 92
	mul_s	$f15, $f9, $24
	.loc	8 72 39
	sub_s	$7, $7, $f21
	.loc	8 72 96
	mul_s	$f18, $f17, $2
	.loc	8 73 39
	sub_s	$4, $4, $f22
	.loc	8 71 46
	mul_s	$f1, $f1, $24
	.loc	8 73 96
	mul_s	$f3, $f3, $5
	mul_s	$f17, $f15, $f13
	.loc	8 72 50
	mul_s	$7, $7, $2
	mul_s	$f18, $f18, $f13
	.loc	8 73 50
	mul_s	$4, $4, $5
	FPMAX	$f0, $f1, $zero
	mul_s	$f19, $f3, $f13
	FPMIN	$f1, $f17, $27
	.loc	8 75 36
	FPMAX	$7, $7, $f0
	.loc	8 76 36
	FPMIN	$f0, $f18, $f1
	.loc	8 75 36
	FPMAX	$4, $4, $7
	.loc	8 76 36
	FPMIN	$7, $f19, $f0
	.loc	8 87 12
	c_ole_s	$4, $7
	bc1t	.trax_main.46.d
	.loc	5 10 25
	c_ole_s	$27, $4
.trax_main.45:
	move	$f1, $27
	.loc	8 87 12
	j	.trax_main.108
	lw	$f31, 268($sp)
.trax_main.46:
	.loc	5 10 25
	c_ole_s	$27, $4
.trax_main.46.d:
	bc1f	.trax_main.48
	move	$f1, $27
.trax_main.47:
	j	.trax_main.108
	lw	$f31, 268($sp)
.trax_main.48:
	.loc	10 48 16
	div_s	$26, $26, $1
	div_s	$3, $3, $1
	FPINV	$4, $1
	.loc	9 42 57
	addiu	$f15, $sp, 360
	.loc	9 43 47
	addiu	$f17, $sp, 616
	lw	$1, 132($sp)
	move	$f1, $27
	lw	$f3, 132($sp)
	lw	$f31, 268($sp)
.trax_main.49:
	sll	$1, $1, 3
	lw	$7, 236($sp)
	.loc	9 33 30
	addu	$1, $7, $1
	.loc	9 34 27
	LOAD	$7, $1, 6
	.loc	9 36 21
	bgez	$7, .trax_main.57
	LOAD	$f8, $1, 7
.trax_main.50:
	sll	$1, $f8, 3
	lw	$7, 236($sp)
	.loc	9 37 52
	addu	$f6, $7, $1
	.loc	8 71 75
	addu	$f9, $f6, $10
	.loc	8 72 79
	addu	$f7, $f6, $11
	.loc	8 71 75
	LOAD	$f5, $f9, 0
	.loc	8 71 29
	addu	$f18, $f6, $25
	.loc	8 73 79
	addu	$20, $f6, $12
	.loc	8 72 79
	LOAD	$7, $f7, 0
	addu	$19, $f6, $14
	.loc	8 71 29
	LOAD	$1, $f18, 0
	.loc	8 73 79
	LOAD	$f19, $20, 0
	LOAD	$f9, $f9, 8
	addu	$18, $f6, $15
	.loc	8 72 34
	LOAD	$f11, $19, 1
	LOAD	$f7, $f7, 8
	.loc	8 73 34
	LOAD	$f6, $18, 2
	.loc	8 71 81
	sub_s	$f26, $f5, $f20
	LOAD	$f5, $f18, 8
	LOAD	$f18, $20, 8
	.loc	8 72 85
	sub_s	$21, $7, $f21
	LOAD	$7, $19, 9
	.loc	8 71 35
	sub_s	$19, $1, $f20
	.loc	8 73 85
	sub_s	$20, $f19, $f22
	.loc	8 71 92
	mul_s	$fp, $f26, $24
	LOAD	$1, $18, 10
	sub_s	$f19, $f9, $f20
	.loc	8 72 39
	sub_s	$22, $f11, $f21
	.loc	8 72 96
	mul_s	$23, $21, $2
	sub_s	$21, $f7, $f21
	.loc	8 73 39
	sub_s	$f9, $f6, $f22
	.loc	8 71 46
	mul_s	$18, $19, $24
	.loc	8 73 96
	mul_s	$19, $20, $5
	mul_s	$20, $fp, $f13
	sub_s	$f7, $f5, $f20
	sub_s	$f11, $f18, $f22
	mul_s	$f19, $f19, $24
	.loc	8 72 50
	mul_s	$f6, $22, $2
	mul_s	$f5, $23, $f13
	sub_s	$7, $7, $f21
	mul_s	$f18, $21, $2
	.loc	8 73 50
	mul_s	$f9, $f9, $5
	FPMAX	$21, $18, $zero
	mul_s	$18, $19, $f13
	.loc	8 76 36
	FPMIN	$19, $20, $f1
	sub_s	$1, $1, $f22
	mul_s	$f7, $f7, $24
	mul_s	$f11, $f11, $5
	mul_s	$f19, $f19, $f13
	.loc	8 75 36
	FPMAX	$f0, $f6, $21
	.loc	8 76 36
	FPMIN	$f2, $f5, $19
	mul_s	$7, $7, $2
	mul_s	$f5, $f18, $f13
	.loc	8 75 36
	FPMAX	$f6, $f9, $f0
	.loc	8 76 36
	FPMIN	$f9, $18, $f2
	mul_s	$1, $1, $5
	FPMAX	$f0, $f7, $zero
	mul_s	$f7, $f11, $f13
	FPMIN	$f2, $f19, $f1
	c_ole_s	$f6, $f9
	FPMAX	$7, $7, $f0
	FPMIN	$f0, $f5, $f2
	movf	$f6, $27, $fcc0
	FPMAX	$f18, $1, $7
	FPMIN	$1, $f7, $f0
	c_ole_s	$f18, $1
	movf	$f18, $27, $fcc0
	.loc	5 10 25
	c_olt_s	$f6, $27
	bc1f	.trax_main.54
	addiu	$1, $f8, 1
.trax_main.51:
	c_olt_s	$f18, $27
	bc1t	.trax_main.53.d
	c_ole_s	$f6, $f18
.trax_main.52:
	j	.trax_main.49
	move	$1, $f8
.trax_main.53:
	c_ole_s	$f6, $f18
.trax_main.53.d:
	sll	$7, $f3, 2
	move	$f0, $f8
	movt	$f0, $1, $fcc0
	.loc	9 42 28
	addu	$f2, $f15, $7
	sw	$f0, 0($f2)
	movt	$f6, $f18, $fcc0
	.loc	9 43 25
	addu	$7, $f17, $7
	sw	$f6, 0($7)
	movt	$1, $f8, $fcc0
	.loc	9 45 24
	j	.trax_main.49
	addiu	$f3, $f3, 1
.trax_main.54:
	.loc	5 10 25
	c_olt_s	$f18, $27
	bc1t	.trax_main.49
	nop
	j	.trax_main.103
	nop
.trax_main.57:
	.loc	6 262 25
	blez	$7, .trax_main.103
	nop
.trax_main.58:
	lw	$f18, 132($sp)
.trax_main.60:
	.loc	6 184 50
	addu	$f6, $f8, $8
	.loc	6 187 63
	LOAD	$f5, $f6, 6
	.loc	6 186 63
	LOAD	$f7, $f6, 3
	.loc	6 184 18
	addu	$f9, $f8, $13
	.loc	6 184 34
	addu	$19, $f8, $9
	.loc	6 187 23
	LOAD	$18, $f9, 6
	.loc	6 186 43
	LOAD	$f19, $19, 3
	.loc	6 187 43
	LOAD	$f11, $19, 6
	.loc	6 186 23
	LOAD	$1, $f9, 3
	.loc	6 197 58
	sub_s	$f27, $f5, $f12
	.loc	6 196 58
	sub_s	$f28, $f7, $f12
	.loc	6 197 22
	sub_s	$f5, $18, $6
	.loc	6 200 29
	mul_s	$f7, $26, $f27
	.loc	6 196 40
	sub_s	$f19, $f19, $f4
	.loc	6 199 51
	mul_s	$18, $3, $f28
	.loc	6 197 40
	sub_s	$20, $f11, $f4
	.loc	6 200 51
	mul_s	$21, $3, $f27
	.loc	6 196 22
	sub_s	$1, $1, $6
	.loc	6 199 29
	mul_s	$f0, $26, $f28
	.loc	6 200 29
	sub_s	$f11, $f5, $f7
	.loc	6 199 51
	sub_s	$f19, $f19, $18
	.loc	6 200 51
	sub_s	$18, $20, $21
	.loc	6 199 29
	sub_s	$f7, $1, $f0
	.loc	6 143 19
	mul_s	$21, $f11, $f19
	.loc	6 143 27
	mul_s	$20, $18, $f7
	sub_s	$1, $21, $20
	.loc	6 144 23
	c_eq_s	$1, $zero
	bc1f	.trax_main.63
	mul_s	$f5, $f10, $f11
.trax_main.62:
	mul_s	$1, $f10, $f19
	mul_s	$22, $f10, $18
	mul_s	$23, $f10, $f7
	.loc	6 134 27
	sub_s	$f14, $f5, $f11
	.loc	6 134 47
	sub_s	$f0, $1, $f19
	.loc	6 134 27
	sub_s	$f2, $22, $18
	.loc	6 134 47
	sub_s	$fp, $23, $f7
	.loc	6 134 27
	sub_s	$f5, $f5, $f14
	.loc	6 134 47
	sub_s	$f26, $1, $f0
	.loc	6 134 27
	sub_s	$1, $22, $f2
	.loc	6 134 47
	sub_s	$f23, $23, $fp
	.loc	6 135 20
	sub_s	$22, $f11, $f5
	.loc	6 136 34
	mul_s	$f14, $f5, $f26
	.loc	6 135 20
	sub_s	$23, $18, $1
	.loc	6 136 34
	mul_s	$f29, $1, $f23
	.loc	6 135 33
	sub_s	$fp, $f19, $f26
	.loc	6 136 34
	sub_s	$f24, $21, $f14
	.loc	6 136 45
	mul_s	$f0, $22, $f26
	.loc	6 135 33
	sub_s	$21, $f7, $f23
	.loc	6 136 34
	sub_s	$f2, $20, $f29
	.loc	6 136 45
	mul_s	$f14, $23, $f23
	sub_s	$20, $f24, $f0
	.loc	6 136 56
	mul_s	$f0, $f5, $fp
	.loc	6 136 45
	sub_s	$f5, $f2, $f14
	.loc	6 136 56
	mul_s	$f2, $1, $21
	.loc	6 136 17
	mul_s	$1, $22, $fp
	.loc	6 136 56
	sub_s	$f0, $20, $f0
	.loc	6 136 17
	mul_s	$f14, $23, $21
	.loc	6 136 56
	sub_s	$f5, $f5, $f2
	sub_s	$f2, $1, $f0
	sub_s	$f5, $f14, $f5
	.loc	6 145 60
	sub_s	$1, $f2, $f5
.trax_main.63:
	.loc	6 185 63
	LOAD	$f2, $f6, 0
	.loc	6 185 23
	LOAD	$f5, $f9, 0
	.loc	6 185 43
	LOAD	$f0, $19, 0
	.loc	6 195 58
	sub_s	$f6, $f2, $f12
	.loc	6 195 22
	sub_s	$f2, $f5, $6
	.loc	6 198 29
	mul_s	$f5, $26, $f6
	.loc	6 195 40
	sub_s	$f0, $f0, $f4
	.loc	6 198 51
	mul_s	$f9, $3, $f6
	.loc	6 198 29
	sub_s	$19, $f2, $f5
	.loc	6 198 51
	sub_s	$20, $f0, $f9
	.loc	6 143 19
	mul_s	$22, $19, $18
	.loc	6 143 27
	mul_s	$21, $20, $f11
	sub_s	$f9, $22, $21
	.loc	6 144 23
	c_eq_s	$f9, $zero
	bc1f	.trax_main.66
	mul_s	$f5, $f10, $19
.trax_main.65:
	mul_s	$f9, $f10, $18
	mul_s	$23, $f10, $20
	mul_s	$fp, $f10, $f11
	.loc	6 134 27
	sub_s	$f14, $f5, $19
	sub_s	$f0, $f9, $18
	sub_s	$f2, $23, $20
	sub_s	$f23, $fp, $f11
	sub_s	$f5, $f5, $f14
	sub_s	$f26, $f9, $f0
	sub_s	$f9, $23, $f2
	sub_s	$f23, $fp, $f23
	.loc	6 135 20
	sub_s	$23, $19, $f5
	.loc	6 136 34
	mul_s	$f14, $f5, $f26
	.loc	6 135 20
	sub_s	$fp, $20, $f9
	.loc	6 136 34
	mul_s	$f24, $f9, $f23
	sub_s	$18, $18, $f26
	sub_s	$22, $22, $f14
	.loc	6 136 45
	mul_s	$f0, $23, $f26
	sub_s	$f11, $f11, $f23
	.loc	6 136 34
	sub_s	$f2, $21, $f24
	.loc	6 136 45
	mul_s	$f14, $fp, $f23
	sub_s	$21, $22, $f0
	.loc	6 136 56
	mul_s	$f0, $f5, $18
	.loc	6 136 45
	sub_s	$f5, $f2, $f14
	.loc	6 136 56
	mul_s	$f9, $f9, $f11
	.loc	6 136 17
	mul_s	$f2, $23, $18
	.loc	6 136 56
	sub_s	$f0, $21, $f0
	.loc	6 136 17
	mul_s	$f11, $fp, $f11
	.loc	6 136 56
	sub_s	$f5, $f5, $f9
	sub_s	$f2, $f2, $f0
	sub_s	$f5, $f11, $f5
	.loc	6 145 60
	sub_s	$f9, $f2, $f5
.trax_main.66:
	.loc	6 143 19
	mul_s	$21, $f7, $20
	.loc	6 143 27
	mul_s	$18, $f19, $19
	sub_s	$f11, $21, $18
	.loc	6 144 23
	c_eq_s	$f11, $zero
	bc1f	.trax_main.69.d
	.loc	6 204 14
	c_olt_s	$1, $zero
.trax_main.68:
	mul_s	$f11, $f10, $f7
	mul_s	$22, $f10, $20
	mul_s	$fp, $f10, $f19
	mul_s	$f23, $f10, $19
	sub_s	$f14, $f11, $f7
	sub_s	$f0, $22, $20
	sub_s	$f2, $fp, $f19
	sub_s	$f24, $f23, $19
	sub_s	$f5, $f11, $f14
	sub_s	$23, $22, $f0
	sub_s	$f11, $fp, $f2
	sub_s	$22, $f23, $f24
	sub_s	$f7, $f7, $f5
	.loc	6 136 34
	mul_s	$f14, $f5, $23
	sub_s	$f19, $f19, $f11
	mul_s	$fp, $f11, $22
	sub_s	$20, $20, $23
	sub_s	$21, $21, $f14
	.loc	6 136 45
	mul_s	$f0, $f7, $23
	sub_s	$19, $19, $22
	.loc	6 136 34
	sub_s	$f2, $18, $fp
	.loc	6 136 45
	mul_s	$f14, $f19, $22
	sub_s	$18, $21, $f0
	.loc	6 136 56
	mul_s	$f0, $f5, $20
	.loc	6 136 45
	sub_s	$f5, $f2, $f14
	.loc	6 136 56
	mul_s	$f11, $f11, $19
	.loc	6 136 17
	mul_s	$f2, $f7, $20
	.loc	6 136 56
	sub_s	$f0, $18, $f0
	.loc	6 136 17
	mul_s	$f7, $f19, $19
	.loc	6 136 56
	sub_s	$f5, $f5, $f11
	sub_s	$f0, $f2, $f0
	sub_s	$f2, $f7, $f5
	.loc	6 145 60
	sub_s	$f11, $f0, $f2
.trax_main.69:
	.loc	6 204 14
	c_olt_s	$1, $zero
.trax_main.69.d:
	bc1t	.trax_main.76.d
	.loc	6 204 52
	c_olt_s	$zero, $1
.trax_main.71:
	.loc	6 204 26
	c_olt_s	$f9, $zero
	bc1t	.trax_main.76.d
	.loc	6 204 52
	c_olt_s	$zero, $1
.trax_main.73:
	.loc	6 204 38
	c_olt_s	$f11, $zero
	bc1f	.trax_main.83.d
	.loc	6 206 21
	add_s	$f19, $1, $f9
.trax_main.76:
	.loc	6 204 52
	c_olt_s	$zero, $1
.trax_main.76.d:
	bc1f	.trax_main.78.d
	.loc	6 204 64
	c_olt_s	$zero, $f9
.trax_main.77:
	lw	$1, 132($sp)
	lw	$f0, 132($sp)
	lw	$f2, 132($sp)
	.loc	6 204 52
	j	.trax_main.96
	move	$f5, $27
.trax_main.78:
	.loc	6 204 64
	c_olt_s	$zero, $f9
.trax_main.78.d:
	bc1f	.trax_main.80.d
	.loc	6 204 76
	c_olt_s	$zero, $f11
.trax_main.79:
	lw	$1, 132($sp)
	lw	$f0, 132($sp)
	lw	$f2, 132($sp)
	.loc	6 204 64
	j	.trax_main.96
	move	$f5, $27
.trax_main.80:
	.loc	6 204 76
	c_olt_s	$zero, $f11
.trax_main.80.d:
	bc1f	.trax_main.83.d
	.loc	6 206 21
	add_s	$f19, $1, $f9
.trax_main.81:
	lw	$1, 132($sp)
	lw	$f0, 132($sp)
	lw	$f2, 132($sp)
	.loc	6 204 76
	j	.trax_main.96
	move	$f5, $27
.trax_main.83:
	.loc	6 206 21
	add_s	$f19, $1, $f9
.trax_main.83.d:
	.loc	6 206 25
	add_s	$f7, $f19, $f11
	.loc	6 207 17
	and_m	$f19, $f7, $f16
	.loc	6 207 24
	c_olt_s	$zero, $f19
	bc1t	.trax_main.85.d
	mul_s	$f19, $4, $f6
.trax_main.84:
	lw	$1, 132($sp)
	lw	$f0, 132($sp)
	lw	$f2, 132($sp)
	j	.trax_main.96
	move	$f5, $27
.trax_main.85:
	mul_s	$f19, $4, $f6
.trax_main.85.d:
	mul_s	$f0, $4, $f28
	mul_s	$f19, $1, $f19
	mul_s	$f0, $f9, $f0
	mul_s	$f2, $4, $f27
	add_s	$f19, $f19, $f0
	mul_s	$f0, $f11, $f2
	.loc	6 211 22
	c_olt_s	$f7, $zero
	bc1f	.trax_main.88
	add_s	$f5, $f19, $f0
.trax_main.86:
	.loc	6 211 30
	neg_s	$f5, $f5
.trax_main.88:
	.loc	6 212 22
	c_olt_s	$f7, $zero
	bc1f	.trax_main.91
	move	$f0, $f7
.trax_main.90:
	.loc	6 212 30
	neg_s	$f0, $f7
.trax_main.91:
	mul_s	$f2, $zero, $f0
	.loc	6 213 23
	c_olt_s	$f2, $f5
	bc1t	.trax_main.93.d
	.loc	6 213 42
	mul_s	$f0, $f1, $f0
.trax_main.92:
	lw	$1, 132($sp)
	lw	$f0, 132($sp)
	lw	$f2, 132($sp)
	.loc	6 213 23
	j	.trax_main.96
	move	$f5, $27
.trax_main.93:
	.loc	6 213 42
	mul_s	$f0, $f1, $f0
.trax_main.93.d:
	c_ole_s	$f5, $f0
	bc1t	.trax_main.95.d
	FPINV	$f19, $f7
.trax_main.94:
	lw	$1, 132($sp)
	lw	$f0, 132($sp)
	lw	$f2, 132($sp)
	j	.trax_main.96
	move	$f5, $27
.trax_main.95:
	FPINV	$f19, $f7
.trax_main.95.d:
	mul_s	$f0, $4, $f6
	mul_s	$f2, $4, $f28
	mul_s	$f0, $1, $f0
	mul_s	$f2, $f9, $f2
	mul_s	$f5, $4, $f27
	add_s	$f0, $f0, $f2
	mul_s	$f2, $f11, $f5
	add_s	$f0, $f0, $f2
	.loc	6 216 26
	mul_s	$f5, $f0, $f19
	.loc	6 232 16
	mul_s	$1, $1, $f19
	.loc	6 233 16
	mul_s	$f0, $f9, $f19
	.loc	6 234 16
	mul_s	$f2, $f11, $f19
.trax_main.96:
	.loc	6 265 17
	c_olt_s	$f5, $f1
	bc1f	.trax_main.99
	nop
.trax_main.98:
	move	$f1, $f5
	move	$f31, $f8
.trax_main.99:
	addiu	$f18, $f18, 1
	.loc	6 262 25
	bne	$f18, $7, .trax_main.60
	addiu	$f8, $f8, 11
.trax_main.103:
	.loc	9 61 23
	beqz	$f3, .trax_main.108
	sll	$f18, $f3, 2
.trax_main.105:
	addu	$f19, $f17, $f18
	.loc	9 64 25
	lw	$f19, -4($f19)
	.loc	9 64 31
	c_olt_s	$f19, $f1
	bc1f	.trax_main.103
	addiu	$f3, $f3, -1
.trax_main.106:
	addu	$1, $f15, $f18
	.loc	9 67 27
	j	.trax_main.49
	lw	$1, -4($1)
.trax_main.108:
	.loc	1 66 29
	bgez	$f31, .trax_main.110
	nop
.trax_main.109:
	lw	$14, 116($sp)
	lw	$22, 16($sp)
	.loc	4 24 82
	mul_s	$6, $22, $14
	lw	$f1, 112($sp)
	lw	$21, 20($sp)
	.loc	4 24 93
	mul_s	$5, $21, $f1
	lw	$8, 108($sp)
	lw	$9, 24($sp)
	.loc	4 24 104
	mul_s	$4, $9, $8
	lw	$f8, 60($sp)
	.loc	4 22 82
	add_s	$f8, $f8, $6
	lw	$26, 64($sp)
	sw	$f8, 60($sp)
	.loc	4 22 93
	add_s	$26, $26, $5
	lw	$9, 68($sp)
	sw	$26, 64($sp)
	.loc	4 22 104
	add_s	$9, $9, $4
	sw	$9, 68($sp)
	lw	$8, 120($sp)
	lw	$14, 244($sp)
	lw	$4, 124($sp)
	lw	$f1, 128($sp)
	lw	$f4, 72($sp)
	lw	$f7, 60($sp)
	lw	$f9, 240($sp)
	lw	$f11, 68($sp)
	lw	$f12, 140($sp)
	.loc	1 67 68
	j	.trax_main.441
	move	$f14, $f30
.trax_main.110:
	.loc	4 53 79
	LOAD	$5, $f31, 4
	LOAD	$f3, $f31, 1
	sw	$f3, 204($sp)
	.loc	4 53 95
	LOAD	$8, $f31, 8
	sw	$8, 180($sp)
	LOAD	$24, $f31, 2
	sw	$24, 188($sp)
	LOAD	$f27, $f31, 5
	sw	$f27, 184($sp)
	.loc	4 53 79
	LOAD	$4, $f31, 7
	sw	$4, 196($sp)
	.loc	4 53 63
	LOAD	$f18, $f31, 6
	sw	$f18, 208($sp)
	LOAD	$f17, $f31, 0
	sw	$f17, 216($sp)
	LOAD	$3, $f31, 3
	.loc	4 23 93
	sub_s	$8, $5, $f3
	lw	$15, 180($sp)
	.loc	4 23 104
	sub_s	$13, $15, $24
	sub_s	$15, $f27, $24
	.loc	4 23 93
	sub_s	$11, $4, $f3
	.loc	4 23 82
	sub_s	$12, $f18, $f17
	sub_s	$14, $3, $f17
	.loc	4 31 21
	mul_s	$1, $8, $13
	.loc	4 31 33
	mul_s	$4, $15, $11
	.loc	4 31 44
	mul_s	$26, $15, $12
	.loc	4 31 56
	mul_s	$2, $14, $13
	.loc	4 31 33
	sub_s	$9, $1, $4
	.loc	4 31 56
	sub_s	$10, $26, $2
	.loc	4 31 67
	mul_s	$14, $14, $11
	.loc	4 31 79
	mul_s	$24, $8, $12
	.loc	4 27 73
	mul_s	$4, $9, $9
	.loc	4 27 85
	mul_s	$6, $10, $10
	.loc	4 31 79
	sub_s	$11, $14, $24
	.loc	4 27 85
	add_s	$25, $4, $6
	.loc	4 27 97
	mul_s	$1, $11, $11
	add_s	$26, $25, $1
	FPINVSQRT	$14, $26
	.loc	4 25 78
	mul_s	$f5, $9, $14
	sw	$f5, 36($sp)
	.loc	4 25 87
	mul_s	$8, $10, $14
	lw	$f23, 52($sp)
	sw	$8, 40($sp)
	.loc	4 27 73
	mul_s	$26, $f5, $f23
	lw	$2, 40($sp)
	lw	$f2, 12($sp)
	.loc	4 27 85
	mul_s	$1, $2, $f2
	.loc	4 25 96
	mul_s	$15, $11, $14
	.loc	4 27 85
	add_s	$25, $26, $1
	.loc	4 27 97
	mul_s	$1, $15, $f25
	add_s	$26, $25, $1
	.loc	3 35 98
	c_olt_s	$zero, $26
	bc1t	.trax_main.112
	sw	$15, 44($sp)
.trax_main.111:
	lw	$f9, 228($sp)
	j	.trax_main.113
	lw	$f29, 224($sp)
.trax_main.112:
	lw	$f5, 36($sp)
	.loc	4 26 62
	neg_s	$f5, $f5
	lw	$11, 40($sp)
	sw	$f5, 36($sp)
	.loc	4 26 68
	neg_s	$11, $11
	lw	$15, 44($sp)
	sw	$11, 40($sp)
	.loc	4 26 74
	neg_s	$15, $15
	sw	$15, 44($sp)
	lw	$f9, 228($sp)
	lw	$f29, 224($sp)
.trax_main.113:
	lw	$f9, 228($sp)
	lw	$f29, 224($sp)
	.loc	6 95 18
	c_ole_s	$f29, $f9
	bc1f	.trax_main.118
	and_m	$1, $f25, $f16
.trax_main.115:
	lw	$f9, 228($sp)
	.loc	6 95 30
	c_ole_s	$1, $f9
	bc1f	.trax_main.118.d
	and_m	$4, $f25, $f16
.trax_main.116:
	lw	$26, 132($sp)
	j	.trax_main.119
	lw	$1, 220($sp)
.trax_main.118:
	and_m	$4, $f25, $f16
.trax_main.118.d:
	lw	$f29, 224($sp)
	c_ole_s	$4, $f29
	lw	$1, 220($sp)
	lw	$f24, 152($sp)
	move	$26, $1
	movt	$26, $f24, $fcc0
.trax_main.119:
	lw	$1, 220($sp)
	.loc	6 96 20
	bne	$26, $1, .trax_main.121.d
	addiu	$4, $26, 1
.trax_main.120:
	lw	$1, 220($sp)
	j	.trax_main.122
	lw	$4, 132($sp)
.trax_main.121:
	addiu	$4, $26, 1
.trax_main.121.d:
	lw	$1, 220($sp)
.trax_main.122:
	lw	$1, 220($sp)
	.loc	6 97 20
	bne	$4, $1, .trax_main.124
	nop
.trax_main.123:
	j	.trax_main.125
	lw	$12, 132($sp)
.trax_main.124:
	addiu	$12, $4, 1
.trax_main.125:
	.loc	6 89 64
	bnez	$26, .trax_main.127.d
	xori	$f6, $26, 1
.trax_main.126:
	j	.trax_main.128
	lw	$f8, 52($sp)
.trax_main.127:
	xori	$f6, $26, 1
.trax_main.127.d:
	lw	$f2, 12($sp)
	move	$f8, $f25
	movz	$f8, $f2, $f6
.trax_main.128:
	c_olt_s	$f8, $zero
	move	$6, $4
	movt	$6, $12, $fcc0
	bnez	$6, .trax_main.130.d
	xori	$f11, $6, 1
.trax_main.129:
	j	.trax_main.131
	lw	$f15, 52($sp)
.trax_main.130:
	xori	$f11, $6, 1
.trax_main.130.d:
	lw	$f2, 12($sp)
	move	$f15, $f25
	movz	$f15, $f2, $f11
.trax_main.131:
	c_olt_s	$f8, $zero
	movt	$12, $4, $fcc0
	bnez	$12, .trax_main.133.d
	xori	$f17, $12, 1
.trax_main.132:
	j	.trax_main.134
	lw	$10, 52($sp)
.trax_main.133:
	xori	$f17, $12, 1
.trax_main.133.d:
	lw	$f2, 12($sp)
	move	$10, $f25
	movz	$10, $f2, $f17
.trax_main.134:
	beqz	$6, .trax_main.137
	move	$8, $f20
.trax_main.136:
	xori	$f19, $6, 1
	move	$8, $f22
	movz	$8, $f21, $f19
.trax_main.137:
	beqz	$12, .trax_main.140
	move	$9, $f20
.trax_main.139:
	xori	$11, $12, 1
	move	$9, $f22
	movz	$9, $f21, $11
.trax_main.140:
	beqz	$26, .trax_main.143
	move	$15, $f20
.trax_main.142:
	xori	$11, $26, 1
	move	$15, $f22
	movz	$15, $f21, $11
.trax_main.143:
	.loc	10 48 16
	div_s	$14, $f15, $f8
	div_s	$13, $10, $f8
	.loc	6 184 50
	addu	$25, $f31, $26
	.loc	6 187 63
	LOAD	$11, $25, 6
	.loc	6 186 63
	LOAD	$24, $25, 3
	.loc	6 184 18
	addu	$26, $f31, $6
	.loc	6 184 34
	addu	$1, $f31, $12
	.loc	6 187 23
	LOAD	$12, $26, 6
	.loc	6 186 43
	LOAD	$2, $1, 3
	.loc	6 187 43
	LOAD	$4, $1, 6
	.loc	6 186 23
	LOAD	$10, $26, 3
	.loc	6 197 58
	sub_s	$f1, $11, $15
	.loc	6 196 58
	sub_s	$f12, $24, $15
	.loc	6 197 22
	sub_s	$11, $12, $8
	.loc	6 196 40
	sub_s	$12, $2, $9
	.loc	6 197 40
	sub_s	$2, $4, $9
	.loc	6 200 29
	mul_s	$24, $14, $f1
	.loc	6 199 51
	mul_s	$4, $13, $f12
	.loc	6 200 51
	mul_s	$6, $13, $f1
	.loc	6 196 22
	sub_s	$7, $10, $8
	.loc	6 199 29
	mul_s	$f0, $14, $f12
	.loc	6 200 29
	sub_s	$10, $11, $24
	.loc	6 199 51
	sub_s	$24, $12, $4
	.loc	6 200 51
	sub_s	$12, $2, $6
	.loc	6 199 29
	sub_s	$f11, $7, $f0
	.loc	6 143 19
	mul_s	$11, $10, $24
	.loc	6 143 27
	mul_s	$f15, $12, $f11
	sub_s	$f9, $11, $f15
	.loc	6 144 23
	c_eq_s	$f9, $zero
	bc1f	.trax_main.146
	sw	$f31, 32($sp)
.trax_main.145:
	.loc	6 133 26
	mul_s	$2, $f10, $10
	.loc	6 133 44
	mul_s	$4, $f10, $24
	.loc	6 133 26
	mul_s	$6, $f10, $12
	.loc	6 133 44
	mul_s	$7, $f10, $f11
	.loc	6 134 27
	sub_s	$f0, $2, $10
	.loc	6 134 47
	sub_s	$f2, $4, $24
	.loc	6 134 27
	sub_s	$f3, $6, $12
	.loc	6 134 47
	sub_s	$f4, $7, $f11
	.loc	6 134 27
	sub_s	$2, $2, $f0
	.loc	6 134 47
	sub_s	$f5, $4, $f2
	.loc	6 134 27
	sub_s	$4, $6, $f3
	.loc	6 134 47
	sub_s	$f4, $7, $f4
	.loc	6 135 20
	sub_s	$6, $10, $2
	.loc	6 136 34
	mul_s	$f0, $2, $f5
	.loc	6 135 20
	sub_s	$7, $12, $4
	.loc	6 136 34
	mul_s	$f7, $4, $f4
	.loc	6 135 33
	sub_s	$f3, $24, $f5
	.loc	6 136 34
	sub_s	$f6, $11, $f0
	.loc	6 136 45
	mul_s	$f0, $6, $f5
	.loc	6 135 33
	sub_s	$11, $f11, $f4
	.loc	6 136 34
	sub_s	$f2, $f15, $f7
	.loc	6 136 45
	mul_s	$f5, $7, $f4
	sub_s	$f4, $f6, $f0
	.loc	6 136 56
	mul_s	$f0, $2, $f3
	.loc	6 136 45
	sub_s	$2, $f2, $f5
	.loc	6 136 56
	mul_s	$f2, $4, $11
	.loc	6 136 17
	mul_s	$4, $6, $f3
	.loc	6 136 56
	sub_s	$6, $f4, $f0
	.loc	6 136 17
	mul_s	$11, $7, $11
	.loc	6 136 56
	sub_s	$2, $2, $f2
	sub_s	$4, $4, $6
	sub_s	$11, $11, $2
	.loc	6 145 60
	sub_s	$f9, $4, $11
.trax_main.146:
	.loc	6 185 63
	LOAD	$2, $25, 0
	.loc	6 185 23
	LOAD	$25, $26, 0
	.loc	6 185 43
	LOAD	$11, $1, 0
	.loc	6 195 58
	sub_s	$7, $2, $15
	.loc	6 195 22
	sub_s	$8, $25, $8
	.loc	6 198 29
	mul_s	$14, $14, $7
	.loc	6 195 40
	sub_s	$9, $11, $9
	.loc	6 198 51
	mul_s	$11, $13, $7
	.loc	6 198 29
	sub_s	$8, $8, $14
	.loc	6 198 51
	sub_s	$26, $9, $11
	.loc	6 143 19
	mul_s	$9, $8, $12
	.loc	6 143 27
	mul_s	$f15, $26, $10
	sub_s	$4, $9, $f15
	.loc	6 144 23
	c_eq_s	$4, $zero
	bc1f	.trax_main.149
	.loc	6 133 26
	mul_s	$11, $f10, $8
.trax_main.148:
	mul_s	$13, $f10, $12
	mul_s	$14, $f10, $26
	mul_s	$15, $f10, $10
	.loc	6 134 27
	sub_s	$25, $11, $8
	sub_s	$1, $13, $12
	sub_s	$2, $14, $26
	sub_s	$4, $15, $10
	sub_s	$11, $11, $25
	sub_s	$1, $13, $1
	sub_s	$13, $14, $2
	sub_s	$25, $15, $4
	.loc	6 135 20
	sub_s	$14, $8, $11
	.loc	6 136 34
	mul_s	$2, $11, $1
	.loc	6 135 20
	sub_s	$15, $26, $13
	.loc	6 136 34
	mul_s	$4, $13, $25
	sub_s	$12, $12, $1
	sub_s	$2, $9, $2
	.loc	6 136 45
	mul_s	$1, $14, $1
	sub_s	$9, $10, $25
	.loc	6 136 34
	sub_s	$10, $f15, $4
	.loc	6 136 45
	mul_s	$4, $15, $25
	sub_s	$25, $2, $1
	.loc	6 136 56
	mul_s	$1, $11, $12
	.loc	6 136 45
	sub_s	$10, $10, $4
	.loc	6 136 56
	mul_s	$11, $13, $9
	.loc	6 136 17
	mul_s	$14, $14, $12
	.loc	6 136 56
	sub_s	$25, $25, $1
	.loc	6 136 17
	mul_s	$9, $15, $9
	.loc	6 136 56
	sub_s	$10, $10, $11
	sub_s	$11, $14, $25
	sub_s	$9, $9, $10
	.loc	6 145 60
	sub_s	$4, $11, $9
.trax_main.149:
	.loc	6 143 19
	mul_s	$10, $f11, $26
	.loc	6 143 27
	mul_s	$f15, $24, $8
	sub_s	$9, $10, $f15
	.loc	6 144 23
	c_eq_s	$9, $zero
	bc1f	.trax_main.152.d
	.loc	6 204 14
	c_olt_s	$f9, $zero
.trax_main.151:
	mul_s	$9, $f10, $f11
	mul_s	$11, $f10, $26
	mul_s	$12, $f10, $24
	mul_s	$13, $f10, $8
	sub_s	$14, $9, $f11
	sub_s	$15, $11, $26
	sub_s	$1, $12, $24
	sub_s	$2, $13, $8
	sub_s	$9, $9, $14
	sub_s	$25, $11, $15
	sub_s	$11, $12, $1
	sub_s	$15, $13, $2
	sub_s	$12, $f11, $9
	.loc	6 136 34
	mul_s	$2, $9, $25
	sub_s	$13, $24, $11
	mul_s	$1, $11, $15
	sub_s	$14, $26, $25
	sub_s	$24, $10, $2
	.loc	6 136 45
	mul_s	$25, $12, $25
	sub_s	$8, $8, $15
	.loc	6 136 34
	sub_s	$10, $f15, $1
	.loc	6 136 45
	mul_s	$26, $13, $15
	sub_s	$15, $24, $25
	.loc	6 136 56
	mul_s	$24, $9, $14
	.loc	6 136 45
	sub_s	$9, $10, $26
	.loc	6 136 56
	mul_s	$10, $11, $8
	.loc	6 136 17
	mul_s	$14, $12, $14
	.loc	6 136 56
	sub_s	$24, $15, $24
	.loc	6 136 17
	mul_s	$8, $13, $8
	.loc	6 136 56
	sub_s	$9, $9, $10
	sub_s	$10, $14, $24
	sub_s	$8, $8, $9
	.loc	6 145 60
	sub_s	$9, $10, $8
.trax_main.152:
	.loc	6 204 14
	c_olt_s	$f9, $zero
.trax_main.152.d:
	bc1t	.trax_main.159.d
	.loc	6 204 52
	c_olt_s	$zero, $f9
.trax_main.154:
	.loc	6 204 26
	c_olt_s	$4, $zero
	bc1t	.trax_main.159.d
	.loc	6 204 52
	c_olt_s	$zero, $f9
.trax_main.156:
	.loc	6 204 38
	c_olt_s	$9, $zero
	bc1f	.trax_main.166.d
	.loc	6 206 21
	add_s	$14, $f9, $4
.trax_main.159:
	.loc	6 204 52
	c_olt_s	$zero, $f9
.trax_main.159.d:
	bc1f	.trax_main.161.d
	.loc	6 204 64
	c_olt_s	$zero, $4
.trax_main.160:
	lw	$f1, 132($sp)
	move	$f3, $27
	lw	$f4, 132($sp)
	lw	$f7, 132($sp)
	.loc	6 204 52
	j	.trax_main.179
	lw	$f17, 216($sp)
.trax_main.161:
	.loc	6 204 64
	c_olt_s	$zero, $4
.trax_main.161.d:
	bc1f	.trax_main.163.d
	.loc	6 204 76
	c_olt_s	$zero, $9
.trax_main.162:
	lw	$f1, 132($sp)
	move	$f3, $27
	lw	$f4, 132($sp)
	lw	$f7, 132($sp)
	.loc	6 204 64
	j	.trax_main.179
	lw	$f17, 216($sp)
.trax_main.163:
	.loc	6 204 76
	c_olt_s	$zero, $9
.trax_main.163.d:
	bc1f	.trax_main.166.d
	.loc	6 206 21
	add_s	$14, $f9, $4
.trax_main.164:
	lw	$f1, 132($sp)
	move	$f3, $27
	lw	$f4, 132($sp)
	lw	$f7, 132($sp)
	.loc	6 204 76
	j	.trax_main.179
	lw	$f17, 216($sp)
.trax_main.166:
	.loc	6 206 21
	add_s	$14, $f9, $4
.trax_main.166.d:
	.loc	6 206 25
	add_s	$8, $14, $9
	.loc	6 207 17
	and_m	$15, $8, $f16
	.loc	6 207 24
	c_olt_s	$zero, $15
	bc1t	.trax_main.168.d
	FPINV	$13, $f8
.trax_main.167:
	lw	$f1, 132($sp)
	move	$f3, $27
	lw	$f4, 132($sp)
	lw	$f7, 132($sp)
	j	.trax_main.179
	lw	$f17, 216($sp)
.trax_main.168:
	FPINV	$13, $f8
.trax_main.168.d:
	mul_s	$26, $13, $7
	mul_s	$1, $13, $f12
	mul_s	$25, $f9, $26
	mul_s	$1, $4, $1
	mul_s	$26, $13, $f1
	add_s	$24, $25, $1
	mul_s	$26, $9, $26
	.loc	6 211 22
	c_olt_s	$8, $zero
	bc1f	.trax_main.171
	add_s	$10, $24, $26
.trax_main.169:
	.loc	6 211 30
	neg_s	$10, $10
.trax_main.171:
	.loc	6 212 22
	c_olt_s	$8, $zero
	bc1f	.trax_main.174
	move	$11, $8
.trax_main.173:
	.loc	6 212 30
	neg_s	$11, $8
.trax_main.174:
	mul_s	$6, $zero, $11
	.loc	6 213 23
	c_olt_s	$6, $10
	bc1t	.trax_main.176.d
	mul_s	$6, $27, $11
.trax_main.175:
	lw	$f1, 132($sp)
	move	$f3, $27
	lw	$f4, 132($sp)
	lw	$f7, 132($sp)
	j	.trax_main.179
	lw	$f17, 216($sp)
.trax_main.176:
	mul_s	$6, $27, $11
.trax_main.176.d:
	.loc	6 213 42
	c_ole_s	$10, $6
	bc1t	.trax_main.178.d
	FPINV	$1, $f8
.trax_main.177:
	lw	$f1, 132($sp)
	move	$f3, $27
	lw	$f4, 132($sp)
	lw	$f7, 132($sp)
	j	.trax_main.179
	lw	$f17, 216($sp)
.trax_main.178:
	FPINV	$1, $f8
.trax_main.178.d:
	FPINV	$15, $8
	mul_s	$f2, $1, $7
	mul_s	$f0, $1, $f12
	mul_s	$7, $f9, $f2
	mul_s	$f2, $4, $f0
	mul_s	$f0, $1, $f1
	add_s	$6, $7, $f2
	mul_s	$7, $9, $f0
	.loc	6 232 16
	mul_s	$f1, $f9, $15
	add_s	$6, $6, $7
	.loc	6 233 16
	mul_s	$f4, $4, $15
	.loc	6 216 26
	mul_s	$f3, $6, $15
	.loc	6 234 16
	mul_s	$f7, $9, $15
	lw	$f17, 216($sp)
.trax_main.179:
	lw	$f17, 216($sp)
	.loc	4 25 78
	mul_s	$8, $f17, $f1
	mul_s	$9, $3, $f4
	lw	$f3, 204($sp)
	sw	$3, 212($sp)
	.loc	4 25 87
	mul_s	$f12, $f3, $f1
	mul_s	$f15, $5, $f4
	sw	$5, 200($sp)
	.loc	3 81 37
	and_m	$f3, $8, $f16
	.loc	3 81 51
	and_m	$f5, $9, $f16
	lw	$f18, 208($sp)
	.loc	4 25 78
	mul_s	$10, $f18, $f7
	.loc	3 82 37
	and_m	$5, $f12, $f16
	.loc	3 82 51
	and_m	$7, $f15, $f16
	lw	$4, 196($sp)
	.loc	4 25 87
	mul_s	$f18, $4, $f7
	lw	$24, 188($sp)
	.loc	4 25 96
	mul_s	$1, $24, $f1
	lw	$f27, 184($sp)
	mul_s	$2, $f27, $f4
	.loc	3 81 51
	add_s	$f6, $f3, $f5
	.loc	3 82 51
	add_s	$f1, $5, $7
	.loc	3 81 65
	and_m	$f9, $10, $f16
	.loc	3 82 65
	and_m	$f4, $f18, $f16
	.loc	3 83 37
	and_m	$6, $1, $f16
	.loc	3 83 51
	and_m	$f0, $2, $f16
	lw	$24, 180($sp)
	.loc	4 25 96
	mul_s	$7, $24, $f7
	.loc	3 81 65
	add_s	$f14, $f6, $f9
	.loc	3 82 65
	add_s	$f7, $f1, $f4
	.loc	3 83 51
	add_s	$f1, $6, $f0
	.loc	3 83 65
	and_m	$f3, $7, $f16
	lw	$f23, 176($sp)
	mul_s	$f17, $f23, $f14
	mul_s	$f11, $f23, $f7
	add_s	$f4, $f1, $f3
	lw	$f5, 36($sp)
	.loc	3 84 21
	and_m	$14, $f5, $f16
	lw	$11, 40($sp)
	sw	$14, 136($sp)
	.loc	3 84 39
	and_m	$6, $11, $f16
	lw	$11, 136($sp)
	.loc	3 84 28
	mul_s	$f14, $11, $f17
	.loc	3 84 46
	mul_s	$f17, $6, $f11
	sw	$6, 192($sp)
	mul_s	$f8, $f23, $f4
	lw	$15, 44($sp)
	.loc	3 84 57
	and_m	$19, $15, $f16
	sw	$19, 172($sp)
	.loc	3 84 46
	add_s	$f9, $f14, $f17
	.loc	3 84 64
	mul_s	$f11, $19, $f8
	add_s	$f6, $8, $9
	add_s	$8, $f9, $f11
	add_s	$f8, $f6, $10
	.loc	3 85 37
	mul_s	$f7, $8, $f5
	.loc	3 60 18
	c_olt_s	$zero, $f7
	bc1f	.trax_main.185
	add_s	$f1, $f8, $f7
.trax_main.180:
	.loc	3 44 21
	and_m	$6, $f1, $f16
	lw	$f6, 168($sp)
	.loc	3 45 13
	c_olt_s	$6, $f6
	bc1f	.trax_main.182
	nop
.trax_main.181:
	lw	$f24, 152($sp)
	sw	$f6, 168($sp)
	add_s	$f1, $f1, $f24
	.loc	3 46 20
	j	.trax_main.193
	move	$f14, $f30
.trax_main.182:
	lw	$f19, 164($sp)
	.loc	3 47 13
	c_olt_s	$6, $f19
	bc1f	.trax_main.184
	sw	$f6, 168($sp)
.trax_main.183:
	lw	$f7, 160($sp)
	sw	$f19, 164($sp)
	mul_s	$6, $f1, $f7
	.loc	3 49 27
	and_m	$f1, $6, $f16
	move	$f14, $f30
	mul_s	$f1, $f1, $f14
	.loc	3 49 32
	add_s	$f0, $6, $f1
	lw	$f24, 156($sp)
	.loc	3 49 50
	j	.trax_main.193
	mul_s	$f1, $f0, $f24
.trax_main.184:
	move	$f14, $f30
	sw	$f19, 164($sp)
	mul_s	$f8, $6, $f14
	.loc	3 51 20
	j	.trax_main.193
	add_s	$f1, $f1, $f8
.trax_main.185:
	.loc	3 60 51
	c_olt_s	$f7, $zero
	bc1f	.trax_main.193
	move	$f14, $f30
.trax_main.186:
	.loc	3 54 71
	neg_s	$f17, $f1
	.loc	3 44 21
	and_m	$9, $f17, $f16
	lw	$f6, 168($sp)
	.loc	3 45 13
	c_olt_s	$9, $f6
	bc1f	.trax_main.188
	nop
.trax_main.187:
	lw	$f24, 152($sp)
	.loc	3 46 20
	j	.trax_main.191
	add_s	$f5, $f17, $f24
.trax_main.188:
	lw	$f19, 164($sp)
	.loc	3 47 13
	c_olt_s	$9, $f19
	bc1f	.trax_main.190.d
	mul_s	$9, $9, $f14
.trax_main.189:
	lw	$f7, 160($sp)
	mul_s	$9, $f17, $f7
	.loc	3 49 27
	and_m	$10, $9, $f16
	mul_s	$10, $10, $f14
	.loc	3 49 32
	add_s	$9, $9, $10
	lw	$f24, 156($sp)
	.loc	3 49 50
	j	.trax_main.191
	mul_s	$f5, $9, $f24
.trax_main.190:
	mul_s	$9, $9, $f14
.trax_main.190.d:
	.loc	3 51 20
	add_s	$f5, $f17, $9
.trax_main.191:
	.loc	3 54 71
	neg_s	$f1, $f5
.trax_main.193:
	add_s	$f19, $f12, $f15
	lw	$11, 40($sp)
	.loc	3 85 65
	mul_s	$f17, $8, $11
	add_s	$f19, $f19, $f18
	.loc	3 60 18
	c_olt_s	$zero, $f17
	bc1f	.trax_main.199
	add_s	$f12, $f19, $f17
.trax_main.194:
	.loc	3 44 21
	and_m	$f9, $f12, $f16
	lw	$f6, 168($sp)
	.loc	3 45 13
	c_olt_s	$f9, $f6
	bc1f	.trax_main.196
	nop
.trax_main.195:
	lw	$f24, 152($sp)
	.loc	3 46 20
	j	.trax_main.207
	add_s	$f12, $f12, $f24
.trax_main.196:
	lw	$f19, 164($sp)
	.loc	3 47 13
	c_olt_s	$f9, $f19
	bc1f	.trax_main.198.d
	mul_s	$f19, $f9, $f14
.trax_main.197:
	lw	$f7, 160($sp)
	mul_s	$f9, $f12, $f7
	.loc	3 49 27
	and_m	$f12, $f9, $f16
	mul_s	$f12, $f12, $f14
	.loc	3 49 32
	add_s	$f11, $f9, $f12
	lw	$f24, 156($sp)
	.loc	3 49 50
	j	.trax_main.207
	mul_s	$f12, $f11, $f24
.trax_main.198:
	mul_s	$f19, $f9, $f14
.trax_main.198.d:
	.loc	3 51 20
	j	.trax_main.207
	add_s	$f12, $f12, $f19
.trax_main.199:
	.loc	3 60 51
	c_olt_s	$f17, $zero
	bc1f	.trax_main.207
	.loc	3 54 71
	neg_s	$9, $f12
.trax_main.200:
	.loc	3 44 21
	and_m	$10, $9, $f16
	lw	$f6, 168($sp)
	.loc	3 45 13
	c_olt_s	$10, $f6
	bc1f	.trax_main.202
	nop
.trax_main.201:
	lw	$f24, 152($sp)
	.loc	3 46 20
	j	.trax_main.205
	add_s	$9, $9, $f24
.trax_main.202:
	lw	$f19, 164($sp)
	.loc	3 47 13
	c_olt_s	$10, $f19
	bc1f	.trax_main.204.d
	mul_s	$10, $10, $f14
.trax_main.203:
	lw	$f7, 160($sp)
	mul_s	$9, $9, $f7
	.loc	3 49 27
	and_m	$10, $9, $f16
	mul_s	$10, $10, $f14
	.loc	3 49 32
	add_s	$9, $9, $10
	lw	$f24, 156($sp)
	.loc	3 49 50
	j	.trax_main.205
	mul_s	$9, $9, $f24
.trax_main.204:
	mul_s	$10, $10, $f14
.trax_main.204.d:
	.loc	3 51 20
	add_s	$9, $9, $10
.trax_main.205:
	.loc	3 54 71
	neg_s	$f12, $9
.trax_main.207:
	add_s	$9, $1, $2
	lw	$15, 44($sp)
	.loc	3 85 93
	mul_s	$8, $8, $15
	add_s	$9, $9, $7
	.loc	3 60 18
	c_olt_s	$zero, $8
	bc1f	.trax_main.213
	add_s	$f15, $9, $8
.trax_main.208:
	.loc	3 44 21
	and_m	$f19, $f15, $f16
	lw	$f6, 168($sp)
	.loc	3 45 13
	c_olt_s	$f19, $f6
	bc1f	.trax_main.210
	nop
.trax_main.209:
	lw	$f24, 152($sp)
	add_s	$f15, $f15, $f24
	.loc	3 46 20
	j	.trax_main.221
	lw	$f4, 264($sp)
.trax_main.210:
	lw	$8, 164($sp)
	.loc	3 47 13
	c_olt_s	$f19, $8
	bc1f	.trax_main.212.d
	mul_s	$8, $f19, $f14
.trax_main.211:
	lw	$f7, 160($sp)
	mul_s	$f19, $f15, $f7
	.loc	3 49 27
	and_m	$8, $f19, $f16
	mul_s	$8, $8, $f14
	.loc	3 49 32
	add_s	$8, $f19, $8
	lw	$f24, 156($sp)
	mul_s	$f15, $8, $f24
	.loc	3 49 50
	j	.trax_main.221
	lw	$f4, 264($sp)
.trax_main.212:
	mul_s	$8, $f19, $f14
.trax_main.212.d:
	.loc	3 51 20
	add_s	$f15, $f15, $8
	j	.trax_main.221
	lw	$f4, 264($sp)
.trax_main.213:
	.loc	3 60 51
	c_olt_s	$8, $zero
	bc1f	.trax_main.220
	.loc	3 54 71
	neg_s	$8, $f15
.trax_main.214:
	.loc	3 44 21
	and_m	$10, $8, $f16
	lw	$f6, 168($sp)
	.loc	3 45 13
	c_olt_s	$10, $f6
	bc1f	.trax_main.216
	nop
.trax_main.215:
	lw	$f24, 152($sp)
	.loc	3 46 20
	j	.trax_main.219
	add_s	$8, $8, $f24
.trax_main.216:
	lw	$f19, 164($sp)
	.loc	3 47 13
	c_olt_s	$10, $f19
	bc1f	.trax_main.218.d
	mul_s	$1, $10, $f14
.trax_main.217:
	lw	$f7, 160($sp)
	mul_s	$10, $8, $f7
	.loc	3 49 27
	and_m	$13, $10, $f16
	mul_s	$13, $13, $f14
	.loc	3 49 32
	add_s	$12, $10, $13
	lw	$f24, 156($sp)
	.loc	3 49 50
	j	.trax_main.219
	mul_s	$8, $12, $f24
.trax_main.218:
	mul_s	$1, $10, $f14
.trax_main.218.d:
	.loc	3 51 20
	add_s	$8, $8, $1
.trax_main.219:
	.loc	3 54 71
	neg_s	$f15, $8
	.loc	3 60 74
	j	.trax_main.221
	lw	$f4, 264($sp)
.trax_main.220:
	lw	$f4, 264($sp)
.trax_main.221:
	.loc	4 23 82
	sub_s	$8, $f4, $f1
	lw	$f7, 260($sp)
	sw	$f4, 264($sp)
	.loc	4 23 93
	sub_s	$9, $f7, $f12
	.loc	4 27 73
	mul_s	$11, $8, $8
	.loc	4 27 85
	mul_s	$12, $9, $9
	lw	$20, 256($sp)
	.loc	4 23 104
	sub_s	$10, $20, $f15
	.loc	4 27 85
	add_s	$11, $11, $12
	.loc	4 27 97
	mul_s	$12, $10, $10
	add_s	$12, $11, $12
	FPINVSQRT	$11, $12
	.loc	4 25 78
	mul_s	$1, $8, $11
	.loc	4 25 87
	mul_s	$6, $9, $11
	lw	$f5, 36($sp)
	.loc	4 27 73
	mul_s	$8, $f5, $1
	lw	$26, 40($sp)
	.loc	4 27 85
	mul_s	$9, $26, $6
	.loc	4 25 96
	mul_s	$f8, $10, $11
	.loc	4 27 85
	add_s	$8, $8, $9
	lw	$15, 44($sp)
	.loc	4 27 97
	mul_s	$9, $15, $f8
	add_s	$f17, $8, $9
	.loc	11 75 16
	c_ole_s	$f17, $zero
	bc1f	.trax_main.223
	.loc	10 58 18
	FPSQRT	$f31, $12
.trax_main.222:
	lw	$14, 244($sp)
	lw	$3, 228($sp)
	lw	$f9, 240($sp)
	lw	$f18, 132($sp)
	.loc	11 75 16
	j	.trax_main.327
	lw	$f29, 224($sp)
.trax_main.223:
	sw	$f17, 48($sp)
	.loc	6 94 22
	and_m	$f17, $1, $f16
	.loc	6 94 43
	and_m	$8, $6, $f16
	.loc	6 95 18
	c_ole_s	$8, $f17
	bc1f	.trax_main.228
	.loc	6 94 64
	and_m	$14, $f8, $f16
.trax_main.225:
	.loc	6 95 30
	c_ole_s	$14, $f17
	bc1f	.trax_main.228.d
	and_m	$25, $f8, $f16
.trax_main.226:
	lw	$9, 220($sp)
	j	.trax_main.229
	lw	$20, 132($sp)
.trax_main.228:
	and_m	$25, $f8, $f16
.trax_main.228.d:
	c_ole_s	$25, $8
	lw	$9, 220($sp)
	lw	$f24, 152($sp)
	move	$20, $9
	movt	$20, $f24, $fcc0
.trax_main.229:
	lw	$9, 220($sp)
	.loc	6 96 20
	bne	$20, $9, .trax_main.231.d
	addiu	$f18, $20, 1
.trax_main.230:
	lw	$9, 220($sp)
	j	.trax_main.232
	lw	$f18, 132($sp)
.trax_main.231:
	addiu	$f18, $20, 1
.trax_main.231.d:
	lw	$9, 220($sp)
.trax_main.232:
	lw	$9, 220($sp)
	.loc	6 97 20
	bne	$f18, $9, .trax_main.234
	nop
.trax_main.233:
	j	.trax_main.235
	lw	$13, 132($sp)
.trax_main.234:
	addiu	$13, $f18, 1
.trax_main.235:
	.loc	6 89 64
	beqz	$20, .trax_main.238
	move	$10, $1
.trax_main.237:
	xori	$f0, $20, 1
	move	$10, $f8
	movz	$10, $6, $f0
.trax_main.238:
	c_olt_s	$10, $zero
	move	$25, $f18
	movt	$25, $13, $fcc0
	beqz	$25, .trax_main.241
	move	$12, $1
.trax_main.240:
	xori	$f5, $25, 1
	move	$12, $f8
	movz	$12, $6, $f5
.trax_main.241:
	c_olt_s	$10, $zero
	movt	$13, $f18, $fcc0
	beqz	$13, .trax_main.244
	move	$14, $1
.trax_main.243:
	xori	$f11, $13, 1
	move	$14, $f8
	movz	$14, $6, $f11
.trax_main.244:
	beqz	$25, .trax_main.247
	move	$21, $f1
.trax_main.246:
	xori	$f18, $25, 1
	move	$21, $f15
	movz	$21, $f12, $f18
.trax_main.247:
	beqz	$13, .trax_main.250
	move	$22, $f1
.trax_main.249:
	xori	$f18, $13, 1
	move	$22, $f15
	movz	$22, $f12, $f18
.trax_main.250:
	beqz	$20, .trax_main.253
	move	$f4, $f1
.trax_main.252:
	xori	$f19, $20, 1
	move	$f4, $f15
	movz	$f4, $f12, $f19
.trax_main.253:
	.loc	8 31 26
	sub_s	$f19, $f1, $f1
	.loc	8 31 48
	sub_s	$11, $f12, $f12
	.loc	8 31 70
	sub_s	$9, $f15, $f15
	.loc	8 31 48
	add_s	$15, $f19, $11
	.loc	8 31 92
	sub_s	$11, $1, $1
	.loc	8 31 70
	add_s	$15, $15, $9
	.loc	8 31 114
	sub_s	$9, $6, $6
	.loc	8 31 92
	add_s	$11, $15, $11
	.loc	8 31 136
	sub_s	$15, $f8, $f8
	.loc	8 31 114
	add_s	$9, $11, $9
	.loc	8 31 136
	add_s	$9, $9, $15
	.loc	8 32 17
	c_eq_s	$9, $zero
	bc1t	.trax_main.255.d
	.loc	8 32 48
	add_s	$f19, $f17, $8
.trax_main.254:
	.loc	8 32 17
	j	.trax_main.256
	lw	$f17, 132($sp)
.trax_main.255:
	.loc	8 32 48
	add_s	$f19, $f17, $8
.trax_main.255.d:
	and_m	$8, $f8, $f16
	.loc	8 32 65
	add_s	$8, $f19, $8
	c_olt_s	$zero, $8
	lw	$f24, 152($sp)
	move	$f17, $f24
	movf	$f17, $zero, $fcc0
.trax_main.256:
	.loc	8 44 22
	bnez	$f17, .trax_main.258.d
	c_ole_s	$zero, $f31
.trax_main.257:
	j	.trax_main.259
	lw	$f19, 132($sp)
.trax_main.258:
	c_ole_s	$zero, $f31
.trax_main.258.d:
	lw	$f24, 152($sp)
	move	$f19, $f24
	movf	$f19, $zero, $fcc0
.trax_main.259:
	.loc	9 79 34
	bnez	$f19, .trax_main.261.d
	FPINV	$9, $f8
.trax_main.260:
	lw	$14, 244($sp)
	lw	$f9, 240($sp)
	lw	$f17, 132($sp)
	lw	$f18, 48($sp)
	j	.trax_main.326
	lw	$f26, 132($sp)
.trax_main.261:
	FPINV	$9, $f8
.trax_main.261.d:
	FPINV	$26, $6
	FPINV	$f8, $1
	c_olt_s	$9, $zero
	lw	$7, 96($sp)
	lw	$f26, 132($sp)
	move	$8, $f26
	movt	$8, $7, $fcc0
	c_olt_s	$26, $zero
	move	$5, $f26
	movt	$5, $7, $fcc0
	c_olt_s	$f8, $zero
	move	$6, $f26
	movt	$6, $7, $fcc0
	subu	$f27, $7, $6
	lw	$f17, 248($sp)
	sw	$f27, 232($sp)
	subu	$f27, $f17, $5
	lw	$11, 232($sp)
	lw	$15, 236($sp)
	.loc	8 71 75
	addu	$f17, $15, $11
	lw	$f18, 252($sp)
	subu	$4, $f18, $8
	lw	$11, 236($sp)
	.loc	8 72 79
	addu	$f18, $11, $f27
	.loc	8 71 75
	LOAD	$f17, $f17, 0
	.loc	8 71 29
	addu	$24, $11, $6
	.loc	8 73 79
	addu	$2, $11, $4
	.loc	8 72 79
	LOAD	$11, $f18, 0
	addu	$15, $15, $5
	.loc	8 71 29
	LOAD	$1, $24, 0
	.loc	8 73 79
	LOAD	$2, $2, 0
	lw	$24, 236($sp)
	addu	$3, $24, $8
	.loc	8 72 34
	LOAD	$24, $15, 1
	.loc	8 73 34
	LOAD	$15, $3, 2
	.loc	8 71 81
	sub_s	$7, $f17, $f1
	.loc	8 72 85
	sub_s	$3, $11, $f12
	.loc	8 71 35
	sub_s	$11, $1, $f1
	.loc	8 73 85
	sub_s	$2, $2, $f15
	.loc	8 71 92
	mul_s	$7, $7, $f8
	.loc	8 72 39
	sub_s	$24, $24, $f12
	.loc	8 72 96
	mul_s	$3, $3, $26
	.loc	8 73 39
	sub_s	$1, $15, $f15
	.loc	8 71 46
	mul_s	$15, $11, $f8
	.loc	8 73 96
	mul_s	$11, $2, $9
	mul_s	$2, $7, $f13
	.loc	8 72 50
	mul_s	$24, $24, $26
	mul_s	$3, $3, $f13
	.loc	8 73 50
	mul_s	$1, $1, $9
	FPMAX	$7, $15, $zero
	mul_s	$11, $11, $f13
	.loc	8 76 36
	FPMIN	$15, $2, $f31
	.loc	8 75 36
	FPMAX	$2, $24, $7
	.loc	8 76 36
	FPMIN	$24, $3, $15
	.loc	8 75 36
	FPMAX	$15, $1, $2
	.loc	8 76 36
	FPMIN	$11, $11, $24
	.loc	8 87 12
	c_ole_s	$15, $11
	bc1t	.trax_main.263.d
	.loc	5 10 25
	c_ole_s	$27, $15
.trax_main.262:
	lw	$14, 244($sp)
	lw	$f9, 240($sp)
	lw	$f17, 132($sp)
	lw	$f18, 48($sp)
	.loc	8 87 12
	j	.trax_main.326
	lw	$f26, 132($sp)
.trax_main.263:
	.loc	5 10 25
	c_ole_s	$27, $15
.trax_main.263.d:
	bc1f	.trax_main.265.d
	.loc	10 48 16
	div_s	$f18, $12, $10
.trax_main.264:
	lw	$14, 244($sp)
	lw	$f9, 240($sp)
	lw	$f17, 132($sp)
	lw	$f18, 48($sp)
	.loc	5 10 25
	j	.trax_main.326
	lw	$f26, 132($sp)
.trax_main.265:
	.loc	10 48 16
	div_s	$f18, $12, $10
.trax_main.265.d:
	div_s	$3, $14, $10
	FPINV	$2, $10
	.loc	9 89 39
	addiu	$24, $sp, 872
	lw	$f3, 132($sp)
	lw	$f17, 132($sp)
.trax_main.266:
	sll	$10, $f17, 3
	lw	$f17, 236($sp)
	.loc	9 82 30
	addu	$10, $f17, $10
	.loc	9 83 27
	LOAD	$f28, $10, 6
	.loc	9 85 21
	bgez	$f28, .trax_main.275
	LOAD	$f17, $10, 7
.trax_main.267:
	sll	$7, $f17, 3
	lw	$10, 236($sp)
	.loc	9 86 51
	addu	$15, $10, $7
	lw	$10, 232($sp)
	.loc	8 71 75
	addu	$f5, $15, $10
	.loc	8 72 79
	addu	$f9, $15, $f27
	.loc	8 71 75
	LOAD	$11, $f5, 0
	.loc	8 71 29
	addu	$12, $15, $6
	.loc	8 73 79
	addu	$14, $15, $4
	.loc	8 72 79
	LOAD	$10, $f9, 0
	addu	$f23, $15, $5
	.loc	8 71 29
	LOAD	$7, $12, 0
	.loc	8 73 79
	LOAD	$1, $14, 0
	LOAD	$f11, $f5, 8
	addu	$f6, $15, $8
	.loc	8 72 34
	LOAD	$f5, $f23, 1
	LOAD	$15, $f9, 8
	.loc	8 73 34
	LOAD	$f9, $f6, 2
	.loc	8 71 81
	sub_s	$f19, $11, $f1
	LOAD	$12, $12, 8
	LOAD	$14, $14, 8
	.loc	8 72 85
	sub_s	$fp, $10, $f12
	LOAD	$10, $f23, 9
	.loc	8 71 35
	sub_s	$f7, $7, $f1
	.loc	8 73 85
	sub_s	$18, $1, $f15
	.loc	8 71 92
	mul_s	$23, $f19, $f8
	LOAD	$11, $f6, 10
	sub_s	$7, $f11, $f1
	.loc	8 72 39
	sub_s	$f19, $f5, $f12
	.loc	8 72 96
	mul_s	$f5, $fp, $26
	sub_s	$1, $15, $f12
	.loc	8 73 39
	sub_s	$f9, $f9, $f15
	.loc	8 71 46
	mul_s	$f11, $f7, $f8
	.loc	8 73 96
	mul_s	$18, $18, $9
	mul_s	$23, $23, $f13
	sub_s	$15, $12, $f1
	sub_s	$14, $14, $f15
	mul_s	$f6, $7, $f8
	.loc	8 72 50
	mul_s	$12, $f19, $26
	mul_s	$f5, $f5, $f13
	sub_s	$7, $10, $f12
	mul_s	$1, $1, $26
	.loc	8 73 50
	mul_s	$10, $f9, $9
	FPMAX	$fp, $f11, $zero
	mul_s	$f9, $18, $f13
	.loc	8 76 36
	FPMIN	$18, $23, $f31
	sub_s	$f7, $11, $f15
	mul_s	$f11, $15, $f8
	mul_s	$f19, $14, $9
	mul_s	$11, $f6, $f13
	.loc	8 75 36
	FPMAX	$14, $12, $fp
	.loc	8 76 36
	FPMIN	$15, $f5, $18
	mul_s	$f5, $7, $26
	mul_s	$12, $1, $f13
	.loc	8 75 36
	FPMAX	$14, $10, $14
	.loc	8 76 36
	FPMIN	$15, $f9, $15
	mul_s	$f6, $f7, $9
	FPMAX	$f7, $f11, $zero
	mul_s	$10, $f19, $f13
	FPMIN	$1, $11, $f31
	c_ole_s	$14, $15
	FPMAX	$f9, $f5, $f7
	FPMIN	$15, $12, $1
	movf	$14, $27, $fcc0
	FPMAX	$f5, $f6, $f9
	FPMIN	$15, $10, $15
	c_ole_s	$f5, $15
	movf	$f5, $27, $fcc0
	.loc	9 88 17
	c_olt_s	$14, $27
	bc1f	.trax_main.271
	addiu	$7, $f17, 1
.trax_main.268:
	.loc	9 88 23
	c_olt_s	$f5, $27
	bc1f	.trax_main.274
	sll	$f2, $f3, 2
.trax_main.270:
	.loc	9 89 23
	addu	$f2, $24, $f2
	sw	$7, 0($f2)
	.loc	9 90 24
	j	.trax_main.266
	addiu	$f3, $f3, 1
.trax_main.271:
	.loc	9 93 23
	c_olt_s	$f5, $27
	bc1t	.trax_main.274.d
	c_olt_s	$14, $27
.trax_main.273:
	lw	$14, 244($sp)
	j	.trax_main.323
	lw	$f9, 240($sp)
.trax_main.274:
	c_olt_s	$14, $27
.trax_main.274.d:
	movt	$7, $f17, $fcc0
	.loc	9 94 24
	j	.trax_main.266
	move	$f17, $7
.trax_main.275:
	.loc	9 98 33
	blez	$f28, .trax_main.277
	nop
.trax_main.276:
	j	.trax_main.278
	lw	$7, 132($sp)
.trax_main.277:
	lw	$14, 244($sp)
	j	.trax_main.323
	lw	$f9, 240($sp)
.trax_main.278:
	.loc	6 184 34
	addu	$f6, $f17, $13
	.loc	6 184 50
	addu	$f7, $f17, $20
	.loc	6 184 18
	addu	$f5, $f17, $25
	.loc	6 187 43
	LOAD	$11, $f6, 6
	.loc	6 185 43
	LOAD	$10, $f6, 0
	.loc	6 186 63
	LOAD	$1, $f7, 3
	.loc	6 185 63
	LOAD	$15, $f7, 0
	.loc	6 187 63
	LOAD	$f9, $f7, 6
	.loc	6 186 43
	LOAD	$14, $f6, 3
	.loc	6 186 23
	LOAD	$12, $f5, 3
	.loc	6 185 23
	LOAD	$18, $f5, 0
	.loc	6 187 23
	LOAD	$23, $f5, 6
	.loc	6 191 54
	sub_s	$f5, $11, $10
	.loc	6 191 102
	sub_s	$f11, $1, $15
	.loc	6 191 65
	sub_s	$fp, $f9, $15
	.loc	6 191 91
	sub_s	$f6, $14, $10
	.loc	6 191 80
	sub_s	$f7, $12, $18
	.loc	6 191 43
	sub_s	$f19, $23, $18
	.loc	4 31 21
	mul_s	$f0, $f5, $f11
	.loc	4 31 33
	mul_s	$f2, $fp, $f6
	.loc	4 31 44
	mul_s	$19, $fp, $f7
	.loc	4 31 56
	mul_s	$f11, $f19, $f11
	.loc	4 31 33
	sub_s	$f0, $f0, $f2
	.loc	4 31 56
	sub_s	$f2, $19, $f11
	.loc	4 31 67
	mul_s	$f11, $f19, $f6
	.loc	4 31 79
	mul_s	$f5, $f5, $f7
	.loc	4 27 73
	mul_s	$f19, $f0, $f0
	.loc	4 27 85
	mul_s	$f0, $f2, $f2
	.loc	4 31 79
	sub_s	$f2, $f11, $f5
	.loc	4 27 85
	add_s	$f11, $f19, $f0
	.loc	4 27 97
	mul_s	$f19, $f2, $f2
	add_s	$f19, $f11, $f19
	.loc	6 192 29
	c_eq_s	$f19, $zero
	bc1f	.trax_main.280.d
	.loc	6 197 58
	sub_s	$f23, $f9, $f4
.trax_main.279:
	lw	$14, 244($sp)
	.loc	6 192 29
	j	.trax_main.320
	lw	$f9, 240($sp)
.trax_main.280:
	.loc	6 197 58
	sub_s	$f23, $f9, $f4
.trax_main.280.d:
	.loc	6 196 58
	sub_s	$f26, $1, $f4
	.loc	6 197 22
	sub_s	$f19, $23, $21
	.loc	6 200 29
	mul_s	$1, $f18, $f23
	.loc	6 196 40
	sub_s	$f11, $14, $22
	.loc	6 199 51
	mul_s	$14, $3, $f26
	.loc	6 197 40
	sub_s	$11, $11, $22
	.loc	6 200 51
	mul_s	$f5, $3, $f23
	.loc	6 196 22
	sub_s	$f6, $12, $21
	.loc	6 199 29
	mul_s	$f0, $f18, $f26
	.loc	6 200 29
	sub_s	$12, $f19, $1
	.loc	6 199 51
	sub_s	$14, $f11, $14
	.loc	6 200 51
	sub_s	$f9, $11, $f5
	.loc	6 199 29
	sub_s	$f29, $f6, $f0
	.loc	6 143 19
	mul_s	$23, $12, $14
	.loc	6 143 27
	mul_s	$11, $f9, $f29
	sub_s	$1, $23, $11
	.loc	6 144 23
	c_eq_s	$1, $zero
	bc1f	.trax_main.283.d
	.loc	6 195 58
	sub_s	$f30, $15, $f4
.trax_main.282:
	.loc	6 133 26
	mul_s	$f19, $f10, $12
	.loc	6 133 44
	mul_s	$f5, $f10, $14
	.loc	6 133 26
	mul_s	$f6, $f10, $f9
	.loc	6 133 44
	mul_s	$f11, $f10, $f29
	.loc	6 134 27
	sub_s	$1, $f19, $12
	.loc	6 134 47
	sub_s	$f0, $f5, $14
	.loc	6 134 27
	sub_s	$f2, $f6, $f9
	.loc	6 134 47
	sub_s	$fp, $f11, $f29
	.loc	6 134 27
	sub_s	$1, $f19, $1
	.loc	6 134 47
	sub_s	$f7, $f5, $f0
	.loc	6 134 27
	sub_s	$f5, $f6, $f2
	.loc	6 134 47
	sub_s	$f11, $f11, $fp
	.loc	6 135 20
	sub_s	$fp, $12, $1
	.loc	6 136 34
	mul_s	$f0, $1, $f7
	.loc	6 135 20
	sub_s	$f30, $f9, $f5
	.loc	6 136 34
	mul_s	$f24, $f5, $f11
	.loc	6 135 33
	sub_s	$f6, $14, $f7
	.loc	6 136 34
	sub_s	$23, $23, $f0
	.loc	6 136 45
	mul_s	$f0, $fp, $f7
	.loc	6 135 33
	sub_s	$f19, $f29, $f11
	.loc	6 136 34
	sub_s	$f2, $11, $f24
	.loc	6 136 45
	mul_s	$f7, $f30, $f11
	sub_s	$11, $23, $f0
	.loc	6 136 56
	mul_s	$f0, $1, $f6
	.loc	6 136 45
	sub_s	$1, $f2, $f7
	.loc	6 136 56
	mul_s	$f5, $f5, $f19
	.loc	6 136 17
	mul_s	$f2, $fp, $f6
	.loc	6 136 56
	sub_s	$11, $11, $f0
	.loc	6 136 17
	mul_s	$f19, $f30, $f19
	.loc	6 136 56
	sub_s	$1, $1, $f5
	sub_s	$11, $f2, $11
	sub_s	$f19, $f19, $1
	.loc	6 145 60
	sub_s	$1, $11, $f19
.trax_main.283:
	.loc	6 195 58
	sub_s	$f30, $15, $f4
.trax_main.283.d:
	.loc	6 195 22
	sub_s	$f19, $18, $21
	.loc	6 198 29
	mul_s	$11, $f18, $f30
	.loc	6 195 40
	sub_s	$10, $10, $22
	.loc	6 198 51
	mul_s	$15, $3, $f30
	.loc	6 198 29
	sub_s	$18, $f19, $11
	.loc	6 198 51
	sub_s	$23, $10, $15
	.loc	6 143 19
	mul_s	$15, $18, $f9
	.loc	6 143 27
	mul_s	$11, $23, $12
	sub_s	$10, $15, $11
	.loc	6 144 23
	c_eq_s	$10, $zero
	bc1f	.trax_main.286.d
	.loc	6 143 19
	mul_s	$f5, $f29, $23
.trax_main.285:
	.loc	6 133 26
	mul_s	$f19, $f10, $18
	mul_s	$f5, $f10, $f9
	mul_s	$f6, $f10, $23
	mul_s	$f7, $f10, $12
	.loc	6 134 27
	sub_s	$10, $f19, $18
	sub_s	$f0, $f5, $f9
	sub_s	$f11, $f6, $23
	sub_s	$f2, $f7, $12
	sub_s	$10, $f19, $10
	sub_s	$f19, $f5, $f0
	sub_s	$f5, $f6, $f11
	sub_s	$f7, $f7, $f2
	.loc	6 135 20
	sub_s	$fp, $18, $10
	.loc	6 136 34
	mul_s	$f0, $10, $f19
	.loc	6 135 20
	sub_s	$f11, $23, $f5
	.loc	6 136 34
	mul_s	$f24, $f5, $f7
	sub_s	$f6, $f9, $f19
	sub_s	$15, $15, $f0
	.loc	6 136 45
	mul_s	$f0, $fp, $f19
	sub_s	$f19, $12, $f7
	.loc	6 136 34
	sub_s	$f2, $11, $f24
	.loc	6 136 45
	mul_s	$f7, $f11, $f7
	sub_s	$11, $15, $f0
	.loc	6 136 56
	mul_s	$15, $10, $f6
	.loc	6 136 45
	sub_s	$10, $f2, $f7
	.loc	6 136 56
	mul_s	$f2, $f5, $f19
	.loc	6 136 17
	mul_s	$f0, $fp, $f6
	.loc	6 136 56
	sub_s	$11, $11, $15
	.loc	6 136 17
	mul_s	$f19, $f11, $f19
	.loc	6 136 56
	sub_s	$10, $10, $f2
	sub_s	$11, $f0, $11
	sub_s	$f19, $f19, $10
	.loc	6 145 60
	sub_s	$10, $11, $f19
.trax_main.286:
	.loc	6 143 19
	mul_s	$f5, $f29, $23
.trax_main.286.d:
	.loc	6 143 27
	mul_s	$11, $14, $18
	sub_s	$15, $f5, $11
	.loc	6 144 23
	c_eq_s	$15, $zero
	bc1f	.trax_main.289.d
	.loc	6 204 14
	c_olt_s	$1, $zero
.trax_main.288:
	mul_s	$15, $f10, $f29
	mul_s	$f6, $f10, $23
	mul_s	$f7, $f10, $14
	mul_s	$f11, $f10, $18
	sub_s	$f0, $15, $f29
	sub_s	$f2, $f6, $23
	sub_s	$f19, $f7, $14
	sub_s	$19, $f11, $18
	sub_s	$15, $15, $f0
	sub_s	$f24, $f6, $f2
	sub_s	$fp, $f7, $f19
	sub_s	$f19, $f11, $19
	sub_s	$f11, $f29, $15
	.loc	6 136 34
	mul_s	$f2, $15, $f24
	sub_s	$f6, $14, $fp
	mul_s	$f0, $fp, $f19
	sub_s	$f7, $23, $f24
	sub_s	$f2, $f5, $f2
	.loc	6 136 45
	mul_s	$f24, $f11, $f24
	sub_s	$f5, $18, $f19
	.loc	6 136 34
	sub_s	$f0, $11, $f0
	.loc	6 136 45
	mul_s	$f19, $f6, $f19
	sub_s	$11, $f2, $f24
	.loc	6 136 56
	mul_s	$15, $15, $f7
	.loc	6 136 45
	sub_s	$f19, $f0, $f19
	.loc	6 136 56
	mul_s	$f2, $fp, $f5
	.loc	6 136 17
	mul_s	$f0, $f11, $f7
	.loc	6 136 56
	sub_s	$11, $11, $15
	.loc	6 136 17
	mul_s	$15, $f6, $f5
	.loc	6 136 56
	sub_s	$f2, $f19, $f2
	sub_s	$f19, $f0, $11
	sub_s	$11, $15, $f2
	.loc	6 145 60
	sub_s	$15, $f19, $11
.trax_main.289:
	.loc	6 204 14
	c_olt_s	$1, $zero
.trax_main.289.d:
	bc1t	.trax_main.296.d
	.loc	6 204 52
	c_olt_s	$zero, $1
.trax_main.291:
	.loc	6 204 26
	c_olt_s	$10, $zero
	bc1t	.trax_main.296.d
	.loc	6 204 52
	c_olt_s	$zero, $1
.trax_main.293:
	.loc	6 204 38
	c_olt_s	$15, $zero
	bc1f	.trax_main.303.d
	.loc	6 206 21
	add_s	$11, $1, $10
.trax_main.296:
	.loc	6 204 52
	c_olt_s	$zero, $1
.trax_main.296.d:
	bc1f	.trax_main.298.d
	.loc	6 204 64
	c_olt_s	$zero, $10
.trax_main.297:
	lw	$14, 244($sp)
	.loc	6 204 52
	j	.trax_main.320
	lw	$f9, 240($sp)
.trax_main.298:
	.loc	6 204 64
	c_olt_s	$zero, $10
.trax_main.298.d:
	bc1f	.trax_main.300.d
	.loc	6 204 76
	c_olt_s	$zero, $15
.trax_main.299:
	lw	$14, 244($sp)
	.loc	6 204 64
	j	.trax_main.320
	lw	$f9, 240($sp)
.trax_main.300:
	.loc	6 204 76
	c_olt_s	$zero, $15
.trax_main.300.d:
	bc1f	.trax_main.303.d
	.loc	6 206 21
	add_s	$11, $1, $10
.trax_main.301:
	lw	$14, 244($sp)
	.loc	6 204 76
	j	.trax_main.320
	lw	$f9, 240($sp)
.trax_main.303:
	.loc	6 206 21
	add_s	$11, $1, $10
.trax_main.303.d:
	.loc	6 206 25
	add_s	$11, $11, $15
	.loc	6 207 17
	and_m	$f0, $11, $f16
	.loc	6 207 24
	c_olt_s	$zero, $f0
	bc1t	.trax_main.305.d
	mul_s	$f0, $2, $f30
.trax_main.304:
	lw	$14, 244($sp)
	j	.trax_main.320
	lw	$f9, 240($sp)
.trax_main.305:
	mul_s	$f0, $2, $f30
.trax_main.305.d:
	mul_s	$f2, $2, $f26
	mul_s	$f0, $1, $f0
	mul_s	$f2, $10, $f2
	mul_s	$f5, $2, $f23
	add_s	$f0, $f0, $f2
	mul_s	$f2, $15, $f5
	.loc	6 211 22
	c_olt_s	$11, $zero
	bc1f	.trax_main.308
	add_s	$f5, $f0, $f2
.trax_main.306:
	.loc	6 211 30
	neg_s	$f5, $f5
.trax_main.308:
	.loc	6 212 22
	c_olt_s	$11, $zero
	bc1f	.trax_main.311
	move	$f2, $11
.trax_main.310:
	.loc	6 212 30
	neg_s	$f2, $11
.trax_main.311:
	mul_s	$f0, $zero, $f2
	.loc	6 213 23
	c_olt_s	$f0, $f5
	bc1t	.trax_main.313.d
	.loc	6 213 42
	mul_s	$f0, $f31, $f2
.trax_main.312:
	lw	$14, 244($sp)
	.loc	6 213 23
	j	.trax_main.320
	lw	$f9, 240($sp)
.trax_main.313:
	.loc	6 213 42
	mul_s	$f0, $f31, $f2
.trax_main.313.d:
	c_ole_s	$f5, $f0
	bc1t	.trax_main.315.d
	mul_s	$f30, $2, $f30
.trax_main.314:
	lw	$14, 244($sp)
	j	.trax_main.320
	lw	$f9, 240($sp)
.trax_main.315:
	mul_s	$f30, $2, $f30
.trax_main.315.d:
	mul_s	$f26, $2, $f26
	mul_s	$f23, $2, $f23
	.loc	6 219 38
	and_m	$f0, $f30, $f16
	.loc	6 219 49
	and_m	$f5, $f26, $f16
	.loc	6 221 38
	and_m	$f2, $23, $f16
	.loc	6 221 49
	and_m	$14, $14, $f16
	.loc	6 219 49
	FPMAX	$f0, $f0, $f5
	.loc	6 219 61
	and_m	$f5, $f23, $f16
	.loc	6 221 49
	FPMAX	$14, $f2, $14
	.loc	6 221 61
	and_m	$f2, $f9, $f16
	.loc	6 219 61
	FPMAX	$f9, $f0, $f5
	.loc	6 220 38
	and_m	$f0, $18, $f16
	.loc	6 220 49
	and_m	$f6, $f29, $f16
	.loc	6 221 61
	FPMAX	$f5, $14, $f2
	.loc	6 220 49
	FPMAX	$14, $f0, $f6
	.loc	6 220 61
	and_m	$12, $12, $f16
	.loc	6 224 49
	add_s	$f2, $f5, $f9
	.loc	6 220 61
	FPMAX	$12, $14, $12
	lw	$14, 244($sp)
	mul_s	$f0, $14, $12
	mul_s	$f2, $17, $f2
	.loc	6 223 49
	add_s	$f6, $12, $f9
	FPINV	$11, $11
	.loc	6 225 56
	mul_s	$f0, $f0, $f5
	.loc	6 225 75
	mul_s	$12, $f2, $12
	mul_s	$f2, $17, $f6
	add_s	$12, $f0, $12
	.loc	6 225 94
	mul_s	$f0, $f2, $f5
	.loc	6 226 37
	and_m	$f2, $1, $f16
	.loc	6 226 47
	and_m	$f5, $10, $f16
	FPMAX	$f2, $f2, $f5
	.loc	6 226 58
	and_m	$f5, $15, $f16
	.loc	6 225 94
	add_s	$f0, $12, $f0
	.loc	6 226 58
	FPMAX	$12, $f2, $f5
	mul_s	$f2, $16, $12
	lw	$f19, 144($sp)
	mul_s	$f5, $f19, $f0
	.loc	6 227 55
	mul_s	$f0, $f2, $f9
	.loc	6 227 74
	mul_s	$f2, $f5, $f9
	mul_s	$f5, $16, $f9
	mul_s	$1, $1, $f30
	mul_s	$f6, $10, $f26
	add_s	$10, $f0, $f2
	.loc	6 227 93
	mul_s	$f0, $f5, $12
	add_s	$12, $1, $f6
	mul_s	$15, $15, $f23
	add_s	$1, $10, $f0
	add_s	$10, $12, $15
	lw	$f9, 240($sp)
	mul_s	$12, $f9, $1
	.loc	6 227 108
	and_m	$15, $11, $f16
	.loc	6 216 26
	mul_s	$10, $10, $11
	.loc	6 227 108
	mul_s	$11, $12, $15
	.loc	6 228 19
	c_olt_s	$11, $10
	bc1f	.trax_main.320
	.loc	5 10 25
	c_olt_s	$10, $27
.trax_main.317:
	bc1f	.trax_main.320.d
	addiu	$7, $7, 1
.trax_main.318:
	lw	$f17, 152($sp)
	lw	$f18, 48($sp)
	j	.trax_main.326
	lw	$f26, 132($sp)
.trax_main.320:
	addiu	$7, $7, 1
.trax_main.320.d:
	.loc	9 98 33
	beq	$7, $f28, .trax_main.323
	addiu	$f17, $f17, 11
.trax_main.321:
	sw	$f9, 240($sp)
	j	.trax_main.278
	sw	$14, 244($sp)
.trax_main.323:
	.loc	9 103 19
	bnez	$f3, .trax_main.325.d
	sll	$11, $f3, 2
.trax_main.324:
	lw	$f17, 132($sp)
	lw	$f18, 48($sp)
	j	.trax_main.326
	lw	$f26, 132($sp)
.trax_main.325:
	sll	$11, $f3, 2
.trax_main.325.d:
	addu	$11, $24, $11
	.loc	9 105 22
	lw	$f17, -4($11)
	addiu	$f3, $f3, -1
	sw	$f9, 240($sp)
	j	.trax_main.266
	sw	$14, 244($sp)
.trax_main.326:
	lw	$f26, 132($sp)
	movn	$f18, $f26, $f17
	lw	$3, 228($sp)
	lw	$f29, 224($sp)
.trax_main.327:
	lw	$3, 228($sp)
	lw	$f29, 224($sp)
	.loc	6 95 18
	c_ole_s	$f29, $3
	bc1f	.trax_main.332
	and_m	$8, $f25, $f16
.trax_main.329:
	lw	$7, 228($sp)
	.loc	6 95 30
	c_ole_s	$8, $7
	bc1f	.trax_main.332.d
	and_m	$8, $f25, $f16
.trax_main.330:
	lw	$9, 132($sp)
	j	.trax_main.333
	lw	$1, 220($sp)
.trax_main.332:
	and_m	$8, $f25, $f16
.trax_main.332.d:
	lw	$f29, 224($sp)
	c_ole_s	$8, $f29
	lw	$1, 220($sp)
	lw	$f24, 152($sp)
	move	$9, $1
	movt	$9, $f24, $fcc0
.trax_main.333:
	lw	$1, 220($sp)
	.loc	6 96 20
	bne	$9, $1, .trax_main.335.d
	addiu	$12, $9, 1
.trax_main.334:
	lw	$12, 132($sp)
	j	.trax_main.336
	lw	$1, 220($sp)
.trax_main.335:
	addiu	$12, $9, 1
.trax_main.335.d:
	lw	$1, 220($sp)
.trax_main.336:
	lw	$1, 220($sp)
	.loc	6 97 20
	bne	$12, $1, .trax_main.338
	nop
.trax_main.337:
	j	.trax_main.339
	lw	$10, 132($sp)
.trax_main.338:
	addiu	$10, $12, 1
.trax_main.339:
	.loc	6 89 64
	bnez	$9, .trax_main.341.d
	xori	$13, $9, 1
.trax_main.340:
	j	.trax_main.342
	lw	$8, 52($sp)
.trax_main.341:
	xori	$13, $9, 1
.trax_main.341.d:
	lw	$f2, 12($sp)
	move	$8, $f25
	movz	$8, $f2, $13
.trax_main.342:
	c_olt_s	$8, $zero
	move	$11, $12
	movt	$11, $10, $fcc0
	bnez	$11, .trax_main.344.d
	xori	$25, $11, 1
.trax_main.343:
	j	.trax_main.345
	lw	$24, 52($sp)
.trax_main.344:
	xori	$25, $11, 1
.trax_main.344.d:
	lw	$f2, 12($sp)
	move	$24, $f25
	movz	$24, $f2, $25
.trax_main.345:
	c_olt_s	$8, $zero
	movt	$10, $12, $fcc0
	beqz	$10, .trax_main.348
	xori	$3, $10, 1
.trax_main.347:
	lw	$f2, 12($sp)
	movz	$f25, $f2, $3
	sw	$f25, 52($sp)
.trax_main.348:
	beqz	$11, .trax_main.351
	move	$f3, $f20
.trax_main.350:
	xori	$6, $11, 1
	move	$f3, $f22
	movz	$f3, $f21, $6
.trax_main.351:
	beqz	$10, .trax_main.354
	move	$f12, $f20
.trax_main.353:
	xori	$f1, $10, 1
	move	$f12, $f22
	movz	$f12, $f21, $f1
.trax_main.354:
	beqz	$9, .trax_main.357
	xori	$f4, $9, 1
.trax_main.356:
	movz	$f22, $f21, $f4
	move	$f20, $f22
.trax_main.357:
	.loc	10 48 16
	div_s	$f15, $24, $8
	lw	$f23, 52($sp)
	div_s	$f8, $f23, $8
	lw	$f31, 32($sp)
	.loc	6 184 50
	addu	$f17, $f31, $9
	.loc	6 187 63
	LOAD	$f6, $f17, 6
	.loc	6 186 63
	LOAD	$f5, $f17, 3
	.loc	6 184 18
	addu	$24, $f31, $11
	.loc	6 184 34
	addu	$26, $f31, $10
	.loc	6 187 23
	LOAD	$f11, $24, 6
	.loc	6 186 43
	LOAD	$f7, $26, 3
	.loc	6 187 43
	LOAD	$10, $26, 6
	.loc	6 186 23
	LOAD	$f4, $24, 3
	.loc	6 197 58
	sub_s	$9, $f6, $f20
	.loc	6 196 58
	sub_s	$12, $f5, $f20
	.loc	6 197 22
	sub_s	$f19, $f11, $f3
	.loc	6 196 40
	sub_s	$f11, $f7, $f12
	.loc	6 197 40
	sub_s	$11, $10, $f12
	.loc	6 200 29
	mul_s	$10, $f15, $9
	.loc	6 199 51
	mul_s	$13, $f8, $12
	.loc	6 200 51
	mul_s	$15, $f8, $9
	.loc	6 196 22
	sub_s	$25, $f4, $f3
	.loc	6 199 29
	mul_s	$1, $f15, $12
	.loc	6 200 29
	sub_s	$f4, $f19, $10
	.loc	6 199 51
	sub_s	$10, $f11, $13
	.loc	6 200 51
	sub_s	$15, $11, $15
	.loc	6 199 29
	sub_s	$25, $25, $1
	.loc	6 143 19
	mul_s	$11, $f4, $10
	.loc	6 143 27
	mul_s	$1, $15, $25
	sub_s	$13, $11, $1
	.loc	6 144 23
	c_eq_s	$13, $zero
	bc1f	.trax_main.360
	.loc	6 133 26
	mul_s	$f19, $f10, $f4
.trax_main.359:
	.loc	6 133 44
	mul_s	$2, $f10, $10
	.loc	6 133 26
	mul_s	$f5, $f10, $15
	.loc	6 133 44
	mul_s	$f6, $f10, $25
	.loc	6 134 27
	sub_s	$13, $f19, $f4
	.loc	6 134 47
	sub_s	$3, $2, $10
	.loc	6 134 27
	sub_s	$f11, $f5, $15
	.loc	6 134 47
	sub_s	$f7, $f6, $25
	.loc	6 134 27
	sub_s	$13, $f19, $13
	.loc	6 134 47
	sub_s	$4, $2, $3
	.loc	6 134 27
	sub_s	$f1, $f5, $f11
	.loc	6 134 47
	sub_s	$f7, $f6, $f7
	.loc	6 135 20
	sub_s	$2, $f4, $13
	.loc	6 136 34
	mul_s	$6, $13, $4
	.loc	6 135 20
	sub_s	$f11, $15, $f1
	.loc	6 136 34
	mul_s	$5, $f1, $f7
	.loc	6 135 33
	sub_s	$3, $10, $4
	.loc	6 136 34
	sub_s	$11, $11, $6
	.loc	6 136 45
	mul_s	$4, $2, $4
	.loc	6 135 33
	sub_s	$f19, $25, $f7
	.loc	6 136 34
	sub_s	$5, $1, $5
	.loc	6 136 45
	mul_s	$6, $f11, $f7
	sub_s	$11, $11, $4
	.loc	6 136 56
	mul_s	$1, $13, $3
	.loc	6 136 45
	sub_s	$13, $5, $6
	.loc	6 136 56
	mul_s	$4, $f1, $f19
	.loc	6 136 17
	mul_s	$2, $2, $3
	.loc	6 136 56
	sub_s	$11, $11, $1
	.loc	6 136 17
	mul_s	$f19, $f11, $f19
	.loc	6 136 56
	sub_s	$13, $13, $4
	sub_s	$11, $2, $11
	sub_s	$f19, $f19, $13
	.loc	6 145 60
	sub_s	$13, $11, $f19
.trax_main.360:
	.loc	6 185 63
	LOAD	$f19, $f17, 0
	.loc	6 185 23
	LOAD	$f17, $24, 0
	.loc	6 185 43
	LOAD	$f11, $26, 0
	.loc	6 195 58
	sub_s	$24, $f19, $f20
	.loc	6 195 22
	sub_s	$f17, $f17, $f3
	.loc	6 198 29
	mul_s	$f19, $f15, $24
	.loc	6 195 40
	sub_s	$f12, $f11, $f12
	.loc	6 198 51
	mul_s	$11, $f8, $24
	.loc	6 198 29
	sub_s	$f15, $f17, $f19
	.loc	6 198 51
	sub_s	$1, $f12, $11
	.loc	6 143 19
	mul_s	$f8, $f15, $15
	.loc	6 143 27
	mul_s	$2, $1, $f4
	sub_s	$26, $f8, $2
	.loc	6 144 23
	c_eq_s	$26, $zero
	bc1f	.trax_main.363
	.loc	6 133 26
	mul_s	$f19, $f10, $f15
.trax_main.362:
	mul_s	$11, $f10, $15
	mul_s	$f3, $f10, $1
	mul_s	$f5, $f10, $f4
	.loc	6 134 27
	sub_s	$26, $f19, $f15
	sub_s	$3, $11, $15
	sub_s	$f11, $f3, $1
	sub_s	$f7, $f5, $f4
	sub_s	$f17, $f19, $26
	sub_s	$26, $11, $3
	sub_s	$f1, $f3, $f11
	sub_s	$f6, $f5, $f7
	.loc	6 135 20
	sub_s	$11, $f15, $f17
	.loc	6 136 34
	mul_s	$3, $f17, $26
	.loc	6 135 20
	sub_s	$f11, $1, $f1
	.loc	6 136 34
	mul_s	$f19, $f1, $f6
	sub_s	$15, $15, $26
	sub_s	$3, $f8, $3
	.loc	6 136 45
	mul_s	$26, $11, $26
	sub_s	$f12, $f4, $f6
	.loc	6 136 34
	sub_s	$f19, $2, $f19
	.loc	6 136 45
	mul_s	$4, $f11, $f6
	sub_s	$26, $3, $26
	.loc	6 136 56
	mul_s	$2, $f17, $15
	.loc	6 136 45
	sub_s	$f17, $f19, $4
	.loc	6 136 56
	mul_s	$f19, $f1, $f12
	.loc	6 136 17
	mul_s	$11, $11, $15
	.loc	6 136 56
	sub_s	$15, $26, $2
	.loc	6 136 17
	mul_s	$26, $f11, $f12
	.loc	6 136 56
	sub_s	$f17, $f17, $f19
	sub_s	$f19, $11, $15
	sub_s	$f17, $26, $f17
	.loc	6 145 60
	sub_s	$26, $f19, $f17
.trax_main.363:
	.loc	6 143 19
	mul_s	$f8, $25, $1
	.loc	6 143 27
	mul_s	$2, $10, $f15
	sub_s	$f12, $f8, $2
	.loc	6 144 23
	c_eq_s	$f12, $zero
	bc1f	.trax_main.366.d
	.loc	6 204 14
	c_olt_s	$13, $zero
.trax_main.365:
	mul_s	$f19, $f10, $25
	mul_s	$11, $f10, $1
	mul_s	$f3, $f10, $10
	mul_s	$f1, $f10, $f15
	sub_s	$15, $f19, $25
	sub_s	$3, $11, $1
	sub_s	$f11, $f3, $10
	sub_s	$f5, $f1, $f15
	sub_s	$f17, $f19, $15
	sub_s	$15, $11, $3
	sub_s	$6, $f3, $f11
	sub_s	$f4, $f1, $f5
	sub_s	$11, $25, $f17
	.loc	6 136 34
	mul_s	$25, $f17, $15
	sub_s	$f6, $10, $6
	mul_s	$f11, $6, $f4
	sub_s	$10, $1, $15
	sub_s	$25, $f8, $25
	.loc	6 136 45
	mul_s	$15, $11, $15
	sub_s	$f8, $f15, $f4
	.loc	6 136 34
	sub_s	$f11, $2, $f11
	.loc	6 136 45
	mul_s	$f12, $f6, $f4
	sub_s	$15, $25, $15
	.loc	6 136 56
	mul_s	$25, $f17, $10
	.loc	6 136 45
	sub_s	$f11, $f11, $f12
	.loc	6 136 56
	mul_s	$f12, $6, $f8
	.loc	6 136 17
	mul_s	$10, $11, $10
	.loc	6 136 56
	sub_s	$11, $15, $25
	.loc	6 136 17
	mul_s	$f15, $f6, $f8
	.loc	6 136 56
	sub_s	$f17, $f11, $f12
	sub_s	$f12, $10, $11
	sub_s	$f15, $f15, $f17
	.loc	6 145 60
	sub_s	$f12, $f12, $f15
.trax_main.366:
	.loc	6 204 14
	c_olt_s	$13, $zero
.trax_main.366.d:
	bc1t	.trax_main.373.d
	.loc	6 204 52
	c_olt_s	$zero, $13
.trax_main.368:
	.loc	6 204 26
	c_olt_s	$26, $zero
	bc1t	.trax_main.373.d
	.loc	6 204 52
	c_olt_s	$zero, $13
.trax_main.370:
	.loc	6 204 38
	c_olt_s	$f12, $zero
	bc1f	.trax_main.380.d
	.loc	6 206 21
	add_s	$10, $13, $26
.trax_main.373:
	.loc	6 204 52
	c_olt_s	$zero, $13
.trax_main.373.d:
	bc1f	.trax_main.375.d
	.loc	6 204 64
	c_olt_s	$zero, $26
.trax_main.374:
	lw	$8, 132($sp)
	lw	$9, 132($sp)
	lw	$10, 132($sp)
	move	$11, $27
	.loc	6 204 52
	j	.trax_main.393
	lw	$f17, 216($sp)
.trax_main.375:
	.loc	6 204 64
	c_olt_s	$zero, $26
.trax_main.375.d:
	bc1f	.trax_main.377.d
	.loc	6 204 76
	c_olt_s	$zero, $f12
.trax_main.376:
	lw	$8, 132($sp)
	lw	$9, 132($sp)
	lw	$10, 132($sp)
	move	$11, $27
	.loc	6 204 64
	j	.trax_main.393
	lw	$f17, 216($sp)
.trax_main.377:
	.loc	6 204 76
	c_olt_s	$zero, $f12
.trax_main.377.d:
	bc1f	.trax_main.380.d
	.loc	6 206 21
	add_s	$10, $13, $26
.trax_main.378:
	lw	$8, 132($sp)
	lw	$9, 132($sp)
	lw	$10, 132($sp)
	move	$11, $27
	.loc	6 204 76
	j	.trax_main.393
	lw	$f17, 216($sp)
.trax_main.380:
	.loc	6 206 21
	add_s	$10, $13, $26
.trax_main.380.d:
	.loc	6 206 25
	add_s	$f3, $10, $f12
	.loc	6 207 17
	and_m	$10, $f3, $f16
	.loc	6 207 24
	c_olt_s	$zero, $10
	bc1t	.trax_main.382.d
	FPINV	$10, $8
.trax_main.381:
	lw	$8, 132($sp)
	lw	$9, 132($sp)
	lw	$10, 132($sp)
	move	$11, $27
	j	.trax_main.393
	lw	$f17, 216($sp)
.trax_main.382:
	FPINV	$10, $8
.trax_main.382.d:
	mul_s	$11, $10, $24
	mul_s	$15, $10, $12
	mul_s	$11, $13, $11
	mul_s	$15, $26, $15
	mul_s	$10, $10, $9
	add_s	$11, $11, $15
	mul_s	$10, $f12, $10
	.loc	6 211 22
	c_olt_s	$f3, $zero
	bc1f	.trax_main.385
	add_s	$f11, $11, $10
.trax_main.383:
	.loc	6 211 30
	neg_s	$f11, $f11
.trax_main.385:
	.loc	6 212 22
	c_olt_s	$f3, $zero
	bc1f	.trax_main.388
	move	$f19, $f3
.trax_main.387:
	.loc	6 212 30
	neg_s	$f19, $f3
.trax_main.388:
	mul_s	$10, $zero, $f19
	.loc	6 213 23
	c_olt_s	$10, $f11
	bc1t	.trax_main.390.d
	mul_s	$10, $27, $f19
.trax_main.389:
	lw	$8, 132($sp)
	lw	$9, 132($sp)
	lw	$10, 132($sp)
	move	$11, $27
	j	.trax_main.393
	lw	$f17, 216($sp)
.trax_main.390:
	mul_s	$10, $27, $f19
.trax_main.390.d:
	.loc	6 213 42
	c_ole_s	$f11, $10
	bc1t	.trax_main.392.d
	FPINV	$8, $8
.trax_main.391:
	lw	$8, 132($sp)
	lw	$9, 132($sp)
	lw	$10, 132($sp)
	move	$11, $27
	j	.trax_main.393
	lw	$f17, 216($sp)
.trax_main.392:
	FPINV	$8, $8
.trax_main.392.d:
	FPINV	$10, $f3
	mul_s	$11, $8, $24
	mul_s	$12, $8, $12
	mul_s	$11, $13, $11
	mul_s	$12, $26, $12
	mul_s	$8, $8, $9
	add_s	$9, $11, $12
	mul_s	$11, $f12, $8
	.loc	6 232 16
	mul_s	$8, $13, $10
	add_s	$11, $9, $11
	.loc	6 233 16
	mul_s	$9, $26, $10
	.loc	6 216 26
	mul_s	$11, $11, $10
	.loc	6 234 16
	mul_s	$10, $f12, $10
	lw	$f17, 216($sp)
.trax_main.393:
	lw	$f17, 216($sp)
	.loc	4 25 78
	mul_s	$f3, $f17, $8
	lw	$3, 212($sp)
	mul_s	$f8, $3, $9
	lw	$f6, 204($sp)
	.loc	4 25 87
	mul_s	$13, $f6, $8
	lw	$5, 200($sp)
	mul_s	$15, $5, $9
	.loc	3 81 37
	and_m	$11, $f3, $f16
	.loc	3 81 51
	and_m	$12, $f8, $f16
	lw	$26, 208($sp)
	.loc	4 25 78
	mul_s	$f12, $26, $10
	.loc	3 82 37
	and_m	$25, $13, $f16
	.loc	3 82 51
	and_m	$26, $15, $f16
	lw	$4, 196($sp)
	.loc	4 25 87
	mul_s	$24, $4, $10
	lw	$f11, 188($sp)
	.loc	4 25 96
	mul_s	$8, $f11, $8
	lw	$f27, 184($sp)
	mul_s	$9, $f27, $9
	.loc	3 81 51
	add_s	$11, $11, $12
	.loc	3 82 51
	add_s	$12, $25, $26
	.loc	3 81 65
	and_m	$25, $f12, $f16
	.loc	3 82 65
	and_m	$26, $24, $f16
	.loc	3 83 37
	and_m	$1, $8, $f16
	.loc	3 83 51
	and_m	$2, $9, $f16
	lw	$3, 180($sp)
	.loc	4 25 96
	mul_s	$10, $3, $10
	.loc	3 81 65
	add_s	$25, $11, $25
	.loc	3 82 65
	add_s	$11, $12, $26
	.loc	3 83 51
	add_s	$12, $1, $2
	.loc	3 83 65
	and_m	$26, $10, $f16
	lw	$f23, 176($sp)
	mul_s	$25, $f23, $25
	mul_s	$11, $f23, $11
	add_s	$26, $12, $26
	lw	$2, 136($sp)
	.loc	3 84 28
	mul_s	$12, $2, $25
	lw	$6, 192($sp)
	.loc	3 84 46
	mul_s	$11, $6, $11
	mul_s	$25, $f23, $26
	add_s	$11, $12, $11
	lw	$19, 172($sp)
	.loc	3 84 64
	mul_s	$12, $19, $25
	add_s	$25, $f3, $f8
	add_s	$12, $11, $12
	add_s	$25, $25, $f12
	lw	$f5, 36($sp)
	.loc	3 85 37
	mul_s	$11, $12, $f5
	.loc	3 60 18
	c_olt_s	$zero, $11
	bc1f	.trax_main.399
	add_s	$f20, $25, $11
.trax_main.394:
	.loc	3 44 21
	and_m	$11, $f20, $f16
	lw	$f6, 168($sp)
	.loc	3 45 13
	c_olt_s	$11, $f6
	bc1f	.trax_main.396
	nop
.trax_main.395:
	lw	$f24, 152($sp)
	.loc	3 46 20
	j	.trax_main.407
	add_s	$f20, $f20, $f24
.trax_main.396:
	lw	$f19, 164($sp)
	.loc	3 47 13
	c_olt_s	$11, $f19
	bc1f	.trax_main.398.d
	mul_s	$11, $11, $f14
.trax_main.397:
	lw	$f7, 160($sp)
	mul_s	$11, $f20, $f7
	.loc	3 49 27
	and_m	$25, $11, $f16
	mul_s	$25, $25, $f14
	.loc	3 49 32
	add_s	$11, $11, $25
	lw	$f24, 156($sp)
	.loc	3 49 50
	j	.trax_main.407
	mul_s	$f20, $11, $f24
.trax_main.398:
	mul_s	$11, $11, $f14
.trax_main.398.d:
	.loc	3 51 20
	j	.trax_main.407
	add_s	$f20, $f20, $11
.trax_main.399:
	.loc	3 60 51
	c_olt_s	$11, $zero
	bc1f	.trax_main.407
	.loc	3 54 71
	neg_s	$11, $f20
.trax_main.400:
	.loc	3 44 21
	and_m	$25, $11, $f16
	lw	$f6, 168($sp)
	.loc	3 45 13
	c_olt_s	$25, $f6
	bc1f	.trax_main.402
	nop
.trax_main.401:
	lw	$f24, 152($sp)
	.loc	3 46 20
	j	.trax_main.405
	add_s	$11, $11, $f24
.trax_main.402:
	lw	$f19, 164($sp)
	.loc	3 47 13
	c_olt_s	$25, $f19
	bc1f	.trax_main.404.d
	mul_s	$6, $25, $f14
.trax_main.403:
	lw	$f7, 160($sp)
	mul_s	$25, $11, $f7
	.loc	3 49 27
	and_m	$26, $25, $f16
	mul_s	$26, $26, $f14
	.loc	3 49 32
	add_s	$25, $25, $26
	lw	$f24, 156($sp)
	.loc	3 49 50
	j	.trax_main.405
	mul_s	$11, $25, $f24
.trax_main.404:
	mul_s	$6, $25, $f14
.trax_main.404.d:
	.loc	3 51 20
	add_s	$11, $11, $6
.trax_main.405:
	.loc	3 54 71
	neg_s	$f20, $11
.trax_main.407:
	add_s	$13, $13, $15
	lw	$11, 40($sp)
	.loc	3 85 65
	mul_s	$11, $12, $11
	add_s	$13, $13, $24
	.loc	3 60 18
	c_olt_s	$zero, $11
	bc1f	.trax_main.413
	add_s	$f21, $13, $11
.trax_main.408:
	.loc	3 44 21
	and_m	$11, $f21, $f16
	lw	$f6, 168($sp)
	.loc	3 45 13
	c_olt_s	$11, $f6
	bc1f	.trax_main.410
	nop
.trax_main.409:
	lw	$f24, 152($sp)
	.loc	3 46 20
	j	.trax_main.421
	add_s	$f21, $f21, $f24
.trax_main.410:
	lw	$f19, 164($sp)
	.loc	3 47 13
	c_olt_s	$11, $f19
	bc1f	.trax_main.412.d
	mul_s	$11, $11, $f14
.trax_main.411:
	lw	$f7, 160($sp)
	mul_s	$11, $f21, $f7
	.loc	3 49 27
	and_m	$13, $11, $f16
	mul_s	$13, $13, $f14
	.loc	3 49 32
	add_s	$11, $11, $13
	lw	$f24, 156($sp)
	.loc	3 49 50
	j	.trax_main.421
	mul_s	$f21, $11, $f24
.trax_main.412:
	mul_s	$11, $11, $f14
.trax_main.412.d:
	.loc	3 51 20
	j	.trax_main.421
	add_s	$f21, $f21, $11
.trax_main.413:
	.loc	3 60 51
	c_olt_s	$11, $zero
	bc1f	.trax_main.421
	.loc	3 54 71
	neg_s	$25, $f21
.trax_main.414:
	.loc	3 44 21
	and_m	$7, $25, $f16
	lw	$f6, 168($sp)
	.loc	3 45 13
	c_olt_s	$7, $f6
	bc1f	.trax_main.416
	nop
.trax_main.415:
	lw	$f24, 152($sp)
	.loc	3 46 20
	j	.trax_main.419
	add_s	$f17, $25, $f24
.trax_main.416:
	lw	$f19, 164($sp)
	.loc	3 47 13
	c_olt_s	$7, $f19
	bc1f	.trax_main.418.d
	mul_s	$f11, $7, $f14
.trax_main.417:
	lw	$f7, 160($sp)
	mul_s	$7, $25, $f7
	.loc	3 49 27
	and_m	$f2, $7, $f16
	mul_s	$f2, $f2, $f14
	.loc	3 49 32
	add_s	$f1, $7, $f2
	lw	$f24, 156($sp)
	.loc	3 49 50
	j	.trax_main.419
	mul_s	$f17, $f1, $f24
.trax_main.418:
	mul_s	$f11, $7, $f14
.trax_main.418.d:
	.loc	3 51 20
	add_s	$f17, $25, $f11
.trax_main.419:
	.loc	3 54 71
	neg_s	$f21, $f17
.trax_main.421:
	add_s	$26, $8, $9
	lw	$15, 44($sp)
	.loc	3 85 93
	mul_s	$25, $12, $15
	add_s	$1, $26, $10
	.loc	3 60 18
	c_olt_s	$zero, $25
	bc1f	.trax_main.427
	add_s	$f22, $1, $25
.trax_main.422:
	.loc	3 44 21
	and_m	$8, $f22, $f16
	lw	$f6, 168($sp)
	.loc	3 45 13
	c_olt_s	$8, $f6
	bc1f	.trax_main.424
	nop
.trax_main.423:
	lw	$f24, 152($sp)
	.loc	3 46 20
	j	.trax_main.435
	add_s	$f22, $f22, $f24
.trax_main.424:
	lw	$f19, 164($sp)
	.loc	3 47 13
	c_olt_s	$8, $f19
	bc1f	.trax_main.426.d
	mul_s	$25, $8, $f14
.trax_main.425:
	lw	$f7, 160($sp)
	mul_s	$8, $f22, $f7
	.loc	3 49 27
	and_m	$9, $8, $f16
	mul_s	$9, $9, $f14
	.loc	3 49 32
	add_s	$8, $8, $9
	lw	$f24, 156($sp)
	.loc	3 49 50
	j	.trax_main.435
	mul_s	$f22, $8, $f24
.trax_main.426:
	mul_s	$25, $8, $f14
.trax_main.426.d:
	.loc	3 51 20
	j	.trax_main.435
	add_s	$f22, $f22, $25
.trax_main.427:
	.loc	3 60 51
	c_olt_s	$25, $zero
	bc1f	.trax_main.435
	.loc	3 54 71
	neg_s	$f0, $f22
.trax_main.428:
	.loc	3 44 21
	and_m	$f11, $f0, $f16
	lw	$f6, 168($sp)
	.loc	3 45 13
	c_olt_s	$f11, $f6
	bc1f	.trax_main.430
	nop
.trax_main.429:
	lw	$f24, 152($sp)
	.loc	3 46 20
	j	.trax_main.433
	add_s	$1, $f0, $f24
.trax_main.430:
	lw	$f19, 164($sp)
	.loc	3 47 13
	c_olt_s	$f11, $f19
	bc1f	.trax_main.432.d
	mul_s	$f19, $f11, $f14
.trax_main.431:
	lw	$f7, 160($sp)
	mul_s	$f11, $f0, $f7
	.loc	3 49 27
	and_m	$f12, $f11, $f16
	mul_s	$f12, $f12, $f14
	.loc	3 49 32
	add_s	$f11, $f11, $f12
	lw	$f24, 156($sp)
	.loc	3 49 50
	j	.trax_main.433
	mul_s	$1, $f11, $f24
.trax_main.432:
	mul_s	$f19, $f11, $f14
.trax_main.432.d:
	.loc	3 51 20
	add_s	$1, $f0, $f19
.trax_main.433:
	.loc	3 54 71
	neg_s	$f22, $1
.trax_main.435:
	lw	$f8, 56($sp)
.trax_main.436:
	sll	$7, $f8, 13
	.loc	7 36 15
	xor_m	$6, $f8, $7
	srl_m	$f0, $6, 17
	.loc	7 37 15
	xor_m	$6, $6, $f0
	sll	$f0, $6, 5
	.loc	7 38 15
	xor_m	$3, $6, $f0
	sll	$4, $3, 13
	.loc	7 36 15
	xor_m	$4, $3, $4
	srl_m	$5, $4, 17
	.loc	7 37 15
	xor_m	$4, $4, $5
	sll	$5, $4, 5
	.loc	7 38 15
	xor_m	$f8, $4, $5
	srl_m	$f6, $3, 8
	srl_m	$5, $f8, 8
	.loc	7 40 30
	cvt_s_w	$f7, $f6
	cvt_s_w	$5, $5
	lw	$7, 148($sp)
	mul_s	$f11, $f7, $7
	mul_s	$6, $5, $7
	lw	$f0, 144($sp)
	mul_s	$f11, $f0, $f11
	mul_s	$6, $f0, $6
	lw	$23, 88($sp)
	sub_s	$8, $f11, $23
	sub_s	$f17, $6, $23
	.loc	1 32 17
	mul_s	$7, $8, $8
	.loc	1 32 25
	mul_s	$f1, $f17, $f17
	add_s	$9, $7, $f1
	.loc	1 33 19
	c_ole_s	$23, $9
	bc1t	.trax_main.436
	nop
.trax_main.438:
	lw	$f12, 140($sp)
	c_olt_s	$f12, $2
	lw	$23, 88($sp)
	lw	$f26, 132($sp)
	move	$3, $f26
	movt	$3, $23, $fcc0
	move	$4, $23
	movt	$4, $f26, $fcc0
	lw	$15, 44($sp)
	.loc	4 31 21
	mul_s	$f5, $3, $15
	lw	$11, 40($sp)
	mul_s	$f7, $zero, $11
	lw	$f15, 36($sp)
	mul_s	$f2, $zero, $f15
	.loc	4 31 56
	mul_s	$f4, $4, $15
	.loc	4 31 33
	sub_s	$2, $f5, $f7
	.loc	4 31 56
	sub_s	$1, $f2, $f4
	.loc	4 31 67
	mul_s	$f0, $4, $11
	lw	$f5, 36($sp)
	.loc	4 31 79
	mul_s	$f2, $3, $f5
	.loc	4 27 73
	mul_s	$f6, $2, $2
	.loc	4 27 85
	mul_s	$f11, $1, $1
	.loc	4 31 79
	sub_s	$7, $f0, $f2
	.loc	4 27 85
	add_s	$f3, $f6, $f11
	.loc	4 27 97
	mul_s	$f5, $7, $7
	sub_s	$3, $23, $9
	add_s	$f5, $f3, $f5
	.loc	10 58 18
	FPSQRT	$10, $3
	FPINVSQRT	$f4, $f5
	.loc	6 70 54
	LOAD	$9, $f31, 10
	lw	$25, 28($sp)
	addiu	$25, $25, 1
	.loc	4 25 78
	mul_s	$11, $2, $f4
	.loc	4 25 96
	mul_s	$15, $7, $f4
	.loc	4 25 87
	mul_s	$24, $1, $f4
	lw	$12, 40($sp)
	.loc	4 31 21
	mul_s	$f7, $12, $15
	lw	$f11, 44($sp)
	.loc	4 31 33
	mul_s	$f11, $f11, $24
	lw	$f15, 44($sp)
	.loc	4 31 44
	mul_s	$f0, $f15, $11
	lw	$f5, 36($sp)
	.loc	4 31 56
	mul_s	$f2, $f5, $15
	.loc	4 31 33
	sub_s	$f11, $f7, $f11
	.loc	4 31 56
	sub_s	$f3, $f0, $f2
	.loc	4 31 67
	mul_s	$26, $f5, $24
	.loc	4 31 79
	mul_s	$1, $12, $11
	.loc	4 25 78
	mul_s	$f15, $11, $8
	mul_s	$f19, $f11, $f17
	.loc	4 25 87
	mul_s	$f5, $24, $8
	mul_s	$f7, $f3, $f17
	.loc	4 31 79
	sub_s	$3, $26, $1
	.loc	4 22 82
	add_s	$f15, $f15, $f19
	lw	$26, 36($sp)
	.loc	4 25 78
	mul_s	$f19, $26, $10
	.loc	4 22 93
	add_s	$f11, $f5, $f7
	lw	$11, 40($sp)
	.loc	4 25 87
	mul_s	$11, $11, $10
	.loc	4 25 96
	mul_s	$6, $15, $8
	mul_s	$f0, $3, $f17
	.loc	4 22 82
	add_s	$1, $f15, $f19
	.loc	4 22 93
	add_s	$2, $f11, $11
	.loc	4 22 104
	add_s	$7, $6, $f0
	lw	$15, 44($sp)
	.loc	4 25 96
	mul_s	$f1, $15, $10
	.loc	4 27 73
	mul_s	$f15, $1, $1
	.loc	4 27 85
	mul_s	$f17, $2, $2
	.loc	4 22 104
	add_s	$5, $7, $f1
	.loc	4 27 85
	add_s	$f2, $f15, $f17
	.loc	4 27 97
	mul_s	$f4, $5, $5
	lw	$f1, 128($sp)
	mul	$6, $9, $f1
	add_s	$f4, $f2, $f4
	lw	$4, 124($sp)
	.loc	3 28 90
	addu	$3, $4, $6
	FPINVSQRT	$f3, $f4
	.loc	4 53 63
	LOAD	$6, $3, 4
	.loc	4 53 79
	LOAD	$7, $3, 5
	.loc	4 53 95
	LOAD	$3, $3, 6
	lw	$22, 16($sp)
	.loc	4 24 82
	mul_s	$22, $22, $6
	lw	$21, 20($sp)
	.loc	4 24 93
	mul_s	$21, $21, $7
	lw	$9, 24($sp)
	.loc	4 24 104
	mul_s	$9, $9, $3
	.loc	4 25 78
	mul_s	$f4, $22, $f18
	.loc	4 25 87
	mul_s	$f2, $21, $f18
	.loc	4 25 96
	mul_s	$f0, $9, $f18
	lw	$f7, 60($sp)
	.loc	4 22 82
	add_s	$f7, $f7, $f4
	lw	$26, 64($sp)
	.loc	4 22 93
	add_s	$26, $26, $f2
	lw	$f11, 68($sp)
	.loc	4 22 104
	add_s	$f11, $f11, $f0
	.loc	4 25 78
	mul_s	$f23, $1, $f3
	sw	$f23, 52($sp)
	.loc	4 25 87
	mul_s	$f2, $2, $f3
	sw	$f2, 12($sp)
	lw	$8, 120($sp)
	.loc	1 64 43
	beq	$25, $8, .trax_main.440
	.loc	4 25 96
	mul_s	$f25, $5, $f3
.trax_main.439:
	lw	$f23, 52($sp)
	move	$f30, $f14
	sw	$22, 16($sp)
	sw	$21, 20($sp)
	sw	$9, 24($sp)
	sw	$25, 28($sp)
	sw	$f8, 56($sp)
	sw	$f7, 60($sp)
	sw	$26, 64($sp)
	sw	$f11, 68($sp)
	sw	$8, 120($sp)
	sw	$4, 124($sp)
	sw	$f1, 128($sp)
	sw	$f12, 140($sp)
	sw	$f9, 240($sp)
	.loc	1 64 43
	j	.trax_main.9
	sw	$14, 244($sp)
.trax_main.440:
	lw	$f4, 72($sp)
.trax_main.441:
	.loc	4 22 82
	add_s	$f4, $f4, $f7
	lw	$f28, 76($sp)
	.loc	4 22 93
	add_s	$f28, $f28, $26
	lw	$12, 80($sp)
	.loc	4 22 104
	add_s	$12, $12, $f11
	lw	$f27, 4($sp)
	addiu	$f27, $f27, 1
	lw	$f15, 8($sp)
	lw	$15, 104($sp)
	.loc	1 58 29
	beq	$f27, $15, .trax_main.443
	addiu	$f15, $f15, 6271
.trax_main.442:
	move	$f17, $f15
	move	$f30, $f14
	sw	$f27, 4($sp)
	sw	$f4, 72($sp)
	sw	$f28, 76($sp)
	sw	$12, 80($sp)
	sw	$8, 120($sp)
	sw	$4, 124($sp)
	sw	$f1, 128($sp)
	sw	$f12, 140($sp)
	sw	$f9, 240($sp)
	j	.trax_main.6
	sw	$14, 244($sp)
.trax_main.443:
	lw	$23, 100($sp)
.trax_main.444:
	FPINV	$10, $23
	lw	$7, 96($sp)
	lw	$f27, 0($sp)
	mul	$9, $f27, $7
	lw	$19, 92($sp)
	.loc	4 58 22
	addu	$9, $19, $9
	.loc	4 25 78
	mul_s	$13, $f4, $10
	.loc	4 25 87
	mul_s	$11, $f28, $10
	lw	$1, 88($sp)
	FPMIN	$13, $13, $1
	.loc	4 25 96
	mul_s	$10, $12, $10
	FPMAX	$12, $13, $zero
	lw	$5, 88($sp)
	FPMIN	$11, $11, $5
	.loc	4 59 20
	STORE	$9, $12, 0
	FPMAX	$11, $11, $zero
	lw	$f0, 88($sp)
	FPMIN	$10, $10, $f0
	.loc	4 60 20
	STORE	$9, $11, 1
	FPMAX	$10, $10, $zero
	.loc	4 61 20
	STORE	$9, $10, 2
	.loc	1 51 69
	ATOMIC_INC	$f27, $zero
	lw	$9, 84($sp)
	.loc	1 51 47
	slt	$10, $f27, $9
	beqz	$10, .trax_main.447
	sw	$f27, 0($sp)
.trax_main.445:
	lw	$26, 356($sp)
	lw	$f27, 0($sp)
	move	$f30, $f14
	sw	$9, 84($sp)
	sw	$19, 92($sp)
	sw	$23, 100($sp)
	sw	$8, 120($sp)
	sw	$4, 124($sp)
	sw	$f1, 128($sp)
	sw	$f12, 140($sp)
	sw	$f9, 240($sp)
	j	.trax_main.3
	sw	$14, 244($sp)
.trax_main.447:
	jr	$ra
	addiu	$sp, $sp, 1128
.TRaX_INIT:
