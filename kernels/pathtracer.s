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
	.file	6 "runtime/rng.h"
	.file	7 "runtime/triangle.h"
	.file	8 "runtime/box.h"
	.file	9 "runtime/bvh.h"
	.file	10 "runtime/fmath.h"
	.file	11 "runtime/scene.h"
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -1144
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
	LOAD	$2, $zero, 1
	.loc	2 85 48
	LOAD	$12, $zero, 4
	.loc	2 95 54
	LOAD	$25, $zero, 17
	sw	$25, 100($sp)
	.loc	2 96 52
	LOAD	$21, $zero, 16
	sw	$21, 116($sp)
	.loc	4 53 63
	LOAD	$10, $24, 0
	sw	$10, 288($sp)
	.loc	4 53 79
	LOAD	$13, $24, 1
	sw	$13, 292($sp)
	.loc	4 53 95
	LOAD	$f0, $24, 2
	sw	$f0, 296($sp)
	sw	$24, 360($sp)
	.loc	2 86 53
	LOAD	$f5, $zero, 2
	sw	$f5, 344($sp)
	.loc	2 87 53
	LOAD	$23, $zero, 5
	sw	$23, 328($sp)
	.loc	2 89 47
	LOAD	$15, $zero, 8
	.loc	4 53 63
	LOAD	$26, $9, 0
	sw	$26, 276($sp)
	.loc	4 53 79
	LOAD	$27, $9, 1
	sw	$27, 272($sp)
	.loc	4 53 95
	LOAD	$1, $9, 2
	sw	$1, 268($sp)
	.loc	2 90 53
	LOAD	$f1, $zero, 9
	sw	$f1, 120($sp)
	.loc	4 53 63
	LOAD	$27, $8, 0
	sw	$27, 112($sp)
	.loc	4 53 79
	LOAD	$f17, $8, 1
	sw	$f17, 108($sp)
	.loc	4 53 95
	LOAD	$f16, $8, 2
	sw	$f16, 104($sp)
	.loc	2 88 55
	LOAD	$f20, $zero, 7
	sw	$f20, 88($sp)
	.loc	1 51 47
	mul	$f5, $2, $12
	sw	$f5, 80($sp)
	sw	$2, 368($sp)
	LOADIMM	$16, 1065353216
	sw	$16, 84($sp)
	LOADIMM	$f3, 3
	sw	$f3, 92($sp)
	LOADIMM	$3, 2139095040
	LOADIMM	$f1, 25
	sw	$f1, 124($sp)
	LOADIMM	$f4, 0
	sw	$f4, 128($sp)
	LOADIMM	$10, 1056964608
	sw	$10, 136($sp)
	LOADIMM	$f8, 1073741824
	sw	$f8, 140($sp)
	LOADIMM	$f7, 864026624
	sw	$f7, 144($sp)
	LOADIMM	$f2, 1
	sw	$f2, 148($sp)
	LOADIMM	$f10, 528482304
	sw	$f10, 152($sp)
	LOADIMM	$8, 864026625
	sw	$8, 156($sp)
	.loc	3 49 27
	LOADIMM	$f9, 2147483647
	LOADIMM	$f11, 1602224128
	sw	$f11, 160($sp)
	.loc	3 47 13
	LOADIMM	$f12, 226492416
	sw	$f12, 164($sp)
	.loc	3 45 13
	LOADIMM	$5, 16777216
	sw	$5, 168($sp)
	LOADIMM	$f6, 887095302
	sw	$f6, 176($sp)
	LOADIMM	$f14, 1166018560
	LOADIMM	$f13, 2
	sw	$f13, 220($sp)
	LOADIMM	$f19, 1065353219
	LOADIMM	$19, 1077936128
	sw	$19, 252($sp)
	LOADIMM	$17, 876609538
	LOADIMM	$18, 882900995
	LOADIMM	$7, 872415233
	lw	$9, 0($sp)
	sw	$7, 256($sp)
	.loc	1 51 47
	slt	$8, $9, $f5
	LOADIMM	$20, 11
	.loc	1 50 41
	cvt_s_w	$9, $25
	sw	$9, 96($sp)
	LOADIMM	$f18, 4
	sw	$f18, 260($sp)
	LOADIMM	$21, 5
	sw	$21, 264($sp)
	LOADIMM	$fp, -2073254261
	sw	$fp, 352($sp)
	LOADIMM	$4, 2146121005
	sw	$4, 356($sp)
	LOADIMM	$f23, 9781
	.loc	1 51 47
	beqz	$8, .trax_main.339
	sw	$f23, 364($sp)
.trax_main.1:
	lw	$8, 0($sp)
	lw	$2, 368($sp)
.trax_main.3:
	.loc	1 52 23
	div	$zero, $8, $2
	lw	$f30, 360($sp)
	sw	$2, 368($sp)
	.loc	4 53 63
	LOAD	$f22, $f30, 12
	sw	$f22, 336($sp)
	LOAD	$f24, $f30, 15
	sw	$f24, 340($sp)
	LOAD	$f25, $f30, 18
	sw	$f25, 324($sp)
	.loc	4 53 79
	LOAD	$f26, $f30, 13
	sw	$f26, 316($sp)
	LOAD	$f27, $f30, 16
	sw	$f27, 320($sp)
	LOAD	$f28, $f30, 19
	sw	$f28, 312($sp)
	.loc	4 53 95
	LOAD	$4, $f30, 14
	sw	$4, 304($sp)
	LOAD	$f29, $f30, 17
	sw	$f29, 308($sp)
	LOAD	$f31, $f30, 20
	lw	$8, 0($sp)
	lw	$f23, 364($sp)
	sw	$f31, 300($sp)
	mul	$26, $8, $f23
	lw	$f2, 148($sp)
	sw	$26, 8($sp)
	.loc	5 27 14
	negu	$f0, $f2
	sw	$f0, 280($sp)
	.loc	1 52 23
	mfhi	$8
	.loc	1 52 39
	mflo	$9
	.loc	5 70 24
	cvt_s_w	$f20, $8
	sw	$f20, 348($sp)
	.loc	5 71 24
	cvt_s_w	$f21, $9
	lw	$25, 100($sp)
	.loc	1 58 29
	blez	$25, .trax_main.5
	sw	$f21, 332($sp)
.trax_main.4:
	lw	$26, 8($sp)
	lw	$at, 128($sp)
	sw	$at, 4($sp)
	sw	$at, 68($sp)
	sw	$at, 72($sp)
	j	.trax_main.6
	sw	$at, 76($sp)
.trax_main.5:
	lw	$9, 96($sp)
	lw	$10, 136($sp)
	lw	$12, 128($sp)
	lw	$13, 128($sp)
	lw	$f1, 124($sp)
	lw	$f3, 120($sp)
	lw	$f8, 156($sp)
	lw	$16, 256($sp)
	lw	$19, 252($sp)
	lw	$23, 116($sp)
	j	.trax_main.336
	lw	$f23, 128($sp)
.trax_main.6:
	addiu	$8, $26, 1
	sw	$26, 8($sp)
	srl_m	$10, $8, 16
	.loc	6 17 15
	xor_m	$8, $8, $10
	lw	$11, 356($sp)
	mul	$8, $8, $11
	srl_m	$9, $8, 15
	.loc	6 19 15
	xor_m	$8, $8, $9
	lw	$fp, 352($sp)
	mul	$8, $8, $fp
	srl_m	$9, $8, 16
	.loc	6 21 15
	xor_m	$8, $8, $9
	ori	$8, $8, 1
	sll	$9, $8, 13
	.loc	6 36 15
	xor_m	$8, $8, $9
	srl_m	$9, $8, 17
	.loc	6 37 15
	xor_m	$8, $8, $9
	sll	$9, $8, 5
	.loc	6 38 15
	xor_m	$8, $8, $9
	sll	$9, $8, 13
	.loc	6 36 15
	xor_m	$9, $8, $9
	srl_m	$10, $9, 17
	.loc	6 37 15
	xor_m	$9, $9, $10
	srl_m	$12, $8, 8
	sll	$8, $9, 5
	.loc	6 40 30
	cvt_s_w	$13, $12
	.loc	6 38 15
	xor_m	$7, $9, $8
	lw	$f7, 144($sp)
	sw	$7, 52($sp)
	mul_s	$14, $13, $f7
	srl_m	$8, $7, 8
	.loc	6 40 30
	cvt_s_w	$8, $8
	lw	$f20, 348($sp)
	.loc	5 70 28
	add_s	$24, $f20, $14
	mul_s	$8, $8, $f7
	lw	$9, 140($sp)
	mul_s	$24, $24, $9
	lw	$f21, 332($sp)
	.loc	5 71 28
	add_s	$8, $f21, $8
	lw	$f5, 344($sp)
	.loc	5 70 41
	mul_s	$24, $24, $f5
	lw	$14, 140($sp)
	mul_s	$9, $8, $14
	lw	$10, 84($sp)
	sub_s	$8, $24, $10
	lw	$23, 328($sp)
	.loc	5 71 41
	mul_s	$9, $9, $23
	lw	$f24, 340($sp)
	.loc	4 25 78
	mul_s	$26, $f24, $8
	sub_s	$10, $9, $10
	lw	$f27, 320($sp)
	.loc	4 25 87
	mul_s	$12, $f27, $8
	lw	$f22, 336($sp)
	.loc	4 22 82
	add_s	$9, $f22, $26
	lw	$f25, 324($sp)
	.loc	4 25 78
	mul_s	$11, $f25, $10
	lw	$f26, 316($sp)
	.loc	4 22 93
	add_s	$12, $f26, $12
	lw	$f28, 312($sp)
	.loc	4 25 87
	mul_s	$13, $f28, $10
	lw	$f29, 308($sp)
	.loc	4 25 96
	mul_s	$14, $f29, $8
	.loc	4 22 82
	add_s	$8, $9, $11
	.loc	4 22 93
	add_s	$9, $12, $13
	lw	$4, 304($sp)
	.loc	4 22 104
	add_s	$11, $4, $14
	lw	$f31, 300($sp)
	.loc	4 25 96
	mul_s	$10, $f31, $10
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
	c_ole_s	$zero, $3
	add_s	$11, $11, $12
	lw	$f27, 148($sp)
	move	$21, $f27
	movf	$21, $zero, $fcc0
	sw	$21, 284($sp)
	FPINVSQRT	$11, $11
	.loc	4 25 78
	mul_s	$f29, $8, $11
	sw	$f29, 12($sp)
	.loc	4 25 87
	mul_s	$f2, $9, $11
	sw	$f2, 16($sp)
	lw	$23, 116($sp)
	.loc	1 64 43
	blez	$23, .trax_main.8
	.loc	4 25 96
	mul_s	$f28, $10, $11
.trax_main.7:
	sw	$23, 116($sp)
	lw	$11, 84($sp)
	lw	$f24, 288($sp)
	lw	$f25, 296($sp)
	lw	$f26, 292($sp)
	lw	$f29, 12($sp)
	lw	$at, 84($sp)
	sw	$at, 24($sp)
	sw	$at, 28($sp)
	lw	$at, 128($sp)
	sw	$at, 32($sp)
	sw	$at, 56($sp)
	sw	$at, 60($sp)
	.loc	1 64 43
	j	.trax_main.9
	sw	$at, 64($sp)
.trax_main.8:
	sw	$23, 116($sp)
	lw	$10, 136($sp)
	lw	$12, 68($sp)
	lw	$5, 128($sp)
	lw	$6, 128($sp)
	lw	$f1, 124($sp)
	lw	$f3, 120($sp)
	lw	$f8, 156($sp)
	lw	$f17, 128($sp)
	lw	$16, 256($sp)
	j	.trax_main.333
	lw	$19, 252($sp)
.trax_main.9:
	.loc	7 94 22
	and_m	$f31, $f29, $f9
	lw	$f2, 16($sp)
	sw	$f29, 12($sp)
	.loc	7 94 43
	and_m	$f7, $f2, $f9
	.loc	7 95 18
	c_ole_s	$f7, $f31
	bc1t	.trax_main.11
	sw	$f31, 228($sp)
.trax_main.10:
	sw	$f7, 224($sp)
	j	.trax_main.14
	sw	$f31, 228($sp)
.trax_main.11:
	sw	$f7, 224($sp)
	.loc	7 94 64
	and_m	$8, $f28, $f9
	.loc	7 95 30
	c_ole_s	$8, $f31
	bc1f	.trax_main.14
	sw	$f31, 228($sp)
.trax_main.12:
	j	.trax_main.15
	lw	$8, 128($sp)
.trax_main.14:
	and_m	$8, $f28, $f9
	lw	$f7, 224($sp)
	c_ole_s	$8, $f7
	lw	$f10, 220($sp)
	lw	$f27, 148($sp)
	move	$8, $f10
	movt	$8, $f27, $fcc0
.trax_main.15:
	.loc	8 31 26
	sub_s	$9, $f24, $f24
	.loc	8 31 48
	sub_s	$12, $f26, $f26
	.loc	8 31 70
	sub_s	$10, $f25, $f25
	.loc	8 31 48
	add_s	$12, $9, $12
	lw	$f0, 12($sp)
	lw	$f29, 12($sp)
	.loc	8 31 92
	sub_s	$9, $f29, $f0
	.loc	8 31 70
	add_s	$12, $12, $10
	lw	$10, 16($sp)
	lw	$f2, 16($sp)
	.loc	8 31 114
	sub_s	$10, $f2, $10
	.loc	8 31 92
	add_s	$9, $12, $9
	.loc	8 31 136
	sub_s	$12, $f28, $f28
	.loc	8 31 114
	add_s	$9, $9, $10
	.loc	8 31 136
	add_s	$9, $9, $12
	.loc	8 32 17
	c_eq_s	$9, $zero
	bc1t	.trax_main.17
	nop
.trax_main.16:
	lw	$9, 128($sp)
	lw	$f16, 284($sp)
	j	.trax_main.18
	lw	$f27, 128($sp)
.trax_main.17:
	lw	$f7, 224($sp)
	lw	$f31, 228($sp)
	.loc	8 32 48
	add_s	$9, $f31, $f7
	and_m	$10, $f28, $f9
	.loc	8 32 65
	add_s	$9, $9, $10
	c_olt_s	$zero, $9
	lw	$f27, 148($sp)
	move	$9, $f27
	movf	$9, $zero, $fcc0
	lw	$f16, 284($sp)
	lw	$f27, 128($sp)
.trax_main.18:
	move	$10, $f16
	movz	$10, $f27, $9
	sw	$f27, 128($sp)
	.loc	9 30 34
	bnez	$10, .trax_main.20
	sw	$f16, 284($sp)
.trax_main.19:
	move	$f18, $3
	j	.trax_main.81
	lw	$f22, 280($sp)
.trax_main.20:
	FPINV	$10, $f28
	lw	$f2, 16($sp)
	FPINV	$f16, $f2
	lw	$f29, 12($sp)
	FPINV	$f13, $f29
	c_olt_s	$10, $zero
	lw	$fp, 92($sp)
	lw	$f27, 128($sp)
	move	$13, $f27
	movt	$13, $fp, $fcc0
	c_olt_s	$f16, $zero
	move	$12, $f27
	movt	$12, $fp, $fcc0
	c_olt_s	$f13, $zero
	move	$14, $f27
	movt	$14, $fp, $fcc0
	subu	$24, $fp, $14
	lw	$21, 260($sp)
	subu	$25, $21, $12
	.loc	8 71 75
	addu	$9, $15, $24
	lw	$f20, 264($sp)
	subu	$26, $f20, $13
	.loc	8 72 79
	addu	$27, $15, $25
	.loc	8 71 75
	LOAD	$9, $9, 0
	.loc	8 71 29
	addu	$1, $15, $14
	.loc	8 73 79
	addu	$2, $15, $26
	.loc	8 72 79
	LOAD	$27, $27, 0
	addu	$6, $15, $12
	.loc	8 71 29
	LOAD	$4, $1, 0
	.loc	8 73 79
	LOAD	$1, $2, 0
	addu	$f4, $15, $13
	.loc	8 72 34
	LOAD	$f1, $6, 1
	.loc	8 73 34
	LOAD	$f5, $f4, 2
	.loc	8 71 81
	sub_s	$5, $9, $f24
	.loc	8 72 85
	sub_s	$27, $27, $f26
	.loc	8 71 35
	sub_s	$f2, $4, $f24
	.loc	8 73 85
	sub_s	$2, $1, $f25
	.loc	8 71 92
	mul_s	$1, $5, $f13
	.loc	8 72 39
	sub_s	$f7, $f1, $f26
	.loc	8 72 96
	mul_s	$27, $27, $f16
	.loc	8 73 39
	sub_s	$f12, $f5, $f25
	.loc	8 71 46
	mul_s	$f6, $f2, $f13
	.loc	8 73 96
	mul_s	$7, $2, $10
	mul_s	$1, $1, $f19
	.loc	8 72 50
	mul_s	$f7, $f7, $f16
	mul_s	$27, $27, $f19
	.loc	8 73 50
	mul_s	$f8, $f12, $10
	FPMAX	$f11, $f6, $zero
	mul_s	$2, $7, $f19
	FPMIN	$4, $1, $3
	.loc	8 75 36
	FPMAX	$f12, $f7, $f11
	.loc	8 76 36
	FPMIN	$5, $27, $4
	.loc	8 75 36
	FPMAX	$4, $f8, $f12
	.loc	8 76 36
	FPMIN	$5, $2, $5
	.loc	8 87 12
	c_ole_s	$4, $5
	bc1t	.trax_main.22
	move	$f18, $3
.trax_main.21:
	j	.trax_main.81
	lw	$f22, 280($sp)
.trax_main.22:
	.loc	5 10 25
	c_ole_s	$3, $4
	bc1f	.trax_main.24
	move	$f18, $3
.trax_main.23:
	j	.trax_main.81
	lw	$f22, 280($sp)
.trax_main.24:
	xori	$7, $8, 1
	addiu	$1, $8, 1
	xori	$f0, $8, 2
	lw	$f2, 16($sp)
	move	$9, $f28
	movz	$9, $f2, $7
	lw	$f27, 128($sp)
	movz	$1, $f27, $f0
	lw	$f29, 12($sp)
	movz	$9, $f29, $8
	addiu	$27, $1, 1
	xori	$f2, $1, 2
	movz	$27, $f27, $f2
	c_olt_s	$9, $zero
	move	$2, $1
	movt	$2, $27, $fcc0
	movt	$27, $1, $fcc0
	xori	$f4, $2, 1
	xori	$5, $27, 1
	lw	$f2, 16($sp)
	move	$f3, $f28
	movz	$f3, $f2, $f4
	move	$4, $f28
	movz	$4, $f2, $5
	movz	$f3, $f29, $2
	movz	$4, $f29, $27
	.loc	10 48 16
	div_s	$1, $f3, $9
	div_s	$6, $4, $9
	FPINV	$f15, $9
	xori	$f17, $2, 1
	xori	$f10, $8, 1
	xori	$f7, $27, 1
	move	$f0, $f25
	movz	$f0, $f26, $f17
	move	$f1, $f25
	movz	$f1, $f26, $f10
	move	$f5, $f25
	movz	$f5, $f26, $f7
	movz	$f0, $f24, $2
	movz	$f1, $f24, $8
	movz	$f5, $f24, $27
	.loc	9 42 57
	addiu	$f6, $sp, 372
	.loc	9 43 47
	addiu	$f17, $sp, 628
	lw	$f7, 128($sp)
	move	$f18, $3
	lw	$23, 128($sp)
	lw	$f22, 280($sp)
.trax_main.25:
	sll	$f10, $f7, 3
	.loc	9 33 30
	addu	$f4, $15, $f10
	.loc	9 34 27
	LOAD	$4, $f4, 6
	.loc	9 36 21
	bgez	$4, .trax_main.36
	nop
.trax_main.26:
	LOAD	$f7, $f4, 7
	sll	$f8, $f7, 3
	.loc	9 37 52
	addu	$f4, $15, $f8
	.loc	8 71 75
	addu	$4, $f4, $24
	.loc	8 72 79
	addu	$9, $f4, $25
	.loc	8 71 75
	LOAD	$f11, $4, 0
	.loc	8 71 29
	addu	$5, $f4, $14
	.loc	8 73 79
	addu	$7, $f4, $26
	.loc	8 72 79
	LOAD	$f8, $9, 0
	addu	$f3, $f4, $12
	.loc	8 71 29
	LOAD	$f12, $5, 0
	.loc	8 73 79
	LOAD	$16, $7, 0
	addu	$f10, $f4, $13
	.loc	8 72 34
	LOAD	$f4, $f3, 1
	.loc	8 73 34
	LOAD	$f2, $f10, 2
	.loc	8 71 81
	sub_s	$19, $f11, $f24
	.loc	8 72 85
	sub_s	$21, $f8, $f26
	.loc	8 71 35
	sub_s	$f8, $f12, $f24
	.loc	8 73 85
	sub_s	$f11, $16, $f25
	.loc	8 71 92
	mul_s	$19, $19, $f13
	.loc	8 72 39
	sub_s	$f4, $f4, $f26
	.loc	8 72 96
	mul_s	$16, $21, $f16
	.loc	8 73 39
	sub_s	$f2, $f2, $f25
	.loc	8 71 46
	mul_s	$f8, $f8, $f13
	.loc	8 73 96
	mul_s	$f12, $f11, $10
	mul_s	$f11, $19, $f19
	.loc	8 72 50
	mul_s	$f4, $f4, $f16
	mul_s	$16, $16, $f19
	.loc	8 73 50
	mul_s	$f2, $f2, $10
	FPMAX	$21, $f8, $zero
	mul_s	$f8, $f12, $f19
	.loc	8 76 36
	FPMIN	$f11, $f11, $f18
	.loc	8 75 36
	FPMAX	$f4, $f4, $21
	.loc	8 76 36
	FPMIN	$f11, $16, $f11
	.loc	8 75 36
	FPMAX	$f4, $f2, $f4
	.loc	8 76 36
	FPMIN	$f8, $f8, $f11
	c_ole_s	$f4, $f8
	movf	$f4, $3, $fcc0
	.loc	5 10 25
	c_olt_s	$f4, $3
	bc1f	.trax_main.31.d
	c_olt_s	$f4, $3
.trax_main.28:
	.loc	8 71 75
	LOAD	$19, $4, 8
	.loc	8 72 79
	LOAD	$16, $9, 8
	.loc	8 71 29
	LOAD	$f11, $5, 8
	.loc	8 73 79
	LOAD	$f12, $7, 8
	.loc	8 72 34
	LOAD	$f8, $f3, 9
	.loc	8 73 34
	LOAD	$f2, $f10, 10
	.loc	8 71 81
	sub_s	$19, $19, $f24
	.loc	8 72 85
	sub_s	$16, $16, $f26
	.loc	8 71 35
	sub_s	$f11, $f11, $f24
	.loc	8 73 85
	sub_s	$f12, $f12, $f25
	.loc	8 71 92
	mul_s	$19, $19, $f13
	.loc	8 72 39
	sub_s	$f8, $f8, $f26
	.loc	8 72 96
	mul_s	$16, $16, $f16
	.loc	8 73 39
	sub_s	$f2, $f2, $f25
	.loc	8 71 46
	mul_s	$f11, $f11, $f13
	.loc	8 73 96
	mul_s	$f12, $f12, $10
	mul_s	$19, $19, $f19
	.loc	8 72 50
	mul_s	$f8, $f8, $f16
	mul_s	$16, $16, $f19
	.loc	8 73 50
	mul_s	$f2, $f2, $10
	FPMAX	$21, $f11, $zero
	mul_s	$f11, $f12, $f19
	.loc	8 76 36
	FPMIN	$f12, $19, $f18
	.loc	8 75 36
	FPMAX	$f8, $f8, $21
	.loc	8 76 36
	FPMIN	$16, $16, $f12
	.loc	8 75 36
	FPMAX	$f12, $f2, $f8
	.loc	8 76 36
	FPMIN	$f2, $f11, $16
	c_ole_s	$f12, $f2
	movf	$f12, $3, $fcc0
	.loc	5 10 25
	c_olt_s	$f12, $3
	bc1f	.trax_main.31
	addiu	$f11, $f7, 1
.trax_main.30:
	c_ole_s	$f4, $f12
	sll	$9, $23, 2
	move	$4, $f7
	movt	$4, $f11, $fcc0
	.loc	9 42 28
	addu	$5, $f6, $9
	sw	$4, 0($5)
	movt	$f4, $f12, $fcc0
	.loc	9 43 25
	addu	$9, $f17, $9
	sw	$f4, 0($9)
	movt	$f11, $f7, $fcc0
	addiu	$23, $23, 1
	.loc	9 45 24
	j	.trax_main.25
	move	$f7, $f11
.trax_main.31:
	.loc	5 10 25
	c_olt_s	$f4, $3
.trax_main.31.d:
	bc1t	.trax_main.25
	nop
.trax_main.33:
	LOAD	$f4, $4, 8
	LOAD	$f2, $9, 8
	LOAD	$5, $5, 8
	LOAD	$f8, $7, 8
	LOAD	$4, $f3, 9
	LOAD	$9, $f10, 10
	sub_s	$7, $f4, $f24
	sub_s	$f3, $f2, $f26
	sub_s	$5, $5, $f24
	sub_s	$f10, $f8, $f25
	mul_s	$f2, $7, $f13
	sub_s	$4, $4, $f26
	mul_s	$f8, $f3, $f16
	sub_s	$9, $9, $f25
	mul_s	$5, $5, $f13
	mul_s	$7, $f10, $10
	mul_s	$f10, $f2, $f19
	mul_s	$4, $4, $f16
	mul_s	$f8, $f8, $f19
	mul_s	$9, $9, $10
	FPMAX	$5, $5, $zero
	mul_s	$f11, $7, $f19
	FPMIN	$f10, $f10, $f18
	FPMAX	$4, $4, $5
	FPMIN	$f10, $f8, $f10
	FPMAX	$f8, $9, $4
	FPMIN	$f10, $f11, $f10
	c_ole_s	$f8, $f10
	movf	$f8, $3, $fcc0
	c_olt_s	$f8, $3
	bc1t	.trax_main.25
	addiu	$f7, $f7, 1
	j	.trax_main.76
	nop
.trax_main.36:
	.loc	7 262 25
	blez	$4, .trax_main.76
	.loc	9 35 27
	LOAD	$f10, $f4, 7
.trax_main.37:
	move	$5, $f10
	move	$f3, $f10
	move	$f7, $f10
	move	$f11, $f10
	lw	$f12, 128($sp)
.trax_main.39:
	.loc	7 184 50
	addu	$f4, $f11, $8
	.loc	7 187 63
	LOAD	$9, $f4, 6
	.loc	7 186 63
	LOAD	$f8, $f4, 3
	.loc	7 184 18
	addu	$f2, $f11, $2
	.loc	7 184 34
	addu	$f4, $f11, $27
	.loc	7 187 23
	LOAD	$21, $f2, 6
	.loc	7 186 43
	LOAD	$16, $f4, 3
	.loc	7 187 43
	LOAD	$7, $f4, 6
	.loc	7 186 23
	LOAD	$f2, $f2, 3
	.loc	7 197 58
	sub_s	$19, $9, $f1
	.loc	7 196 58
	sub_s	$f4, $f8, $f1
	.loc	7 197 22
	sub_s	$9, $21, $f0
	.loc	7 200 29
	mul_s	$f8, $1, $19
	.loc	7 196 40
	sub_s	$16, $16, $f5
	.loc	7 199 51
	mul_s	$22, $6, $f4
	.loc	7 197 40
	sub_s	$7, $7, $f5
	.loc	7 200 51
	mul_s	$19, $6, $19
	.loc	7 196 22
	sub_s	$f2, $f2, $f0
	.loc	7 199 29
	mul_s	$fp, $1, $f4
	.loc	7 200 29
	sub_s	$21, $9, $f8
	.loc	7 199 51
	sub_s	$f4, $16, $22
	.loc	7 200 51
	sub_s	$22, $7, $19
	.loc	7 199 29
	sub_s	$7, $f2, $fp
	.loc	7 143 19
	mul_s	$19, $21, $f4
	.loc	7 143 27
	mul_s	$9, $22, $7
	sub_s	$16, $19, $9
	.loc	7 144 23
	c_eq_s	$16, $zero
	bc1f	.trax_main.42
	mul_s	$f2, $f14, $21
.trax_main.41:
	mul_s	$f8, $f14, $f4
	mul_s	$fp, $f14, $22
	mul_s	$f20, $f14, $7
	.loc	7 134 27
	sub_s	$f21, $f2, $21
	.loc	7 134 47
	sub_s	$f23, $f8, $f4
	.loc	7 134 27
	sub_s	$f27, $fp, $22
	.loc	7 134 47
	sub_s	$f29, $f20, $7
	.loc	7 134 27
	sub_s	$16, $f2, $f21
	.loc	7 134 47
	sub_s	$f2, $f8, $f23
	.loc	7 134 27
	sub_s	$fp, $fp, $f27
	.loc	7 134 47
	sub_s	$f20, $f20, $f29
	.loc	7 135 20
	sub_s	$21, $21, $16
	.loc	7 136 34
	mul_s	$f8, $16, $f2
	.loc	7 135 20
	sub_s	$22, $22, $fp
	.loc	7 136 34
	mul_s	$f21, $fp, $f20
	.loc	7 135 33
	sub_s	$f4, $f4, $f2
	.loc	7 136 34
	sub_s	$19, $19, $f8
	.loc	7 136 45
	mul_s	$f2, $21, $f2
	.loc	7 135 33
	sub_s	$f8, $7, $f20
	.loc	7 136 34
	sub_s	$7, $9, $f21
	.loc	7 136 45
	mul_s	$f20, $22, $f20
	sub_s	$9, $19, $f2
	.loc	7 136 56
	mul_s	$f2, $16, $f4
	.loc	7 136 45
	sub_s	$7, $7, $f20
	.loc	7 136 56
	mul_s	$16, $fp, $f8
	.loc	7 136 17
	mul_s	$f4, $21, $f4
	.loc	7 136 56
	sub_s	$9, $9, $f2
	.loc	7 136 17
	mul_s	$f2, $22, $f8
	.loc	7 136 56
	sub_s	$7, $7, $16
	sub_s	$9, $f4, $9
	sub_s	$7, $f2, $7
	.loc	7 145 60
	sub_s	$16, $9, $7
.trax_main.42:
	addu	$f8, $f7, $8
	.loc	7 185 63
	LOAD	$9, $f8, 0
	LOAD	$7, $f8, 6
	addu	$f8, $f7, $2
	addu	$f2, $f7, $27
	.loc	7 185 23
	LOAD	$f4, $f8, 0
	LOAD	$19, $f2, 6
	.loc	7 185 43
	LOAD	$f2, $f2, 0
	LOAD	$f8, $f8, 6
	.loc	7 195 58
	sub_s	$21, $9, $f1
	sub_s	$7, $7, $f1
	.loc	7 195 22
	sub_s	$9, $f4, $f0
	.loc	7 198 29
	mul_s	$f4, $1, $21
	sub_s	$19, $19, $f5
	mul_s	$fp, $6, $7
	.loc	7 195 40
	sub_s	$f2, $f2, $f5
	.loc	7 198 51
	mul_s	$21, $6, $21
	sub_s	$f8, $f8, $f0
	mul_s	$7, $1, $7
	.loc	7 198 29
	sub_s	$22, $9, $f4
	sub_s	$f4, $19, $fp
	.loc	7 198 51
	sub_s	$fp, $f2, $21
	sub_s	$7, $f8, $7
	.loc	7 143 19
	mul_s	$21, $22, $f4
	.loc	7 143 27
	mul_s	$19, $fp, $7
	sub_s	$9, $21, $19
	.loc	7 144 23
	c_eq_s	$9, $zero
	bc1f	.trax_main.45.d
	addu	$f8, $f3, $8
.trax_main.44:
	mul_s	$9, $f14, $22
	mul_s	$f2, $f14, $f4
	mul_s	$f8, $f14, $fp
	mul_s	$f21, $f14, $7
	.loc	7 134 27
	sub_s	$f20, $9, $22
	sub_s	$f23, $f2, $f4
	sub_s	$f27, $f8, $fp
	sub_s	$f29, $f21, $7
	sub_s	$9, $9, $f20
	sub_s	$f2, $f2, $f23
	sub_s	$f20, $f8, $f27
	sub_s	$f21, $f21, $f29
	.loc	7 135 20
	sub_s	$22, $22, $9
	.loc	7 136 34
	mul_s	$f8, $9, $f2
	.loc	7 135 20
	sub_s	$fp, $fp, $f20
	.loc	7 136 34
	mul_s	$f23, $f20, $f21
	sub_s	$f4, $f4, $f2
	sub_s	$f8, $21, $f8
	.loc	7 136 45
	mul_s	$f2, $22, $f2
	sub_s	$7, $7, $f21
	.loc	7 136 34
	sub_s	$19, $19, $f23
	.loc	7 136 45
	mul_s	$21, $fp, $f21
	sub_s	$f2, $f8, $f2
	.loc	7 136 56
	mul_s	$f8, $9, $f4
	.loc	7 136 45
	sub_s	$9, $19, $21
	.loc	7 136 56
	mul_s	$19, $f20, $7
	.loc	7 136 17
	mul_s	$f4, $22, $f4
	.loc	7 136 56
	sub_s	$f2, $f2, $f8
	.loc	7 136 17
	mul_s	$7, $fp, $7
	.loc	7 136 56
	sub_s	$9, $9, $19
	sub_s	$f2, $f4, $f2
	sub_s	$9, $7, $9
	.loc	7 145 60
	sub_s	$9, $f2, $9
.trax_main.45:
	addu	$f8, $f3, $8
.trax_main.45.d:
	LOAD	$7, $f8, 3
	LOAD	$f2, $f8, 0
	addu	$f4, $f3, $2
	addu	$f8, $f3, $27
	LOAD	$21, $f4, 3
	LOAD	$19, $f8, 0
	LOAD	$f8, $f8, 3
	LOAD	$f4, $f4, 0
	sub_s	$22, $7, $f1
	sub_s	$f2, $f2, $f1
	sub_s	$7, $21, $f0
	mul_s	$21, $1, $22
	sub_s	$19, $19, $f5
	mul_s	$f20, $6, $f2
	sub_s	$f8, $f8, $f5
	mul_s	$22, $6, $22
	sub_s	$f4, $f4, $f0
	mul_s	$f2, $1, $f2
	sub_s	$fp, $7, $21
	sub_s	$19, $19, $f20
	sub_s	$f20, $f8, $22
	sub_s	$f4, $f4, $f2
	.loc	7 143 19
	mul_s	$22, $fp, $19
	.loc	7 143 27
	mul_s	$21, $f20, $f4
	sub_s	$7, $22, $21
	.loc	7 144 23
	c_eq_s	$7, $zero
	bc1f	.trax_main.48.d
	.loc	7 204 14
	c_olt_s	$16, $zero
.trax_main.47:
	mul_s	$7, $f14, $fp
	mul_s	$f2, $f14, $19
	mul_s	$f8, $f14, $f20
	mul_s	$f23, $f14, $f4
	sub_s	$f21, $7, $fp
	sub_s	$f27, $f2, $19
	sub_s	$f29, $f8, $f20
	sub_s	$f30, $f23, $f4
	sub_s	$7, $7, $f21
	sub_s	$f2, $f2, $f27
	sub_s	$f21, $f8, $f29
	sub_s	$f23, $f23, $f30
	sub_s	$fp, $fp, $7
	.loc	7 136 34
	mul_s	$f8, $7, $f2
	sub_s	$f20, $f20, $f21
	mul_s	$f27, $f21, $f23
	sub_s	$19, $19, $f2
	sub_s	$22, $22, $f8
	.loc	7 136 45
	mul_s	$f2, $fp, $f2
	sub_s	$f8, $f4, $f23
	.loc	7 136 34
	sub_s	$21, $21, $f27
	.loc	7 136 45
	mul_s	$f23, $f20, $f23
	sub_s	$f2, $22, $f2
	.loc	7 136 56
	mul_s	$f4, $7, $19
	.loc	7 136 45
	sub_s	$7, $21, $f23
	.loc	7 136 56
	mul_s	$21, $f21, $f8
	.loc	7 136 17
	mul_s	$22, $fp, $19
	.loc	7 136 56
	sub_s	$f2, $f2, $f4
	.loc	7 136 17
	mul_s	$f4, $f20, $f8
	.loc	7 136 56
	sub_s	$7, $7, $21
	sub_s	$f2, $22, $f2
	sub_s	$7, $f4, $7
	.loc	7 145 60
	sub_s	$7, $f2, $7
.trax_main.48:
	.loc	7 204 14
	c_olt_s	$16, $zero
.trax_main.48.d:
	bc1t	.trax_main.55
	.loc	7 204 26
	c_olt_s	$9, $zero
.trax_main.50:
	bc1t	.trax_main.55
	.loc	7 204 38
	c_olt_s	$7, $zero
.trax_main.52:
	bc1f	.trax_main.62.d
	.loc	7 206 21
	add_s	$f2, $16, $9
.trax_main.55:
	.loc	7 204 52
	c_olt_s	$zero, $16
	bc1f	.trax_main.57.d
	.loc	7 204 64
	c_olt_s	$zero, $9
.trax_main.56:
	move	$9, $3
	lw	$7, 128($sp)
	lw	$f2, 128($sp)
	.loc	7 204 52
	j	.trax_main.72
	lw	$f8, 128($sp)
.trax_main.57:
	.loc	7 204 64
	c_olt_s	$zero, $9
.trax_main.57.d:
	bc1f	.trax_main.59.d
	.loc	7 204 76
	c_olt_s	$zero, $7
.trax_main.58:
	move	$9, $3
	lw	$7, 128($sp)
	lw	$f2, 128($sp)
	.loc	7 204 64
	j	.trax_main.72
	lw	$f8, 128($sp)
.trax_main.59:
	.loc	7 204 76
	c_olt_s	$zero, $7
.trax_main.59.d:
	bc1f	.trax_main.62.d
	.loc	7 206 21
	add_s	$f2, $16, $9
.trax_main.60:
	move	$9, $3
	lw	$7, 128($sp)
	lw	$f2, 128($sp)
	.loc	7 204 76
	j	.trax_main.72
	lw	$f8, 128($sp)
.trax_main.62:
	.loc	7 206 21
	add_s	$f2, $16, $9
.trax_main.62.d:
	.loc	7 206 25
	add_s	$f30, $f2, $7
	.loc	7 207 17
	and_m	$f2, $f30, $f9
	.loc	7 207 24
	c_olt_s	$zero, $f2
	bc1t	.trax_main.64.d
	.loc	7 211 22
	c_olt_s	$f30, $zero
.trax_main.63:
	move	$9, $3
	lw	$7, 128($sp)
	lw	$f2, 128($sp)
	.loc	7 207 24
	j	.trax_main.72
	lw	$f8, 128($sp)
.trax_main.64:
	.loc	7 211 22
	c_olt_s	$f30, $zero
.trax_main.64.d:
	bc1f	.trax_main.66
	addu	$f8, $5, $8
.trax_main.65:
	LOAD	$f2, $f8, 0
	LOAD	$f4, $f8, 3
	LOAD	$f8, $f8, 6
	sub_s	$f2, $f2, $f1
	sub_s	$f4, $f4, $f1
	mul_s	$f2, $f15, $f2
	mul_s	$f4, $f15, $f4
	sub_s	$f8, $f8, $f1
	mul_s	$f2, $16, $f2
	mul_s	$f4, $9, $f4
	mul_s	$f8, $f15, $f8
	add_s	$f2, $f2, $f4
	mul_s	$f4, $7, $f8
	add_s	$f2, $f2, $f4
	.loc	7 211 30
	j	.trax_main.67
	neg_s	$f2, $f2
.trax_main.66:
	mul	$f2, $f12, $20
	addu	$f2, $f10, $f2
	addu	$f2, $f2, $8
	LOAD	$f4, $f2, 0
	LOAD	$f8, $f2, 3
	LOAD	$f2, $f2, 6
	sub_s	$f4, $f4, $f1
	sub_s	$f8, $f8, $f1
	.loc	7 209 24
	mul_s	$f4, $f15, $f4
	.loc	7 209 41
	mul_s	$f8, $f15, $f8
	sub_s	$19, $f2, $f1
	.loc	7 210 26
	mul_s	$f2, $16, $f4
	.loc	7 210 35
	mul_s	$f4, $9, $f8
	.loc	7 209 58
	mul_s	$f8, $f15, $19
	.loc	7 210 35
	add_s	$f2, $f2, $f4
	.loc	7 210 44
	mul_s	$f4, $7, $f8
	add_s	$f2, $f2, $f4
.trax_main.67:
	.loc	7 212 30
	neg_s	$f4, $f30
	c_olt_s	$f30, $zero
	movf	$f4, $f30, $fcc0
	mul_s	$f8, $zero, $f4
	.loc	7 213 23
	c_olt_s	$f8, $f2
	bc1t	.trax_main.69.d
	.loc	7 213 42
	mul_s	$f4, $f18, $f4
.trax_main.68:
	move	$9, $3
	lw	$7, 128($sp)
	lw	$f2, 128($sp)
	.loc	7 213 23
	j	.trax_main.72
	lw	$f8, 128($sp)
.trax_main.69:
	.loc	7 213 42
	mul_s	$f4, $f18, $f4
.trax_main.69.d:
	c_ole_s	$f2, $f4
	bc1t	.trax_main.71.d
	mul	$f2, $f12, $20
.trax_main.70:
	move	$9, $3
	lw	$7, 128($sp)
	lw	$f2, 128($sp)
	j	.trax_main.72
	lw	$f8, 128($sp)
.trax_main.71:
	mul	$f2, $f12, $20
.trax_main.71.d:
	addu	$f2, $f10, $f2
	FPINV	$f4, $f30
	addu	$f2, $f2, $8
	LOAD	$f8, $f2, 0
	LOAD	$f29, $f2, 3
	LOAD	$f2, $f2, 6
	sub_s	$f8, $f8, $f1
	sub_s	$f30, $f29, $f1
	mul_s	$f8, $f15, $f8
	mul_s	$f31, $f15, $f30
	sub_s	$f27, $f2, $f1
	mul_s	$f2, $16, $f8
	mul_s	$f8, $9, $f31
	mul_s	$f27, $f15, $f27
	add_s	$f8, $f2, $f8
	mul_s	$f29, $7, $f27
	.loc	7 232 16
	mul_s	$f2, $16, $f4
	add_s	$f27, $f8, $f29
	.loc	7 233 16
	mul_s	$f8, $9, $f4
	.loc	7 216 26
	mul_s	$9, $f27, $f4
	.loc	7 234 16
	mul_s	$7, $7, $f4
.trax_main.72:
	mul	$7, $f12, $20
	addu	$7, $f10, $7
	c_olt_s	$9, $f18
	addiu	$f12, $f12, 1
	FPMIN	$f18, $9, $f18
	movt	$f22, $7, $fcc0
	addiu	$f11, $f11, 11
	addiu	$f7, $f7, 11
	addiu	$f3, $f3, 11
	.loc	7 262 25
	bne	$f12, $4, .trax_main.39
	addiu	$5, $5, 11
.trax_main.76:
	.loc	9 61 23
	beqz	$23, .trax_main.81
	sll	$f2, $23, 2
.trax_main.78:
	addu	$f4, $f17, $f2
	.loc	9 64 25
	lw	$f4, -4($f4)
	.loc	9 64 31
	c_olt_s	$f4, $f18
	bc1f	.trax_main.80
	addu	$f2, $f6, $f2
.trax_main.79:
	.loc	9 67 27
	lw	$f7, -4($f2)
	j	.trax_main.25
	addiu	$23, $23, -1
.trax_main.80:
	.loc	9 64 31
	j	.trax_main.76
	addiu	$23, $23, -1
.trax_main.81:
	.loc	1 66 29
	bgez	$f22, .trax_main.83
	nop
.trax_main.82:
	lw	$f16, 112($sp)
	.loc	4 24 82
	mul_s	$12, $11, $f16
	lw	$10, 108($sp)
	lw	$f21, 24($sp)
	.loc	4 24 93
	mul_s	$11, $f21, $10
	lw	$14, 28($sp)
	lw	$f17, 104($sp)
	.loc	4 24 104
	mul_s	$10, $14, $f17
	lw	$f17, 56($sp)
	.loc	4 22 82
	add_s	$f17, $f17, $12
	lw	$f13, 60($sp)
	sw	$f17, 56($sp)
	.loc	4 22 93
	add_s	$f13, $f13, $11
	lw	$f5, 64($sp)
	sw	$f13, 60($sp)
	.loc	4 22 104
	add_s	$f5, $f5, $10
	sw	$f5, 64($sp)
	lw	$10, 136($sp)
	lw	$12, 68($sp)
	lw	$5, 60($sp)
	lw	$6, 64($sp)
	lw	$f1, 124($sp)
	lw	$f3, 120($sp)
	lw	$f8, 156($sp)
	lw	$16, 256($sp)
	lw	$19, 252($sp)
	.loc	1 67 68
	j	.trax_main.333
	lw	$23, 116($sp)
.trax_main.83:
	sw	$11, 20($sp)
	.loc	4 53 79
	LOAD	$6, $f22, 4
	sw	$6, 200($sp)
	LOAD	$f15, $f22, 1
	sw	$f15, 204($sp)
	.loc	4 53 95
	LOAD	$8, $f22, 8
	sw	$8, 180($sp)
	LOAD	$26, $f22, 2
	sw	$26, 188($sp)
	LOAD	$24, $f22, 5
	sw	$24, 184($sp)
	.loc	4 53 79
	LOAD	$1, $f22, 7
	sw	$1, 196($sp)
	.loc	4 53 63
	LOAD	$f30, $f22, 6
	sw	$f30, 208($sp)
	LOAD	$f23, $f22, 0
	sw	$f23, 216($sp)
	LOAD	$f1, $f22, 3
	.loc	4 23 93
	sub_s	$f7, $6, $f15
	.loc	4 23 104
	sub_s	$f16, $8, $26
	sub_s	$f18, $24, $26
	.loc	4 23 93
	sub_s	$f13, $1, $f15
	.loc	4 23 82
	sub_s	$f15, $f30, $f23
	sub_s	$f17, $f1, $f23
	.loc	4 31 21
	mul_s	$8, $f7, $f16
	.loc	4 31 33
	mul_s	$9, $f18, $f13
	.loc	4 31 44
	mul_s	$10, $f18, $f15
	.loc	4 31 56
	mul_s	$11, $f17, $f16
	.loc	4 31 33
	sub_s	$f11, $8, $9
	.loc	4 31 56
	sub_s	$f12, $10, $11
	.loc	4 31 67
	mul_s	$f17, $f17, $f13
	.loc	4 31 79
	mul_s	$9, $f7, $f15
	.loc	4 27 73
	mul_s	$8, $f11, $f11
	.loc	4 27 85
	mul_s	$10, $f12, $f12
	.loc	4 31 79
	sub_s	$f13, $f17, $9
	.loc	4 27 85
	add_s	$8, $8, $10
	.loc	4 27 97
	mul_s	$9, $f13, $f13
	add_s	$8, $8, $9
	FPINVSQRT	$f17, $8
	.loc	4 25 78
	mul_s	$f4, $f11, $f17
	sw	$f4, 36($sp)
	.loc	4 25 87
	mul_s	$12, $f12, $f17
	lw	$f29, 12($sp)
	sw	$12, 40($sp)
	.loc	4 27 73
	mul_s	$8, $f4, $f29
	lw	$f2, 16($sp)
	.loc	4 27 85
	mul_s	$9, $12, $f2
	.loc	4 25 96
	mul_s	$f0, $f13, $f17
	.loc	4 27 85
	add_s	$8, $8, $9
	.loc	4 27 97
	mul_s	$9, $f0, $f28
	add_s	$8, $8, $9
	.loc	3 35 98
	c_olt_s	$zero, $8
	bc1t	.trax_main.85
	sw	$f0, 44($sp)
.trax_main.84:
	lw	$f7, 224($sp)
	j	.trax_main.86
	lw	$f31, 228($sp)
.trax_main.85:
	lw	$f4, 36($sp)
	.loc	4 26 62
	neg_s	$f4, $f4
	lw	$12, 40($sp)
	sw	$f4, 36($sp)
	.loc	4 26 68
	neg_s	$12, $12
	lw	$f0, 44($sp)
	sw	$12, 40($sp)
	.loc	4 26 74
	neg_s	$f0, $f0
	sw	$f0, 44($sp)
	lw	$f7, 224($sp)
	lw	$f31, 228($sp)
.trax_main.86:
	lw	$f7, 224($sp)
	lw	$f31, 228($sp)
	.loc	7 95 18
	c_ole_s	$f7, $f31
	bc1f	.trax_main.91
	and_m	$8, $f28, $f9
.trax_main.88:
	lw	$f31, 228($sp)
	.loc	7 95 30
	c_ole_s	$8, $f31
	bc1f	.trax_main.91.d
	and_m	$8, $f28, $f9
.trax_main.89:
	j	.trax_main.92
	lw	$f15, 128($sp)
.trax_main.91:
	and_m	$8, $f28, $f9
.trax_main.91.d:
	lw	$f7, 224($sp)
	c_ole_s	$8, $f7
	lw	$14, 220($sp)
	lw	$f27, 148($sp)
	move	$f15, $14
	movt	$f15, $f27, $fcc0
.trax_main.92:
	xori	$9, $f15, 1
	addiu	$f11, $f15, 1
	xori	$10, $f15, 2
	lw	$f2, 16($sp)
	move	$8, $f28
	movz	$8, $f2, $9
	lw	$f27, 128($sp)
	movz	$f11, $f27, $10
	lw	$f29, 12($sp)
	movz	$8, $f29, $f15
	addiu	$f10, $f11, 1
	xori	$9, $f11, 2
	movz	$f10, $f27, $9
	c_olt_s	$8, $zero
	move	$11, $f11
	movt	$11, $f10, $fcc0
	movt	$f10, $f11, $fcc0
	xori	$10, $11, 1
	xori	$f18, $f10, 1
	move	$9, $f28
	movz	$9, $f2, $10
	move	$f17, $f28
	movz	$f17, $f2, $f18
	movz	$9, $f29, $11
	movz	$f17, $f29, $f10
	.loc	10 48 16
	div_s	$10, $9, $8
	div_s	$9, $f17, $8
	.loc	7 184 50
	addu	$13, $f22, $f15
	.loc	7 187 63
	LOAD	$27, $13, 6
	.loc	7 186 63
	LOAD	$14, $13, 3
	.loc	7 184 18
	addu	$24, $f22, $11
	xori	$12, $f15, 1
	.loc	7 184 34
	addu	$25, $f22, $f10
	.loc	7 187 23
	LOAD	$4, $24, 6
	move	$26, $f25
	movz	$26, $f26, $12
	.loc	7 186 43
	LOAD	$7, $25, 3
	.loc	7 187 43
	LOAD	$2, $25, 6
	.loc	7 186 23
	LOAD	$12, $24, 3
	xori	$5, $11, 1
	movz	$26, $f24, $f15
	xori	$6, $f10, 1
	move	$1, $f25
	movz	$1, $f26, $5
	.loc	7 197 58
	sub_s	$27, $27, $26
	move	$5, $f25
	movz	$5, $f26, $6
	.loc	7 196 58
	sub_s	$6, $14, $26
	movz	$1, $f24, $11
	movz	$5, $f24, $f10
	.loc	7 197 22
	sub_s	$4, $4, $1
	.loc	7 200 29
	mul_s	$f0, $10, $27
	.loc	7 196 40
	sub_s	$14, $7, $5
	.loc	7 199 51
	mul_s	$7, $9, $6
	.loc	7 197 40
	sub_s	$2, $2, $5
	.loc	7 200 51
	mul_s	$f2, $9, $27
	.loc	7 196 22
	sub_s	$12, $12, $1
	.loc	7 199 29
	mul_s	$f3, $10, $6
	.loc	7 200 29
	sub_s	$11, $4, $f0
	.loc	7 199 51
	sub_s	$4, $14, $7
	.loc	7 200 51
	sub_s	$14, $2, $f2
	.loc	7 199 29
	sub_s	$f15, $12, $f3
	.loc	7 143 19
	mul_s	$2, $11, $4
	.loc	7 143 27
	mul_s	$12, $14, $f15
	sub_s	$f10, $2, $12
	.loc	7 144 23
	c_eq_s	$f10, $zero
	bc1f	.trax_main.95
	.loc	7 133 26
	mul_s	$7, $f14, $11
.trax_main.94:
	.loc	7 133 44
	mul_s	$f0, $f14, $4
	.loc	7 133 26
	mul_s	$f3, $f14, $14
	.loc	7 133 44
	mul_s	$f4, $f14, $f15
	.loc	7 134 27
	sub_s	$f2, $7, $11
	.loc	7 134 47
	sub_s	$f5, $f0, $4
	.loc	7 134 27
	sub_s	$f6, $f3, $14
	.loc	7 134 47
	sub_s	$f7, $f4, $f15
	.loc	7 134 27
	sub_s	$7, $7, $f2
	.loc	7 134 47
	sub_s	$f2, $f0, $f5
	.loc	7 134 27
	sub_s	$f0, $f3, $f6
	.loc	7 134 47
	sub_s	$f6, $f4, $f7
	.loc	7 135 20
	sub_s	$f3, $11, $7
	.loc	7 136 34
	mul_s	$f7, $7, $f2
	.loc	7 135 20
	sub_s	$f4, $14, $f0
	.loc	7 136 34
	mul_s	$f8, $f0, $f6
	.loc	7 135 33
	sub_s	$f5, $4, $f2
	.loc	7 136 34
	sub_s	$f7, $2, $f7
	.loc	7 136 45
	mul_s	$f2, $f3, $f2
	.loc	7 135 33
	sub_s	$2, $f15, $f6
	.loc	7 136 34
	sub_s	$12, $12, $f8
	.loc	7 136 45
	mul_s	$f6, $f4, $f6
	sub_s	$f2, $f7, $f2
	.loc	7 136 56
	mul_s	$7, $7, $f5
	.loc	7 136 45
	sub_s	$12, $12, $f6
	.loc	7 136 56
	mul_s	$f6, $f0, $2
	.loc	7 136 17
	mul_s	$f0, $f3, $f5
	.loc	7 136 56
	sub_s	$7, $f2, $7
	.loc	7 136 17
	mul_s	$2, $f4, $2
	.loc	7 136 56
	sub_s	$12, $12, $f6
	sub_s	$7, $f0, $7
	sub_s	$12, $2, $12
	.loc	7 145 60
	sub_s	$f10, $7, $12
.trax_main.95:
	.loc	7 185 63
	LOAD	$2, $13, 0
	.loc	7 185 23
	LOAD	$12, $24, 0
	.loc	7 185 43
	LOAD	$13, $25, 0
	.loc	7 195 58
	sub_s	$2, $2, $26
	.loc	7 195 22
	sub_s	$12, $12, $1
	.loc	7 198 29
	mul_s	$10, $10, $2
	.loc	7 195 40
	sub_s	$13, $13, $5
	.loc	7 198 51
	mul_s	$24, $9, $2
	.loc	7 198 29
	sub_s	$9, $12, $10
	.loc	7 198 51
	sub_s	$7, $13, $24
	.loc	7 143 19
	mul_s	$12, $9, $14
	.loc	7 143 27
	mul_s	$10, $7, $11
	sub_s	$5, $12, $10
	.loc	7 144 23
	c_eq_s	$5, $zero
	bc1f	.trax_main.98
	.loc	7 133 26
	mul_s	$13, $f14, $9
.trax_main.97:
	mul_s	$24, $f14, $14
	mul_s	$25, $f14, $7
	mul_s	$26, $f14, $11
	.loc	7 134 27
	sub_s	$1, $13, $9
	sub_s	$5, $24, $14
	sub_s	$f2, $25, $7
	sub_s	$f3, $26, $11
	sub_s	$13, $13, $1
	sub_s	$f0, $24, $5
	sub_s	$24, $25, $f2
	sub_s	$5, $26, $f3
	.loc	7 135 20
	sub_s	$25, $9, $13
	.loc	7 136 34
	mul_s	$f2, $13, $f0
	.loc	7 135 20
	sub_s	$26, $7, $24
	.loc	7 136 34
	mul_s	$f3, $24, $5
	sub_s	$1, $14, $f0
	sub_s	$f2, $12, $f2
	.loc	7 136 45
	mul_s	$f0, $25, $f0
	sub_s	$11, $11, $5
	.loc	7 136 34
	sub_s	$10, $10, $f3
	.loc	7 136 45
	mul_s	$12, $26, $5
	sub_s	$5, $f2, $f0
	.loc	7 136 56
	mul_s	$f0, $13, $1
	.loc	7 136 45
	sub_s	$10, $10, $12
	.loc	7 136 56
	mul_s	$12, $24, $11
	.loc	7 136 17
	mul_s	$1, $25, $1
	.loc	7 136 56
	sub_s	$5, $5, $f0
	.loc	7 136 17
	mul_s	$11, $26, $11
	.loc	7 136 56
	sub_s	$10, $10, $12
	sub_s	$12, $1, $5
	sub_s	$10, $11, $10
	.loc	7 145 60
	sub_s	$5, $12, $10
.trax_main.98:
	.loc	7 143 19
	mul_s	$11, $f15, $7
	.loc	7 143 27
	mul_s	$f18, $4, $9
	sub_s	$10, $11, $f18
	.loc	7 144 23
	c_eq_s	$10, $zero
	bc1f	.trax_main.101.d
	.loc	7 204 14
	c_olt_s	$f10, $zero
.trax_main.100:
	mul_s	$10, $f14, $f15
	mul_s	$12, $f14, $7
	mul_s	$13, $f14, $4
	mul_s	$14, $f14, $9
	sub_s	$24, $10, $f15
	sub_s	$25, $12, $7
	sub_s	$1, $13, $4
	sub_s	$f0, $14, $9
	sub_s	$10, $10, $24
	sub_s	$26, $12, $25
	sub_s	$12, $13, $1
	sub_s	$25, $14, $f0
	sub_s	$14, $f15, $10
	.loc	7 136 34
	mul_s	$1, $10, $26
	sub_s	$13, $4, $12
	mul_s	$4, $12, $25
	sub_s	$24, $7, $26
	sub_s	$1, $11, $1
	.loc	7 136 45
	mul_s	$7, $14, $26
	sub_s	$9, $9, $25
	.loc	7 136 34
	sub_s	$11, $f18, $4
	.loc	7 136 45
	mul_s	$25, $13, $25
	sub_s	$26, $1, $7
	.loc	7 136 56
	mul_s	$1, $10, $24
	.loc	7 136 45
	sub_s	$10, $11, $25
	.loc	7 136 56
	mul_s	$11, $12, $9
	.loc	7 136 17
	mul_s	$4, $14, $24
	.loc	7 136 56
	sub_s	$7, $26, $1
	.loc	7 136 17
	mul_s	$9, $13, $9
	.loc	7 136 56
	sub_s	$10, $10, $11
	sub_s	$11, $4, $7
	sub_s	$9, $9, $10
	.loc	7 145 60
	sub_s	$10, $11, $9
.trax_main.101:
	.loc	7 204 14
	c_olt_s	$f10, $zero
.trax_main.101.d:
	bc1t	.trax_main.108
	.loc	7 204 26
	c_olt_s	$5, $zero
.trax_main.103:
	bc1t	.trax_main.108
	.loc	7 204 38
	c_olt_s	$10, $zero
.trax_main.105:
	bc1f	.trax_main.115.d
	.loc	7 206 21
	add_s	$1, $f10, $5
.trax_main.108:
	.loc	7 204 52
	c_olt_s	$zero, $f10
	bc1f	.trax_main.110.d
	.loc	7 204 64
	c_olt_s	$zero, $5
.trax_main.109:
	lw	$f10, 128($sp)
	lw	$f11, 128($sp)
	move	$f12, $3
	lw	$f15, 128($sp)
	.loc	7 204 52
	j	.trax_main.125
	lw	$f23, 216($sp)
.trax_main.110:
	.loc	7 204 64
	c_olt_s	$zero, $5
.trax_main.110.d:
	bc1f	.trax_main.112.d
	.loc	7 204 76
	c_olt_s	$zero, $10
.trax_main.111:
	lw	$f10, 128($sp)
	lw	$f11, 128($sp)
	move	$f12, $3
	lw	$f15, 128($sp)
	.loc	7 204 64
	j	.trax_main.125
	lw	$f23, 216($sp)
.trax_main.112:
	.loc	7 204 76
	c_olt_s	$zero, $10
.trax_main.112.d:
	bc1f	.trax_main.115.d
	.loc	7 206 21
	add_s	$1, $f10, $5
.trax_main.113:
	lw	$f10, 128($sp)
	lw	$f11, 128($sp)
	move	$f12, $3
	lw	$f15, 128($sp)
	.loc	7 204 76
	j	.trax_main.125
	lw	$f23, 216($sp)
.trax_main.115:
	.loc	7 206 21
	add_s	$1, $f10, $5
.trax_main.115.d:
	.loc	7 206 25
	add_s	$9, $1, $10
	.loc	7 207 17
	and_m	$4, $9, $f9
	.loc	7 207 24
	c_olt_s	$zero, $4
	bc1t	.trax_main.117.d
	.loc	7 211 22
	c_olt_s	$9, $zero
.trax_main.116:
	lw	$f10, 128($sp)
	lw	$f11, 128($sp)
	move	$f12, $3
	lw	$f15, 128($sp)
	.loc	7 207 24
	j	.trax_main.125
	lw	$f23, 216($sp)
.trax_main.117:
	.loc	7 211 22
	c_olt_s	$9, $zero
.trax_main.117.d:
	bc1f	.trax_main.119
	FPINV	$11, $8
.trax_main.118:
	mul_s	$24, $11, $2
	mul_s	$25, $11, $6
	mul_s	$24, $f10, $24
	mul_s	$25, $5, $25
	mul_s	$26, $11, $27
	add_s	$14, $24, $25
	mul_s	$24, $10, $26
	add_s	$24, $14, $24
	.loc	7 211 30
	j	.trax_main.120
	neg_s	$11, $24
.trax_main.119:
	FPINV	$f4, $8
	.loc	7 209 24
	mul_s	$f11, $f4, $2
	.loc	7 209 41
	mul_s	$f12, $f4, $6
	.loc	7 210 26
	mul_s	$f8, $f10, $f11
	.loc	7 210 35
	mul_s	$f11, $5, $f12
	.loc	7 209 58
	mul_s	$f12, $f4, $27
	.loc	7 210 35
	add_s	$f7, $f8, $f11
	.loc	7 210 44
	mul_s	$f11, $10, $f12
	add_s	$11, $f7, $f11
.trax_main.120:
	.loc	7 212 30
	neg_s	$7, $9
	c_olt_s	$9, $zero
	movf	$7, $9, $fcc0
	mul_s	$f2, $zero, $7
	.loc	7 213 23
	c_olt_s	$f2, $11
	bc1t	.trax_main.122.d
	mul_s	$f2, $3, $7
.trax_main.121:
	lw	$f10, 128($sp)
	lw	$f11, 128($sp)
	move	$f12, $3
	lw	$f15, 128($sp)
	j	.trax_main.125
	lw	$f23, 216($sp)
.trax_main.122:
	mul_s	$f2, $3, $7
.trax_main.122.d:
	.loc	7 213 42
	c_ole_s	$11, $f2
	bc1t	.trax_main.124.d
	FPINV	$4, $8
.trax_main.123:
	lw	$f10, 128($sp)
	lw	$f11, 128($sp)
	move	$f12, $3
	lw	$f15, 128($sp)
	j	.trax_main.125
	lw	$f23, 216($sp)
.trax_main.124:
	FPINV	$4, $8
.trax_main.124.d:
	FPINV	$26, $9
	mul_s	$f4, $4, $2
	mul_s	$f3, $4, $6
	mul_s	$f2, $f10, $f4
	mul_s	$f4, $5, $f3
	mul_s	$f3, $4, $27
	add_s	$f0, $f2, $f4
	mul_s	$f2, $10, $f3
	.loc	7 232 16
	mul_s	$f10, $f10, $26
	add_s	$f2, $f0, $f2
	.loc	7 233 16
	mul_s	$f11, $5, $26
	.loc	7 216 26
	mul_s	$f12, $f2, $26
	.loc	7 234 16
	mul_s	$f15, $10, $26
	lw	$f23, 216($sp)
.trax_main.125:
	lw	$f23, 216($sp)
	.loc	4 25 78
	mul_s	$11, $f23, $f10
	mul_s	$12, $f1, $f11
	lw	$8, 204($sp)
	sw	$f1, 212($sp)
	.loc	4 25 87
	mul_s	$27, $8, $f10
	lw	$6, 200($sp)
	mul_s	$2, $6, $f11
	.loc	3 81 37
	and_m	$f3, $11, $f9
	.loc	3 81 51
	and_m	$f5, $12, $f9
	lw	$f30, 208($sp)
	.loc	4 25 78
	mul_s	$13, $f30, $f15
	.loc	3 82 37
	and_m	$f0, $27, $f9
	.loc	3 82 51
	and_m	$f2, $2, $f9
	lw	$1, 196($sp)
	.loc	4 25 87
	mul_s	$6, $1, $f15
	lw	$26, 188($sp)
	.loc	4 25 96
	mul_s	$8, $26, $f10
	lw	$24, 184($sp)
	mul_s	$9, $24, $f11
	.loc	3 81 51
	add_s	$f10, $f3, $f5
	.loc	3 82 51
	add_s	$f4, $f0, $f2
	.loc	3 81 65
	and_m	$f12, $13, $f9
	.loc	3 82 65
	and_m	$f7, $6, $f9
	.loc	3 83 37
	and_m	$f1, $8, $f9
	.loc	3 83 51
	and_m	$f3, $9, $f9
	lw	$f16, 180($sp)
	.loc	4 25 96
	mul_s	$10, $f16, $f15
	.loc	3 81 65
	add_s	$f15, $f10, $f12
	.loc	3 82 65
	add_s	$f10, $f4, $f7
	.loc	3 83 51
	add_s	$f4, $f1, $f3
	.loc	3 83 65
	and_m	$f6, $10, $f9
	lw	$4, 176($sp)
	mul_s	$f18, $4, $f15
	mul_s	$f13, $4, $f10
	add_s	$f7, $f4, $f6
	lw	$f4, 36($sp)
	.loc	3 84 21
	and_m	$f6, $f4, $f9
	lw	$4, 40($sp)
	sw	$f6, 132($sp)
	.loc	3 84 39
	and_m	$24, $4, $f9
	.loc	3 84 28
	mul_s	$f15, $f6, $f18
	.loc	3 84 46
	mul_s	$f17, $24, $f13
	lw	$4, 176($sp)
	sw	$24, 192($sp)
	mul_s	$f11, $4, $f7
	lw	$f0, 44($sp)
	.loc	3 84 57
	and_m	$14, $f0, $f9
	.loc	3 84 46
	add_s	$f12, $f15, $f17
	.loc	3 84 64
	mul_s	$f13, $14, $f11
	add_s	$f13, $f12, $f13
	.loc	3 85 37
	mul_s	$1, $f13, $f4
	.loc	3 60 18
	c_olt_s	$zero, $1
	bc1f	.trax_main.131
	sw	$14, 172($sp)
.trax_main.126:
	add_s	$4, $11, $12
	add_s	$4, $4, $13
	add_s	$13, $4, $1
	.loc	3 44 21
	and_m	$4, $13, $f9
	lw	$f12, 168($sp)
	.loc	3 45 13
	c_olt_s	$4, $f12
	bc1f	.trax_main.128
	nop
.trax_main.127:
	lw	$f27, 148($sp)
	sw	$f12, 168($sp)
	add_s	$23, $13, $f27
	lw	$12, 40($sp)
	.loc	3 46 20
	j	.trax_main.139
	lw	$f8, 156($sp)
.trax_main.128:
	lw	$f29, 164($sp)
	.loc	3 47 13
	c_olt_s	$4, $f29
	bc1f	.trax_main.130
	sw	$f12, 168($sp)
.trax_main.129:
	lw	$f10, 160($sp)
	sw	$f29, 164($sp)
	mul_s	$4, $13, $f10
	.loc	3 49 27
	and_m	$7, $4, $f9
	lw	$f8, 156($sp)
	mul_s	$7, $7, $f8
	.loc	3 49 32
	add_s	$5, $4, $7
	lw	$f2, 152($sp)
	mul_s	$23, $5, $f2
	.loc	3 49 50
	j	.trax_main.139
	lw	$12, 40($sp)
.trax_main.130:
	lw	$f8, 156($sp)
	sw	$f29, 164($sp)
	mul_s	$f5, $4, $f8
	.loc	3 51 20
	add_s	$23, $13, $f5
	j	.trax_main.139
	lw	$12, 40($sp)
.trax_main.131:
	.loc	3 60 51
	c_olt_s	$1, $zero
	bc1f	.trax_main.138
	lw	$f8, 156($sp)
.trax_main.132:
	add_s	$11, $11, $12
	add_s	$11, $11, $13
	add_s	$11, $11, $1
	.loc	3 54 71
	neg_s	$11, $11
	.loc	3 44 21
	and_m	$12, $11, $f9
	lw	$f12, 168($sp)
	.loc	3 45 13
	c_olt_s	$12, $f12
	bc1f	.trax_main.134
	nop
.trax_main.133:
	lw	$f27, 148($sp)
	.loc	3 46 20
	j	.trax_main.137
	add_s	$f15, $11, $f27
.trax_main.134:
	lw	$f29, 164($sp)
	.loc	3 47 13
	c_olt_s	$12, $f29
	bc1f	.trax_main.136.d
	mul_s	$12, $12, $f8
.trax_main.135:
	lw	$f10, 160($sp)
	mul_s	$11, $11, $f10
	.loc	3 49 27
	and_m	$12, $11, $f9
	mul_s	$12, $12, $f8
	.loc	3 49 32
	add_s	$11, $11, $12
	lw	$f2, 152($sp)
	.loc	3 49 50
	j	.trax_main.137
	mul_s	$f15, $11, $f2
.trax_main.136:
	mul_s	$12, $12, $f8
.trax_main.136.d:
	.loc	3 51 20
	add_s	$f15, $11, $12
.trax_main.137:
	.loc	3 54 71
	neg_s	$23, $f15
	.loc	3 60 74
	j	.trax_main.139
	lw	$12, 40($sp)
.trax_main.138:
	.loc	4 22 82
	add_s	$25, $11, $12
	add_s	$25, $25, $13
	.loc	3 59 19
	add_s	$23, $25, $1
	lw	$12, 40($sp)
.trax_main.139:
	lw	$12, 40($sp)
	.loc	3 85 65
	mul_s	$f3, $f13, $12
	.loc	3 60 18
	c_olt_s	$zero, $f3
	bc1f	.trax_main.145
	add_s	$f6, $27, $2
.trax_main.140:
	add_s	$f5, $f6, $6
	add_s	$5, $f5, $f3
	.loc	3 44 21
	and_m	$f6, $5, $f9
	lw	$f12, 168($sp)
	.loc	3 45 13
	c_olt_s	$f6, $f12
	bc1f	.trax_main.142
	nop
.trax_main.141:
	lw	$f27, 148($sp)
	add_s	$27, $5, $f27
	.loc	3 46 20
	j	.trax_main.153
	lw	$f0, 44($sp)
.trax_main.142:
	lw	$f29, 164($sp)
	.loc	3 47 13
	c_olt_s	$f6, $f29
	bc1f	.trax_main.144.d
	mul_s	$f16, $f6, $f8
.trax_main.143:
	lw	$f10, 160($sp)
	mul_s	$f6, $5, $f10
	.loc	3 49 27
	and_m	$f10, $f6, $f9
	mul_s	$f10, $f10, $f8
	.loc	3 49 32
	add_s	$f10, $f6, $f10
	lw	$f2, 152($sp)
	mul_s	$27, $f10, $f2
	.loc	3 49 50
	j	.trax_main.153
	lw	$f0, 44($sp)
.trax_main.144:
	mul_s	$f16, $f6, $f8
.trax_main.144.d:
	.loc	3 51 20
	add_s	$27, $5, $f16
	j	.trax_main.153
	lw	$f0, 44($sp)
.trax_main.145:
	.loc	3 60 51
	c_olt_s	$f3, $zero
	bc1f	.trax_main.152
	add_s	$11, $27, $2
.trax_main.146:
	add_s	$11, $11, $6
	add_s	$11, $11, $f3
	.loc	3 54 71
	neg_s	$11, $11
	.loc	3 44 21
	and_m	$12, $11, $f9
	lw	$f12, 168($sp)
	.loc	3 45 13
	c_olt_s	$12, $f12
	bc1f	.trax_main.148
	nop
.trax_main.147:
	lw	$f27, 148($sp)
	.loc	3 46 20
	j	.trax_main.151
	add_s	$6, $11, $f27
.trax_main.148:
	lw	$f29, 164($sp)
	.loc	3 47 13
	c_olt_s	$12, $f29
	bc1f	.trax_main.150.d
	mul_s	$24, $12, $f8
.trax_main.149:
	lw	$f10, 160($sp)
	mul_s	$11, $11, $f10
	.loc	3 49 27
	and_m	$12, $11, $f9
	mul_s	$12, $12, $f8
	.loc	3 49 32
	add_s	$11, $11, $12
	lw	$f2, 152($sp)
	.loc	3 49 50
	j	.trax_main.151
	mul_s	$6, $11, $f2
.trax_main.150:
	mul_s	$24, $12, $f8
.trax_main.150.d:
	.loc	3 51 20
	add_s	$6, $11, $24
.trax_main.151:
	.loc	3 54 71
	neg_s	$27, $6
	.loc	3 60 74
	j	.trax_main.153
	lw	$f0, 44($sp)
.trax_main.152:
	.loc	4 22 93
	add_s	$f1, $27, $2
	add_s	$f1, $f1, $6
	.loc	3 59 19
	add_s	$27, $f1, $f3
	lw	$f0, 44($sp)
.trax_main.153:
	lw	$f0, 44($sp)
	.loc	3 85 93
	mul_s	$f13, $f13, $f0
	.loc	3 60 18
	c_olt_s	$zero, $f13
	bc1f	.trax_main.159
	add_s	$f16, $8, $9
.trax_main.154:
	add_s	$f15, $f16, $10
	add_s	$f7, $f15, $f13
	.loc	3 44 21
	and_m	$f16, $f7, $f9
	lw	$f12, 168($sp)
	.loc	3 45 13
	c_olt_s	$f16, $f12
	bc1f	.trax_main.156
	nop
.trax_main.155:
	lw	$f27, 148($sp)
	add_s	$22, $f7, $f27
	.loc	3 46 20
	j	.trax_main.167
	lw	$9, 276($sp)
.trax_main.156:
	lw	$f29, 164($sp)
	.loc	3 47 13
	c_olt_s	$f16, $f29
	bc1f	.trax_main.158.d
	mul_s	$8, $f16, $f8
.trax_main.157:
	lw	$f10, 160($sp)
	mul_s	$f16, $f7, $f10
	.loc	3 49 27
	and_m	$8, $f16, $f9
	mul_s	$8, $8, $f8
	.loc	3 49 32
	add_s	$f18, $f16, $8
	lw	$f2, 152($sp)
	mul_s	$22, $f18, $f2
	.loc	3 49 50
	j	.trax_main.167
	lw	$9, 276($sp)
.trax_main.158:
	mul_s	$8, $f16, $f8
.trax_main.158.d:
	.loc	3 51 20
	add_s	$22, $f7, $8
	j	.trax_main.167
	lw	$9, 276($sp)
.trax_main.159:
	.loc	3 60 51
	c_olt_s	$f13, $zero
	bc1f	.trax_main.166
	add_s	$24, $8, $9
.trax_main.160:
	add_s	$24, $24, $10
	add_s	$24, $24, $f13
	.loc	3 54 71
	neg_s	$8, $24
	.loc	3 44 21
	and_m	$24, $8, $f9
	lw	$f12, 168($sp)
	.loc	3 45 13
	c_olt_s	$24, $f12
	bc1f	.trax_main.162
	nop
.trax_main.161:
	lw	$f27, 148($sp)
	.loc	3 46 20
	j	.trax_main.165
	add_s	$8, $8, $f27
.trax_main.162:
	lw	$f29, 164($sp)
	.loc	3 47 13
	c_olt_s	$24, $f29
	bc1f	.trax_main.164.d
	mul_s	$7, $24, $f8
.trax_main.163:
	lw	$f10, 160($sp)
	mul_s	$24, $8, $f10
	.loc	3 49 27
	and_m	$1, $24, $f9
	mul_s	$1, $1, $f8
	.loc	3 49 32
	add_s	$26, $24, $1
	lw	$f2, 152($sp)
	.loc	3 49 50
	j	.trax_main.165
	mul_s	$8, $26, $f2
.trax_main.164:
	mul_s	$7, $24, $f8
.trax_main.164.d:
	.loc	3 51 20
	add_s	$8, $8, $7
.trax_main.165:
	.loc	3 54 71
	neg_s	$22, $8
	.loc	3 60 74
	j	.trax_main.167
	lw	$9, 276($sp)
.trax_main.166:
	.loc	4 22 104
	add_s	$f11, $8, $9
	add_s	$f11, $f11, $10
	.loc	3 59 19
	add_s	$22, $f11, $f13
	lw	$9, 276($sp)
.trax_main.167:
	.loc	4 23 82
	sub_s	$8, $9, $23
	sw	$9, 276($sp)
	lw	$9, 272($sp)
	.loc	4 23 93
	sub_s	$10, $9, $27
	.loc	4 27 73
	mul_s	$9, $8, $8
	.loc	4 27 85
	mul_s	$12, $10, $10
	lw	$21, 268($sp)
	.loc	4 23 104
	sub_s	$11, $21, $22
	.loc	4 27 85
	add_s	$9, $9, $12
	.loc	4 27 97
	mul_s	$12, $11, $11
	add_s	$9, $9, $12
	FPINVSQRT	$12, $9
	.loc	10 58 18
	FPSQRT	$21, $9
	.loc	4 25 78
	mul_s	$9, $8, $12
	.loc	4 25 87
	mul_s	$24, $10, $12
	lw	$f4, 36($sp)
	.loc	4 27 73
	mul_s	$10, $f4, $9
	lw	$8, 40($sp)
	.loc	4 27 85
	mul_s	$13, $8, $24
	.loc	4 25 96
	mul_s	$26, $11, $12
	.loc	4 27 85
	add_s	$10, $10, $13
	lw	$f0, 44($sp)
	.loc	4 27 97
	mul_s	$11, $f0, $26
	add_s	$5, $10, $11
	.loc	11 75 16
	c_ole_s	$5, $zero
	bc1f	.trax_main.169
	nop
.trax_main.168:
	lw	$8, 128($sp)
	lw	$f7, 224($sp)
	lw	$16, 256($sp)
	lw	$19, 252($sp)
	j	.trax_main.246
	lw	$f31, 228($sp)
.trax_main.169:
	.loc	7 94 22
	and_m	$8, $9, $f9
	.loc	7 94 43
	and_m	$10, $24, $f9
	.loc	7 95 18
	c_ole_s	$10, $8
	bc1f	.trax_main.174
	sw	$5, 48($sp)
.trax_main.171:
	.loc	7 94 64
	and_m	$25, $26, $f9
	.loc	7 95 30
	c_ole_s	$25, $8
	bc1f	.trax_main.174.d
	and_m	$1, $26, $f9
.trax_main.172:
	j	.trax_main.175
	lw	$f20, 128($sp)
.trax_main.174:
	and_m	$1, $26, $f9
.trax_main.174.d:
	c_ole_s	$1, $10
	lw	$14, 220($sp)
	lw	$f27, 148($sp)
	move	$f20, $14
	movt	$f20, $f27, $fcc0
.trax_main.175:
	.loc	8 31 26
	sub_s	$2, $23, $23
	.loc	8 31 48
	sub_s	$5, $27, $27
	.loc	8 31 70
	sub_s	$4, $22, $22
	.loc	8 31 48
	add_s	$6, $2, $5
	.loc	8 31 92
	sub_s	$5, $9, $9
	.loc	8 31 70
	add_s	$6, $6, $4
	.loc	8 31 114
	sub_s	$4, $24, $24
	.loc	8 31 92
	add_s	$5, $6, $5
	.loc	8 31 136
	sub_s	$6, $26, $26
	.loc	8 31 114
	add_s	$4, $5, $4
	.loc	8 31 136
	add_s	$4, $4, $6
	.loc	8 32 17
	c_eq_s	$4, $zero
	bc1t	.trax_main.177.d
	.loc	8 32 48
	add_s	$2, $8, $10
.trax_main.176:
	.loc	8 32 17
	j	.trax_main.178
	lw	$25, 128($sp)
.trax_main.177:
	.loc	8 32 48
	add_s	$2, $8, $10
.trax_main.177.d:
	and_m	$4, $26, $f9
	.loc	8 32 65
	add_s	$4, $2, $4
	c_olt_s	$zero, $4
	lw	$f27, 148($sp)
	move	$25, $f27
	movf	$25, $zero, $fcc0
.trax_main.178:
	c_ole_s	$zero, $21
	lw	$f27, 148($sp)
	move	$5, $f27
	movf	$5, $zero, $fcc0
	lw	$f27, 128($sp)
	movz	$5, $f27, $25
	.loc	9 79 34
	bnez	$5, .trax_main.180.d
	FPINV	$f18, $26
.trax_main.179:
	lw	$8, 48($sp)
	lw	$9, 128($sp)
	lw	$16, 256($sp)
	lw	$19, 252($sp)
	j	.trax_main.245
	lw	$f27, 128($sp)
.trax_main.180:
	FPINV	$f18, $26
.trax_main.180.d:
	FPINV	$11, $24
	FPINV	$2, $9
	c_olt_s	$f18, $zero
	lw	$fp, 92($sp)
	lw	$f27, 128($sp)
	move	$14, $f27
	movt	$14, $fp, $fcc0
	sw	$14, 248($sp)
	c_olt_s	$11, $zero
	move	$f5, $f27
	movt	$f5, $fp, $fcc0
	sw	$f5, 244($sp)
	c_olt_s	$2, $zero
	move	$f5, $f27
	movt	$f5, $fp, $fcc0
	subu	$f17, $fp, $f5
	lw	$8, 244($sp)
	lw	$f4, 260($sp)
	sw	$f17, 232($sp)
	subu	$10, $f4, $8
	sw	$10, 236($sp)
	.loc	8 71 75
	addu	$14, $15, $f17
	lw	$8, 248($sp)
	lw	$f10, 264($sp)
	subu	$f2, $f10, $8
	sw	$f2, 240($sp)
	.loc	8 72 79
	addu	$1, $15, $10
	.loc	8 71 75
	LOAD	$25, $14, 0
	.loc	8 71 29
	addu	$f10, $15, $f5
	.loc	8 73 79
	addu	$f1, $15, $f2
	.loc	8 72 79
	LOAD	$4, $1, 0
	lw	$10, 244($sp)
	addu	$f15, $15, $10
	.loc	8 71 29
	LOAD	$f12, $f10, 0
	.loc	8 73 79
	LOAD	$f4, $f1, 0
	lw	$14, 248($sp)
	addu	$8, $15, $14
	.loc	8 72 34
	LOAD	$10, $f15, 1
	.loc	8 73 34
	LOAD	$8, $8, 2
	.loc	8 71 81
	sub_s	$6, $25, $23
	.loc	8 72 85
	sub_s	$f3, $4, $27
	.loc	8 71 35
	sub_s	$12, $f12, $23
	.loc	8 73 85
	sub_s	$f10, $f4, $22
	.loc	8 71 92
	mul_s	$f1, $6, $2
	.loc	8 72 39
	sub_s	$10, $10, $27
	.loc	8 72 96
	mul_s	$f7, $f3, $11
	.loc	8 73 39
	sub_s	$8, $8, $22
	.loc	8 71 46
	mul_s	$12, $12, $2
	.loc	8 73 96
	mul_s	$f15, $f10, $f18
	mul_s	$f6, $f1, $f19
	.loc	8 72 50
	mul_s	$10, $10, $11
	mul_s	$f7, $f7, $f19
	.loc	8 73 50
	mul_s	$8, $8, $f18
	FPMAX	$12, $12, $zero
	mul_s	$f10, $f15, $f19
	.loc	8 76 36
	FPMIN	$f11, $f6, $21
	.loc	8 75 36
	FPMAX	$10, $10, $12
	.loc	8 76 36
	FPMIN	$f12, $f7, $f11
	.loc	8 75 36
	FPMAX	$f11, $8, $10
	.loc	8 76 36
	FPMIN	$f12, $f10, $f12
	.loc	8 87 12
	c_ole_s	$f11, $f12
	bc1t	.trax_main.182.d
	.loc	5 10 25
	c_ole_s	$3, $f11
.trax_main.181:
	lw	$8, 48($sp)
	lw	$9, 128($sp)
	lw	$16, 256($sp)
	lw	$19, 252($sp)
	.loc	8 87 12
	j	.trax_main.245
	lw	$f27, 128($sp)
.trax_main.182:
	.loc	5 10 25
	c_ole_s	$3, $f11
.trax_main.182.d:
	bc1f	.trax_main.184.d
	xori	$f15, $f20, 1
.trax_main.183:
	lw	$8, 48($sp)
	lw	$9, 128($sp)
	lw	$16, 256($sp)
	lw	$19, 252($sp)
	j	.trax_main.245
	lw	$f27, 128($sp)
.trax_main.184:
	xori	$f15, $f20, 1
.trax_main.184.d:
	addiu	$13, $f20, 1
	xori	$f16, $f20, 2
	move	$4, $26
	movz	$4, $24, $f15
	lw	$f27, 128($sp)
	movz	$13, $f27, $f16
	movz	$4, $9, $f20
	addiu	$f13, $13, 1
	xori	$f17, $13, 2
	movz	$f13, $f27, $f17
	c_olt_s	$4, $zero
	move	$8, $f13
	movt	$8, $13, $fcc0
	movt	$13, $f13, $fcc0
	xori	$f17, $13, 1
	xori	$f10, $8, 1
	move	$f16, $26
	movz	$f16, $24, $f17
	movz	$26, $24, $f10
	movz	$f16, $9, $13
	movz	$26, $9, $8
	.loc	10 48 16
	div_s	$24, $f16, $4
	div_s	$6, $26, $4
	FPINV	$f30, $4
	xori	$9, $13, 1
	xori	$10, $f20, 1
	xori	$12, $8, 1
	move	$1, $22
	movz	$1, $27, $9
	move	$f1, $22
	movz	$f1, $27, $10
	move	$f6, $22
	movz	$f6, $27, $12
	movz	$1, $23, $13
	movz	$f1, $23, $f20
	movz	$f6, $23, $8
	.loc	9 89 39
	addiu	$26, $sp, 884
	lw	$f15, 128($sp)
	lw	$f16, 128($sp)
.trax_main.185:
	sll	$9, $f16, 3
	.loc	9 82 30
	addu	$9, $15, $9
	.loc	9 83 27
	LOAD	$f23, $9, 6
	.loc	9 85 21
	bgez	$f23, .trax_main.197
	nop
.trax_main.186:
	LOAD	$9, $9, 7
	sll	$10, $9, 3
	.loc	9 86 51
	addu	$10, $15, $10
	lw	$f17, 232($sp)
	.loc	8 71 75
	addu	$4, $10, $f17
	lw	$12, 236($sp)
	.loc	8 72 79
	addu	$25, $10, $12
	.loc	8 71 75
	LOAD	$12, $4, 0
	.loc	8 71 29
	addu	$5, $10, $f5
	lw	$f2, 240($sp)
	.loc	8 73 79
	addu	$7, $10, $f2
	.loc	8 72 79
	LOAD	$14, $25, 0
	lw	$f0, 244($sp)
	addu	$f3, $10, $f0
	.loc	8 71 29
	LOAD	$f4, $5, 0
	.loc	8 73 79
	LOAD	$f7, $7, 0
	lw	$f0, 248($sp)
	addu	$16, $10, $f0
	.loc	8 72 34
	LOAD	$f2, $f3, 1
	.loc	8 73 34
	LOAD	$f0, $16, 2
	.loc	8 71 81
	sub_s	$f10, $12, $23
	.loc	8 72 85
	sub_s	$12, $14, $27
	.loc	8 71 35
	sub_s	$f4, $f4, $23
	.loc	8 73 85
	sub_s	$10, $f7, $22
	.loc	8 71 92
	mul_s	$f7, $f10, $2
	.loc	8 72 39
	sub_s	$f2, $f2, $27
	.loc	8 72 96
	mul_s	$12, $12, $11
	.loc	8 73 39
	sub_s	$f0, $f0, $22
	.loc	8 71 46
	mul_s	$f4, $f4, $2
	.loc	8 73 96
	mul_s	$14, $10, $f18
	mul_s	$10, $f7, $f19
	.loc	8 72 50
	mul_s	$f2, $f2, $11
	mul_s	$12, $12, $f19
	.loc	8 73 50
	mul_s	$f0, $f0, $f18
	FPMAX	$f4, $f4, $zero
	mul_s	$14, $14, $f19
	.loc	8 76 36
	FPMIN	$10, $10, $21
	.loc	8 75 36
	FPMAX	$f2, $f2, $f4
	.loc	8 76 36
	FPMIN	$10, $12, $10
	.loc	8 75 36
	FPMAX	$f7, $f0, $f2
	.loc	8 76 36
	FPMIN	$10, $14, $10
	c_ole_s	$f7, $10
	movf	$f7, $3, $fcc0
	.loc	9 88 17
	c_olt_s	$f7, $3
	bc1f	.trax_main.191.d
	.loc	9 93 17
	c_olt_s	$f7, $3
.trax_main.188:
	.loc	8 71 75
	LOAD	$f4, $4, 8
	.loc	8 72 79
	LOAD	$14, $25, 8
	.loc	8 71 29
	LOAD	$12, $5, 8
	.loc	8 73 79
	LOAD	$10, $7, 8
	.loc	8 72 34
	LOAD	$f2, $f3, 9
	.loc	8 73 34
	LOAD	$f0, $16, 10
	.loc	8 71 81
	sub_s	$f11, $f4, $23
	.loc	8 72 85
	sub_s	$f10, $14, $27
	.loc	8 71 35
	sub_s	$f4, $12, $23
	.loc	8 73 85
	sub_s	$10, $10, $22
	.loc	8 71 92
	mul_s	$14, $f11, $2
	.loc	8 72 39
	sub_s	$f2, $f2, $27
	.loc	8 72 96
	mul_s	$12, $f10, $11
	.loc	8 73 39
	sub_s	$f0, $f0, $22
	.loc	8 71 46
	mul_s	$f4, $f4, $2
	.loc	8 73 96
	mul_s	$f10, $10, $f18
	mul_s	$10, $14, $f19
	.loc	8 72 50
	mul_s	$f2, $f2, $11
	mul_s	$12, $12, $f19
	.loc	8 73 50
	mul_s	$f0, $f0, $f18
	FPMAX	$f4, $f4, $zero
	mul_s	$14, $f10, $f19
	.loc	8 76 36
	FPMIN	$f10, $10, $21
	.loc	8 75 36
	FPMAX	$f2, $f2, $f4
	.loc	8 76 36
	FPMIN	$f4, $12, $f10
	.loc	8 75 36
	FPMAX	$12, $f0, $f2
	.loc	8 76 36
	FPMIN	$14, $14, $f4
	c_ole_s	$12, $14
	movf	$12, $3, $fcc0
	.loc	9 88 23
	c_olt_s	$12, $3
	bc1f	.trax_main.191
	addiu	$14, $9, 1
.trax_main.190:
	sll	$25, $f15, 2
	.loc	9 89 23
	addu	$25, $26, $25
	sw	$14, 0($25)
	addiu	$f15, $f15, 1
	.loc	9 90 24
	j	.trax_main.185
	move	$f16, $9
.trax_main.191:
	.loc	9 93 17
	c_olt_s	$f7, $3
.trax_main.191.d:
	bc1t	.trax_main.196.d
	addiu	$f16, $9, 1
.trax_main.193:
	LOAD	$14, $4, 8
	LOAD	$12, $25, 8
	LOAD	$25, $5, 8
	LOAD	$10, $7, 8
	LOAD	$4, $f3, 9
	LOAD	$5, $16, 10
	sub_s	$14, $14, $23
	sub_s	$f2, $12, $27
	sub_s	$f0, $25, $23
	sub_s	$12, $10, $22
	mul_s	$14, $14, $2
	sub_s	$7, $4, $27
	mul_s	$10, $f2, $11
	sub_s	$f4, $5, $22
	mul_s	$f0, $f0, $2
	mul_s	$25, $12, $f18
	mul_s	$12, $14, $f19
	mul_s	$7, $7, $11
	mul_s	$10, $10, $f19
	mul_s	$f2, $f4, $f18
	FPMAX	$f3, $f0, $zero
	mul_s	$14, $25, $f19
	FPMIN	$12, $12, $21
	FPMAX	$f4, $7, $f3
	FPMIN	$12, $10, $12
	FPMAX	$10, $f2, $f4
	FPMIN	$12, $14, $12
	c_ole_s	$10, $12
	movf	$10, $3, $fcc0
	.loc	9 93 23
	c_olt_s	$10, $3
	bc1t	.trax_main.196.d
	addiu	$f16, $9, 1
.trax_main.195:
	lw	$16, 256($sp)
	j	.trax_main.242
	lw	$19, 252($sp)
.trax_main.196:
	addiu	$f16, $9, 1
.trax_main.196.d:
	c_olt_s	$f7, $3
	.loc	9 94 24
	j	.trax_main.185
	movt	$f16, $9, $fcc0
.trax_main.197:
	.loc	9 98 33
	blez	$f23, .trax_main.199
	.loc	9 84 27
	LOAD	$f3, $9, 7
.trax_main.198:
	move	$4, $f3
	lw	$5, 128($sp)
	move	$f7, $f3
	move	$fp, $f3
	.loc	9 98 33
	j	.trax_main.200
	move	$f31, $f3
.trax_main.199:
	lw	$16, 256($sp)
	j	.trax_main.242
	lw	$19, 252($sp)
.trax_main.200:
	.loc	7 184 34
	addu	$f13, $f7, $8
	.loc	7 184 50
	addu	$f17, $f7, $f20
	.loc	7 184 18
	addu	$f10, $f7, $13
	.loc	7 187 43
	LOAD	$10, $f13, 6
	.loc	7 185 43
	LOAD	$9, $f13, 0
	.loc	7 186 63
	LOAD	$12, $f17, 3
	.loc	7 185 63
	LOAD	$14, $f17, 0
	.loc	7 187 63
	LOAD	$25, $f17, 6
	.loc	7 186 43
	LOAD	$7, $f13, 3
	.loc	7 186 23
	LOAD	$f0, $f10, 3
	.loc	7 185 23
	LOAD	$f2, $f10, 0
	.loc	7 187 23
	LOAD	$f4, $f10, 6
	.loc	7 191 54
	sub_s	$f16, $10, $9
	.loc	7 191 102
	sub_s	$f17, $12, $14
	.loc	7 191 65
	sub_s	$10, $25, $14
	.loc	7 191 91
	sub_s	$f11, $7, $9
	.loc	7 191 80
	sub_s	$f10, $f0, $f2
	.loc	7 191 43
	sub_s	$f12, $f4, $f2
	.loc	4 31 21
	mul_s	$9, $f16, $f17
	.loc	4 31 33
	mul_s	$12, $10, $f11
	.loc	4 31 44
	mul_s	$10, $10, $f10
	.loc	4 31 56
	mul_s	$14, $f12, $f17
	.loc	4 31 33
	sub_s	$9, $9, $12
	.loc	4 31 56
	sub_s	$10, $10, $14
	.loc	4 31 67
	mul_s	$f17, $f12, $f11
	.loc	4 31 79
	mul_s	$12, $f16, $f10
	.loc	4 27 73
	mul_s	$9, $9, $9
	.loc	4 27 85
	mul_s	$10, $10, $10
	.loc	4 31 79
	sub_s	$12, $f17, $12
	.loc	4 27 85
	add_s	$f17, $9, $10
	.loc	4 27 97
	mul_s	$9, $12, $12
	add_s	$9, $f17, $9
	.loc	7 192 29
	c_eq_s	$9, $zero
	bc1f	.trax_main.202.d
	addu	$f16, $f31, $f20
.trax_main.201:
	lw	$16, 256($sp)
	j	.trax_main.239
	lw	$19, 252($sp)
.trax_main.202:
	addu	$f16, $f31, $f20
.trax_main.202.d:
	LOAD	$9, $f16, 6
	LOAD	$f16, $f16, 3
	addu	$f10, $f31, $13
	addu	$f17, $f31, $8
	LOAD	$10, $f10, 6
	LOAD	$12, $f17, 3
	LOAD	$f17, $f17, 6
	LOAD	$f13, $f10, 3
	.loc	7 197 58
	sub_s	$14, $9, $f1
	.loc	7 196 58
	sub_s	$f16, $f16, $f1
	.loc	7 197 22
	sub_s	$9, $10, $1
	.loc	7 200 29
	mul_s	$10, $24, $14
	.loc	7 196 40
	sub_s	$12, $12, $f6
	.loc	7 199 51
	mul_s	$7, $6, $f16
	.loc	7 197 40
	sub_s	$f0, $f17, $f6
	.loc	7 200 51
	mul_s	$14, $6, $14
	.loc	7 196 22
	sub_s	$f2, $f13, $1
	.loc	7 199 29
	mul_s	$f10, $24, $f16
	.loc	7 200 29
	sub_s	$25, $9, $10
	.loc	7 199 51
	sub_s	$9, $12, $7
	.loc	7 200 51
	sub_s	$f4, $f0, $14
	.loc	7 199 29
	sub_s	$7, $f2, $f10
	.loc	7 143 19
	mul_s	$12, $25, $9
	.loc	7 143 27
	mul_s	$f0, $f4, $7
	sub_s	$19, $12, $f0
	.loc	7 144 23
	c_eq_s	$19, $zero
	bc1f	.trax_main.205
	.loc	7 133 26
	mul_s	$10, $f14, $25
.trax_main.204:
	.loc	7 133 44
	mul_s	$14, $f14, $9
	.loc	7 133 26
	mul_s	$f11, $f14, $f4
	.loc	7 133 44
	mul_s	$f10, $f14, $7
	.loc	7 134 27
	sub_s	$f2, $10, $25
	.loc	7 134 47
	sub_s	$f12, $14, $9
	.loc	7 134 27
	sub_s	$f16, $f11, $f4
	.loc	7 134 47
	sub_s	$f17, $f10, $7
	.loc	7 134 27
	sub_s	$19, $10, $f2
	.loc	7 134 47
	sub_s	$10, $14, $f12
	.loc	7 134 27
	sub_s	$16, $f11, $f16
	.loc	7 134 47
	sub_s	$f13, $f10, $f17
	.loc	7 135 20
	sub_s	$25, $25, $19
	.loc	7 136 34
	mul_s	$f2, $19, $10
	.loc	7 135 20
	sub_s	$f16, $f4, $16
	.loc	7 136 34
	mul_s	$14, $16, $f13
	.loc	7 135 33
	sub_s	$9, $9, $10
	.loc	7 136 34
	sub_s	$12, $12, $f2
	.loc	7 136 45
	mul_s	$10, $25, $10
	.loc	7 135 33
	sub_s	$f17, $7, $f13
	.loc	7 136 34
	sub_s	$7, $f0, $14
	.loc	7 136 45
	mul_s	$f0, $f16, $f13
	sub_s	$10, $12, $10
	.loc	7 136 56
	mul_s	$14, $19, $9
	.loc	7 136 45
	sub_s	$12, $7, $f0
	.loc	7 136 56
	mul_s	$7, $16, $f17
	.loc	7 136 17
	mul_s	$9, $25, $9
	.loc	7 136 56
	sub_s	$10, $10, $14
	.loc	7 136 17
	mul_s	$14, $f16, $f17
	.loc	7 136 56
	sub_s	$12, $12, $7
	sub_s	$9, $9, $10
	sub_s	$10, $14, $12
	.loc	7 145 60
	sub_s	$19, $9, $10
.trax_main.205:
	addu	$10, $4, $f20
	LOAD	$9, $10, 0
	LOAD	$10, $10, 6
	addu	$f12, $4, $13
	addu	$12, $4, $8
	LOAD	$7, $f12, 0
	LOAD	$14, $12, 6
	LOAD	$12, $12, 0
	LOAD	$f16, $f12, 6
	.loc	7 195 58
	sub_s	$25, $9, $f1
	sub_s	$f17, $10, $f1
	.loc	7 195 22
	sub_s	$9, $7, $1
	.loc	7 198 29
	mul_s	$10, $24, $25
	sub_s	$14, $14, $f6
	mul_s	$7, $6, $f17
	.loc	7 195 40
	sub_s	$f2, $12, $f6
	.loc	7 198 51
	mul_s	$25, $6, $25
	sub_s	$f4, $f16, $1
	mul_s	$f10, $24, $f17
	.loc	7 198 29
	sub_s	$f0, $9, $10
	sub_s	$12, $14, $7
	.loc	7 198 51
	sub_s	$16, $f2, $25
	sub_s	$f4, $f4, $f10
	.loc	7 143 19
	mul_s	$7, $f0, $12
	.loc	7 143 27
	mul_s	$25, $16, $f4
	sub_s	$9, $7, $25
	.loc	7 144 23
	c_eq_s	$9, $zero
	bc1f	.trax_main.208.d
	addu	$10, $fp, $f20
.trax_main.207:
	.loc	7 133 26
	mul_s	$9, $f14, $f0
	mul_s	$10, $f14, $12
	mul_s	$f16, $f14, $16
	mul_s	$f12, $f14, $f4
	.loc	7 134 27
	sub_s	$14, $9, $f0
	sub_s	$f2, $10, $12
	sub_s	$f10, $f16, $16
	sub_s	$f17, $f12, $f4
	sub_s	$9, $9, $14
	sub_s	$14, $10, $f2
	sub_s	$f27, $f16, $f10
	sub_s	$f17, $f12, $f17
	.loc	7 135 20
	sub_s	$f0, $f0, $9
	.loc	7 136 34
	mul_s	$f10, $9, $14
	.loc	7 135 20
	sub_s	$f16, $16, $f27
	.loc	7 136 34
	mul_s	$f2, $f27, $f17
	sub_s	$10, $12, $14
	sub_s	$7, $7, $f10
	.loc	7 136 45
	mul_s	$14, $f0, $14
	sub_s	$12, $f4, $f17
	.loc	7 136 34
	sub_s	$f2, $25, $f2
	.loc	7 136 45
	mul_s	$f4, $f16, $f17
	sub_s	$14, $7, $14
	.loc	7 136 56
	mul_s	$25, $9, $10
	.loc	7 136 45
	sub_s	$9, $f2, $f4
	.loc	7 136 56
	mul_s	$7, $f27, $12
	.loc	7 136 17
	mul_s	$10, $f0, $10
	.loc	7 136 56
	sub_s	$14, $14, $25
	.loc	7 136 17
	mul_s	$12, $f16, $12
	.loc	7 136 56
	sub_s	$9, $9, $7
	sub_s	$10, $10, $14
	sub_s	$9, $12, $9
	.loc	7 145 60
	sub_s	$9, $10, $9
.trax_main.208:
	addu	$10, $fp, $f20
.trax_main.208.d:
	LOAD	$12, $10, 3
	LOAD	$14, $10, 0
	addu	$f16, $fp, $13
	addu	$10, $fp, $8
	LOAD	$7, $f16, 3
	LOAD	$f0, $10, 0
	LOAD	$25, $10, 3
	LOAD	$10, $f16, 0
	sub_s	$f2, $12, $f1
	sub_s	$14, $14, $f1
	sub_s	$12, $7, $1
	mul_s	$7, $24, $f2
	sub_s	$f0, $f0, $f6
	mul_s	$f4, $6, $14
	sub_s	$f10, $25, $f6
	mul_s	$f2, $6, $f2
	sub_s	$10, $10, $1
	mul_s	$14, $24, $14
	sub_s	$f27, $12, $7
	sub_s	$25, $f0, $f4
	sub_s	$16, $f10, $f2
	sub_s	$12, $10, $14
	.loc	7 143 19
	mul_s	$f4, $f27, $25
	.loc	7 143 27
	mul_s	$f0, $16, $12
	sub_s	$7, $f4, $f0
	.loc	7 144 23
	c_eq_s	$7, $zero
	bc1f	.trax_main.211
	mul_s	$10, $f14, $f27
.trax_main.210:
	mul_s	$14, $f14, $25
	mul_s	$f17, $f14, $16
	mul_s	$f2, $f14, $12
	sub_s	$7, $10, $f27
	sub_s	$f10, $14, $25
	sub_s	$f11, $f17, $16
	sub_s	$f12, $f2, $12
	sub_s	$7, $10, $7
	sub_s	$14, $14, $f10
	sub_s	$f16, $f17, $f11
	sub_s	$f10, $f2, $f12
	sub_s	$f27, $f27, $7
	.loc	7 136 34
	mul_s	$f11, $7, $14
	sub_s	$16, $16, $f16
	mul_s	$f2, $f16, $f10
	sub_s	$10, $25, $14
	sub_s	$25, $f4, $f11
	.loc	7 136 45
	mul_s	$14, $f27, $14
	sub_s	$12, $12, $f10
	.loc	7 136 34
	sub_s	$f0, $f0, $f2
	.loc	7 136 45
	mul_s	$f2, $16, $f10
	sub_s	$14, $25, $14
	.loc	7 136 56
	mul_s	$7, $7, $10
	.loc	7 136 45
	sub_s	$25, $f0, $f2
	.loc	7 136 56
	mul_s	$f0, $f16, $12
	.loc	7 136 17
	mul_s	$10, $f27, $10
	.loc	7 136 56
	sub_s	$14, $14, $7
	.loc	7 136 17
	mul_s	$12, $16, $12
	.loc	7 136 56
	sub_s	$25, $25, $f0
	sub_s	$10, $10, $14
	sub_s	$12, $12, $25
	.loc	7 145 60
	sub_s	$7, $10, $12
.trax_main.211:
	.loc	7 204 14
	c_olt_s	$19, $zero
	bc1t	.trax_main.218
	.loc	7 204 26
	c_olt_s	$9, $zero
.trax_main.213:
	bc1t	.trax_main.218
	.loc	7 204 38
	c_olt_s	$7, $zero
.trax_main.215:
	bc1f	.trax_main.225.d
	.loc	7 206 21
	add_s	$10, $19, $9
.trax_main.218:
	.loc	7 204 52
	c_olt_s	$zero, $19
	bc1f	.trax_main.220.d
	.loc	7 204 64
	c_olt_s	$zero, $9
.trax_main.219:
	lw	$16, 256($sp)
	.loc	7 204 52
	j	.trax_main.239
	lw	$19, 252($sp)
.trax_main.220:
	.loc	7 204 64
	c_olt_s	$zero, $9
.trax_main.220.d:
	bc1f	.trax_main.222.d
	.loc	7 204 76
	c_olt_s	$zero, $7
.trax_main.221:
	lw	$16, 256($sp)
	.loc	7 204 64
	j	.trax_main.239
	lw	$19, 252($sp)
.trax_main.222:
	.loc	7 204 76
	c_olt_s	$zero, $7
.trax_main.222.d:
	bc1f	.trax_main.225.d
	.loc	7 206 21
	add_s	$10, $19, $9
.trax_main.223:
	lw	$16, 256($sp)
	.loc	7 204 76
	j	.trax_main.239
	lw	$19, 252($sp)
.trax_main.225:
	.loc	7 206 21
	add_s	$10, $19, $9
.trax_main.225.d:
	.loc	7 206 25
	add_s	$25, $10, $7
	.loc	7 207 17
	and_m	$10, $25, $f9
	.loc	7 207 24
	c_olt_s	$zero, $10
	bc1t	.trax_main.227.d
	.loc	7 211 22
	c_olt_s	$25, $zero
.trax_main.226:
	lw	$16, 256($sp)
	.loc	7 207 24
	j	.trax_main.239
	lw	$19, 252($sp)
.trax_main.227:
	.loc	7 211 22
	c_olt_s	$25, $zero
.trax_main.227.d:
	bc1f	.trax_main.229
	mul	$10, $5, $20
.trax_main.228:
	addu	$10, $f3, $10
	addu	$10, $10, $f20
	LOAD	$12, $10, 0
	LOAD	$14, $10, 3
	LOAD	$10, $10, 6
	sub_s	$12, $12, $f1
	sub_s	$14, $14, $f1
	mul_s	$12, $f30, $12
	mul_s	$14, $f30, $14
	sub_s	$f0, $10, $f1
	mul_s	$10, $19, $12
	mul_s	$12, $9, $14
	mul_s	$14, $f30, $f0
	add_s	$10, $10, $12
	mul_s	$12, $7, $14
	add_s	$10, $10, $12
	.loc	7 211 30
	j	.trax_main.230
	neg_s	$10, $10
.trax_main.229:
	mul	$f4, $5, $20
	addu	$f4, $f3, $f4
	addu	$f0, $f4, $f20
	LOAD	$f4, $f0, 0
	LOAD	$f2, $f0, 3
	LOAD	$f0, $f0, 6
	sub_s	$f10, $f4, $f1
	sub_s	$f4, $f2, $f1
	.loc	7 209 24
	mul_s	$f10, $f30, $f10
	.loc	7 209 41
	mul_s	$f11, $f30, $f4
	sub_s	$f2, $f0, $f1
	.loc	7 210 26
	mul_s	$f10, $19, $f10
	.loc	7 210 35
	mul_s	$f11, $9, $f11
	.loc	7 209 58
	mul_s	$f4, $f30, $f2
	.loc	7 210 35
	add_s	$f2, $f10, $f11
	.loc	7 210 44
	mul_s	$f4, $7, $f4
	add_s	$10, $f2, $f4
.trax_main.230:
	.loc	7 212 30
	neg_s	$12, $25
	c_olt_s	$25, $zero
	movf	$12, $25, $fcc0
	mul_s	$f0, $zero, $12
	.loc	7 213 23
	c_olt_s	$f0, $10
	bc1t	.trax_main.232.d
	.loc	7 213 42
	mul_s	$f0, $21, $12
.trax_main.231:
	lw	$16, 256($sp)
	.loc	7 213 23
	j	.trax_main.239
	lw	$19, 252($sp)
.trax_main.232:
	.loc	7 213 42
	mul_s	$f0, $21, $12
.trax_main.232.d:
	c_ole_s	$10, $f0
	bc1t	.trax_main.234.d
	mul	$f0, $5, $20
.trax_main.233:
	lw	$16, 256($sp)
	j	.trax_main.239
	lw	$19, 252($sp)
.trax_main.234:
	mul	$f0, $5, $20
.trax_main.234.d:
	addu	$f11, $f3, $f0
	addu	$14, $f11, $f20
	LOAD	$f2, $14, 0
	LOAD	$f4, $14, 3
	LOAD	$f10, $14, 6
	addu	$f0, $f11, $8
	LOAD	$f17, $f0, 0
	LOAD	$f13, $f0, 3
	addu	$10, $f11, $13
	LOAD	$f0, $f0, 6
	sub_s	$f16, $f2, $f1
	sub_s	$f4, $f4, $f1
	LOAD	$f11, $10, 0
	LOAD	$f12, $10, 3
	sub_s	$16, $f10, $f1
	LOAD	$f27, $10, 6
	sub_s	$f10, $f17, $f6
	mul_s	$f17, $6, $f16
	sub_s	$10, $f13, $f6
	mul_s	$14, $6, $f4
	sub_s	$f29, $f0, $f6
	mul_s	$f13, $6, $16
	mul_s	$f0, $f30, $f16
	mul_s	$12, $f30, $f4
	sub_s	$f11, $f11, $1
	mul_s	$f16, $24, $f16
	sub_s	$f12, $f12, $1
	mul_s	$f2, $24, $f4
	sub_s	$f21, $f10, $f17
	sub_s	$14, $10, $14
	mul_s	$f4, $f30, $16
	sub_s	$f10, $f27, $1
	mul_s	$f17, $24, $16
	sub_s	$10, $f29, $f13
	.loc	7 219 38
	and_m	$f13, $f0, $f9
	.loc	7 219 49
	and_m	$16, $12, $f9
	sub_s	$f11, $f11, $f16
	sub_s	$f2, $f12, $f2
	.loc	7 221 38
	and_m	$f16, $f21, $f9
	.loc	7 221 49
	and_m	$14, $14, $f9
	.loc	7 219 49
	FPMAX	$f12, $f13, $16
	.loc	7 219 61
	and_m	$f13, $f4, $f9
	sub_s	$f10, $f10, $f17
	.loc	7 221 49
	FPMAX	$14, $f16, $14
	.loc	7 221 61
	and_m	$10, $10, $f9
	.loc	7 219 61
	FPMAX	$f27, $f12, $f13
	.loc	7 220 38
	and_m	$f11, $f11, $f9
	.loc	7 220 49
	and_m	$f13, $f2, $f9
	.loc	7 221 61
	FPMAX	$f12, $14, $10
	.loc	7 220 49
	FPMAX	$f2, $f11, $f13
	.loc	7 220 61
	and_m	$f11, $f10, $f9
	.loc	7 224 49
	add_s	$f10, $f12, $f27
	.loc	7 220 61
	FPMAX	$10, $f2, $f11
	lw	$16, 256($sp)
	mul_s	$14, $16, $10
	mul_s	$f2, $18, $f10
	.loc	7 223 49
	add_s	$f10, $10, $f27
	FPINV	$25, $25
	.loc	7 225 56
	mul_s	$14, $14, $f12
	.loc	7 225 75
	mul_s	$10, $f2, $10
	mul_s	$f2, $18, $f10
	add_s	$10, $14, $10
	.loc	7 225 94
	mul_s	$14, $f2, $f12
	.loc	7 226 37
	and_m	$f2, $19, $f9
	.loc	7 226 47
	and_m	$f10, $9, $f9
	FPMAX	$f2, $f2, $f10
	.loc	7 226 58
	and_m	$f10, $7, $f9
	.loc	7 225 94
	add_s	$14, $10, $14
	.loc	7 226 58
	FPMAX	$10, $f2, $f10
	mul_s	$f2, $17, $10
	lw	$f10, 140($sp)
	mul_s	$f10, $f10, $14
	.loc	7 227 55
	mul_s	$14, $f2, $f27
	.loc	7 227 74
	mul_s	$f2, $f10, $f27
	mul_s	$f10, $17, $f27
	mul_s	$f0, $19, $f0
	mul_s	$f11, $9, $12
	add_s	$9, $14, $f2
	.loc	7 227 93
	mul_s	$10, $f10, $10
	add_s	$f0, $f0, $f11
	mul_s	$7, $7, $f4
	add_s	$9, $9, $10
	add_s	$7, $f0, $7
	lw	$19, 252($sp)
	mul_s	$9, $19, $9
	.loc	7 227 108
	and_m	$12, $25, $f9
	.loc	7 216 26
	mul_s	$10, $7, $25
	.loc	7 227 108
	mul_s	$9, $9, $12
	.loc	7 228 19
	c_olt_s	$9, $10
	bc1f	.trax_main.239
	.loc	5 10 25
	c_olt_s	$10, $3
.trax_main.236:
	bc1f	.trax_main.239.d
	addiu	$5, $5, 1
.trax_main.237:
	lw	$8, 48($sp)
	lw	$9, 148($sp)
	j	.trax_main.245
	lw	$f27, 128($sp)
.trax_main.239:
	addiu	$5, $5, 1
.trax_main.239.d:
	addiu	$f7, $f7, 11
	addiu	$f31, $f31, 11
	addiu	$4, $4, 11
	.loc	9 98 33
	beq	$5, $f23, .trax_main.242
	addiu	$fp, $fp, 11
.trax_main.240:
	sw	$19, 252($sp)
	j	.trax_main.200
	sw	$16, 256($sp)
.trax_main.242:
	.loc	9 103 19
	bnez	$f15, .trax_main.244.d
	sll	$9, $f15, 2
.trax_main.243:
	lw	$8, 48($sp)
	lw	$9, 128($sp)
	j	.trax_main.245
	lw	$f27, 128($sp)
.trax_main.244:
	sll	$9, $f15, 2
.trax_main.244.d:
	addu	$9, $26, $9
	.loc	9 105 22
	lw	$f16, -4($9)
	addiu	$f15, $f15, -1
	sw	$19, 252($sp)
	j	.trax_main.185
	sw	$16, 256($sp)
.trax_main.245:
	lw	$f27, 128($sp)
	movn	$8, $f27, $9
	lw	$f7, 224($sp)
	lw	$f31, 228($sp)
.trax_main.246:
	lw	$f7, 224($sp)
	lw	$f31, 228($sp)
	.loc	7 95 18
	c_ole_s	$f7, $f31
	bc1f	.trax_main.251
	and_m	$f10, $f28, $f9
.trax_main.248:
	lw	$f31, 228($sp)
	.loc	7 95 30
	c_ole_s	$f10, $f31
	bc1f	.trax_main.251.d
	and_m	$f12, $f28, $f9
.trax_main.249:
	j	.trax_main.252
	lw	$12, 128($sp)
.trax_main.251:
	and_m	$f12, $f28, $f9
.trax_main.251.d:
	lw	$f7, 224($sp)
	c_ole_s	$f12, $f7
	lw	$14, 220($sp)
	lw	$f27, 148($sp)
	move	$12, $14
	movt	$12, $f27, $fcc0
.trax_main.252:
	xori	$f12, $12, 1
	addiu	$4, $12, 1
	xori	$f15, $12, 2
	lw	$f2, 16($sp)
	move	$f13, $f28
	movz	$f13, $f2, $f12
	lw	$f27, 128($sp)
	movz	$4, $f27, $f15
	lw	$f29, 12($sp)
	movz	$f13, $f29, $12
	addiu	$2, $4, 1
	xori	$f15, $4, 2
	movz	$2, $f27, $f15
	c_olt_s	$f13, $zero
	move	$f18, $4
	movt	$f18, $2, $fcc0
	movt	$2, $4, $fcc0
	xori	$f16, $f18, 1
	xori	$f2, $2, 1
	lw	$9, 16($sp)
	move	$f15, $f28
	movz	$f15, $9, $f16
	movz	$f28, $9, $f2
	movz	$f15, $f29, $f18
	movz	$f28, $f29, $2
	.loc	10 48 16
	div_s	$f17, $f15, $f13
	div_s	$f15, $f28, $f13
	.loc	7 184 50
	addu	$13, $f22, $12
	.loc	7 187 63
	LOAD	$9, $13, 6
	.loc	7 186 63
	LOAD	$f7, $13, 3
	.loc	7 184 18
	addu	$24, $f22, $f18
	xori	$10, $12, 1
	.loc	7 184 34
	addu	$26, $f22, $2
	.loc	7 187 23
	LOAD	$14, $24, 6
	move	$27, $f25
	movz	$27, $f26, $10
	.loc	7 186 43
	LOAD	$25, $26, 3
	.loc	7 187 43
	LOAD	$f16, $26, 6
	.loc	7 186 23
	LOAD	$11, $24, 3
	xori	$10, $f18, 1
	movz	$27, $f24, $12
	xori	$12, $2, 1
	move	$1, $f25
	movz	$1, $f26, $10
	.loc	7 197 58
	sub_s	$9, $9, $27
	movz	$f25, $f26, $12
	.loc	7 196 58
	sub_s	$10, $f7, $27
	movz	$1, $f24, $f18
	movz	$f25, $f24, $2
	.loc	7 197 22
	sub_s	$12, $14, $1
	.loc	7 200 29
	mul_s	$14, $f17, $9
	.loc	7 196 40
	sub_s	$25, $25, $f25
	.loc	7 199 51
	mul_s	$2, $f15, $10
	.loc	7 197 40
	sub_s	$4, $f16, $f25
	.loc	7 200 51
	mul_s	$5, $f15, $9
	.loc	7 196 22
	sub_s	$11, $11, $1
	.loc	7 199 29
	mul_s	$6, $f17, $10
	.loc	7 200 29
	sub_s	$f18, $12, $14
	.loc	7 199 51
	sub_s	$14, $25, $2
	.loc	7 200 51
	sub_s	$25, $4, $5
	.loc	7 199 29
	sub_s	$6, $11, $6
	.loc	7 143 19
	mul_s	$12, $f18, $14
	.loc	7 143 27
	mul_s	$f7, $25, $6
	sub_s	$11, $12, $f7
	.loc	7 144 23
	c_eq_s	$11, $zero
	bc1f	.trax_main.255
	nop
.trax_main.254:
	.loc	7 133 26
	mul_s	$11, $f14, $f18
	.loc	7 133 44
	mul_s	$2, $f14, $14
	.loc	7 133 26
	mul_s	$4, $f14, $25
	.loc	7 133 44
	mul_s	$5, $f14, $6
	.loc	7 134 27
	sub_s	$7, $11, $f18
	.loc	7 134 47
	sub_s	$f0, $2, $14
	.loc	7 134 27
	sub_s	$f1, $4, $25
	.loc	7 134 47
	sub_s	$f2, $5, $6
	.loc	7 134 27
	sub_s	$11, $11, $7
	.loc	7 134 47
	sub_s	$f0, $2, $f0
	.loc	7 134 27
	sub_s	$f16, $4, $f1
	.loc	7 134 47
	sub_s	$7, $5, $f2
	.loc	7 135 20
	sub_s	$2, $f18, $11
	.loc	7 136 34
	mul_s	$f1, $11, $f0
	.loc	7 135 20
	sub_s	$4, $25, $f16
	.loc	7 136 34
	mul_s	$f2, $f16, $7
	.loc	7 135 33
	sub_s	$5, $14, $f0
	.loc	7 136 34
	sub_s	$f1, $12, $f1
	.loc	7 136 45
	mul_s	$f0, $2, $f0
	.loc	7 135 33
	sub_s	$12, $6, $7
	.loc	7 136 34
	sub_s	$f2, $f7, $f2
	.loc	7 136 45
	mul_s	$f3, $4, $7
	sub_s	$7, $f1, $f0
	.loc	7 136 56
	mul_s	$f0, $11, $5
	.loc	7 136 45
	sub_s	$11, $f2, $f3
	.loc	7 136 56
	mul_s	$f1, $f16, $12
	.loc	7 136 17
	mul_s	$2, $2, $5
	.loc	7 136 56
	sub_s	$5, $7, $f0
	.loc	7 136 17
	mul_s	$12, $4, $12
	.loc	7 136 56
	sub_s	$11, $11, $f1
	sub_s	$2, $2, $5
	sub_s	$11, $12, $11
	.loc	7 145 60
	sub_s	$11, $2, $11
.trax_main.255:
	.loc	7 185 63
	LOAD	$13, $13, 0
	.loc	7 185 23
	LOAD	$12, $24, 0
	.loc	7 185 43
	LOAD	$24, $26, 0
	.loc	7 195 58
	sub_s	$13, $13, $27
	.loc	7 195 22
	sub_s	$12, $12, $1
	.loc	7 198 29
	mul_s	$26, $f17, $13
	.loc	7 195 40
	sub_s	$24, $24, $f25
	.loc	7 198 51
	mul_s	$27, $f15, $13
	.loc	7 198 29
	sub_s	$26, $12, $26
	.loc	7 198 51
	sub_s	$27, $24, $27
	.loc	7 143 19
	mul_s	$12, $26, $25
	.loc	7 143 27
	mul_s	$f3, $27, $f18
	sub_s	$24, $12, $f3
	.loc	7 144 23
	c_eq_s	$24, $zero
	bc1f	.trax_main.258
	nop
.trax_main.257:
	.loc	7 133 26
	mul_s	$24, $f14, $26
	mul_s	$1, $f14, $25
	mul_s	$f15, $f14, $27
	mul_s	$f16, $f14, $f18
	.loc	7 134 27
	sub_s	$2, $24, $26
	sub_s	$4, $1, $25
	sub_s	$5, $f15, $27
	sub_s	$7, $f16, $f18
	sub_s	$24, $24, $2
	sub_s	$4, $1, $4
	sub_s	$f15, $f15, $5
	sub_s	$f17, $f16, $7
	.loc	7 135 20
	sub_s	$1, $26, $24
	.loc	7 136 34
	mul_s	$5, $24, $4
	.loc	7 135 20
	sub_s	$2, $27, $f15
	.loc	7 136 34
	mul_s	$7, $f15, $f17
	sub_s	$25, $25, $4
	sub_s	$5, $12, $5
	.loc	7 136 45
	mul_s	$4, $1, $4
	sub_s	$12, $f18, $f17
	.loc	7 136 34
	sub_s	$7, $f3, $7
	.loc	7 136 45
	mul_s	$f0, $2, $f17
	sub_s	$4, $5, $4
	.loc	7 136 56
	mul_s	$5, $24, $25
	.loc	7 136 45
	sub_s	$24, $7, $f0
	.loc	7 136 56
	mul_s	$7, $f15, $12
	.loc	7 136 17
	mul_s	$25, $1, $25
	.loc	7 136 56
	sub_s	$1, $4, $5
	.loc	7 136 17
	mul_s	$12, $2, $12
	.loc	7 136 56
	sub_s	$24, $24, $7
	sub_s	$25, $25, $1
	sub_s	$12, $12, $24
	.loc	7 145 60
	sub_s	$24, $25, $12
.trax_main.258:
	.loc	7 143 19
	mul_s	$12, $6, $27
	.loc	7 143 27
	mul_s	$f1, $14, $26
	sub_s	$f6, $12, $f1
	.loc	7 144 23
	c_eq_s	$f6, $zero
	bc1f	.trax_main.261
	mul_s	$25, $f14, $6
.trax_main.260:
	mul_s	$1, $f14, $27
	mul_s	$f15, $f14, $14
	mul_s	$f11, $f14, $26
	sub_s	$2, $25, $6
	sub_s	$4, $1, $27
	sub_s	$5, $f15, $14
	sub_s	$f16, $f11, $26
	sub_s	$25, $25, $2
	sub_s	$2, $1, $4
	sub_s	$f15, $f15, $5
	sub_s	$f16, $f11, $f16
	sub_s	$1, $6, $25
	.loc	7 136 34
	mul_s	$5, $25, $2
	sub_s	$f17, $14, $f15
	mul_s	$4, $f15, $f16
	sub_s	$14, $27, $2
	sub_s	$27, $12, $5
	.loc	7 136 45
	mul_s	$2, $1, $2
	sub_s	$12, $26, $f16
	.loc	7 136 34
	sub_s	$4, $f1, $4
	.loc	7 136 45
	mul_s	$5, $f17, $f16
	sub_s	$26, $27, $2
	.loc	7 136 56
	mul_s	$27, $25, $14
	.loc	7 136 45
	sub_s	$25, $4, $5
	.loc	7 136 56
	mul_s	$2, $f15, $12
	.loc	7 136 17
	mul_s	$14, $1, $14
	.loc	7 136 56
	sub_s	$26, $26, $27
	.loc	7 136 17
	mul_s	$12, $f17, $12
	.loc	7 136 56
	sub_s	$25, $25, $2
	sub_s	$14, $14, $26
	sub_s	$12, $12, $25
	.loc	7 145 60
	sub_s	$f6, $14, $12
.trax_main.261:
	.loc	7 204 14
	c_olt_s	$11, $zero
	bc1t	.trax_main.268
	.loc	7 204 26
	c_olt_s	$24, $zero
.trax_main.263:
	bc1t	.trax_main.268
	.loc	7 204 38
	c_olt_s	$f6, $zero
.trax_main.265:
	bc1f	.trax_main.275.d
	.loc	7 206 21
	add_s	$12, $11, $24
.trax_main.268:
	.loc	7 204 52
	c_olt_s	$zero, $11
	bc1f	.trax_main.270.d
	.loc	7 204 64
	c_olt_s	$zero, $24
.trax_main.269:
	lw	$9, 128($sp)
	move	$10, $3
	lw	$12, 128($sp)
	lw	$14, 128($sp)
	.loc	7 204 52
	j	.trax_main.285
	lw	$f23, 216($sp)
.trax_main.270:
	.loc	7 204 64
	c_olt_s	$zero, $24
.trax_main.270.d:
	bc1f	.trax_main.272.d
	.loc	7 204 76
	c_olt_s	$zero, $f6
.trax_main.271:
	lw	$9, 128($sp)
	move	$10, $3
	lw	$12, 128($sp)
	lw	$14, 128($sp)
	.loc	7 204 64
	j	.trax_main.285
	lw	$f23, 216($sp)
.trax_main.272:
	.loc	7 204 76
	c_olt_s	$zero, $f6
.trax_main.272.d:
	bc1f	.trax_main.275.d
	.loc	7 206 21
	add_s	$12, $11, $24
.trax_main.273:
	lw	$9, 128($sp)
	move	$10, $3
	lw	$12, 128($sp)
	lw	$14, 128($sp)
	.loc	7 204 76
	j	.trax_main.285
	lw	$f23, 216($sp)
.trax_main.275:
	.loc	7 206 21
	add_s	$12, $11, $24
.trax_main.275.d:
	.loc	7 206 25
	add_s	$f3, $12, $f6
	.loc	7 207 17
	and_m	$12, $f3, $f9
	.loc	7 207 24
	c_olt_s	$zero, $12
	bc1t	.trax_main.277.d
	.loc	7 211 22
	c_olt_s	$f3, $zero
.trax_main.276:
	lw	$9, 128($sp)
	move	$10, $3
	lw	$12, 128($sp)
	lw	$14, 128($sp)
	.loc	7 207 24
	j	.trax_main.285
	lw	$f23, 216($sp)
.trax_main.277:
	.loc	7 211 22
	c_olt_s	$f3, $zero
.trax_main.277.d:
	bc1f	.trax_main.279
	FPINV	$12, $f13
.trax_main.278:
	mul_s	$14, $12, $13
	mul_s	$25, $12, $10
	mul_s	$14, $11, $14
	mul_s	$25, $24, $25
	mul_s	$12, $12, $9
	add_s	$14, $14, $25
	mul_s	$12, $f6, $12
	add_s	$12, $14, $12
	.loc	7 211 30
	j	.trax_main.280
	neg_s	$f10, $12
.trax_main.279:
	FPINV	$14, $f13
	.loc	7 209 24
	mul_s	$27, $14, $13
	.loc	7 209 41
	mul_s	$1, $14, $10
	.loc	7 210 26
	mul_s	$26, $11, $27
	.loc	7 210 35
	mul_s	$1, $24, $1
	.loc	7 209 58
	mul_s	$27, $14, $9
	.loc	7 210 35
	add_s	$25, $26, $1
	.loc	7 210 44
	mul_s	$27, $f6, $27
	add_s	$f10, $25, $27
.trax_main.280:
	.loc	7 212 30
	neg_s	$12, $f3
	c_olt_s	$f3, $zero
	movf	$12, $f3, $fcc0
	mul_s	$14, $zero, $12
	.loc	7 213 23
	c_olt_s	$14, $f10
	bc1t	.trax_main.282.d
	mul_s	$12, $3, $12
.trax_main.281:
	lw	$9, 128($sp)
	move	$10, $3
	lw	$12, 128($sp)
	lw	$14, 128($sp)
	j	.trax_main.285
	lw	$f23, 216($sp)
.trax_main.282:
	mul_s	$12, $3, $12
.trax_main.282.d:
	.loc	7 213 42
	c_ole_s	$f10, $12
	bc1t	.trax_main.284.d
	FPINV	$14, $f13
.trax_main.283:
	lw	$9, 128($sp)
	move	$10, $3
	lw	$12, 128($sp)
	lw	$14, 128($sp)
	j	.trax_main.285
	lw	$f23, 216($sp)
.trax_main.284:
	FPINV	$14, $f13
.trax_main.284.d:
	FPINV	$12, $f3
	mul_s	$25, $14, $13
	mul_s	$26, $14, $10
	mul_s	$13, $11, $25
	mul_s	$25, $24, $26
	mul_s	$14, $14, $9
	add_s	$10, $13, $25
	mul_s	$13, $f6, $14
	.loc	7 232 16
	mul_s	$9, $11, $12
	add_s	$11, $10, $13
	.loc	7 233 16
	mul_s	$14, $24, $12
	.loc	7 216 26
	mul_s	$10, $11, $12
	.loc	7 234 16
	mul_s	$12, $f6, $12
	lw	$f23, 216($sp)
.trax_main.285:
	lw	$f23, 216($sp)
	.loc	4 25 78
	mul_s	$2, $f23, $9
	lw	$f1, 212($sp)
	mul_s	$4, $f1, $14
	lw	$f15, 204($sp)
	.loc	4 25 87
	mul_s	$10, $f15, $9
	lw	$6, 200($sp)
	mul_s	$11, $6, $14
	.loc	3 81 37
	and_m	$24, $2, $f9
	.loc	3 81 51
	and_m	$25, $4, $f9
	lw	$f30, 208($sp)
	.loc	4 25 78
	mul_s	$7, $f30, $12
	.loc	3 82 37
	and_m	$26, $10, $f9
	.loc	3 82 51
	and_m	$27, $11, $f9
	lw	$1, 196($sp)
	.loc	4 25 87
	mul_s	$13, $1, $12
	lw	$1, 188($sp)
	.loc	4 25 96
	mul_s	$f1, $1, $9
	lw	$9, 184($sp)
	mul_s	$f3, $9, $14
	.loc	3 81 51
	add_s	$24, $24, $25
	.loc	3 82 51
	add_s	$9, $26, $27
	.loc	3 81 65
	and_m	$27, $7, $f9
	.loc	3 82 65
	and_m	$14, $13, $f9
	.loc	3 83 37
	and_m	$25, $f1, $f9
	.loc	3 83 51
	and_m	$26, $f3, $f9
	lw	$1, 180($sp)
	.loc	4 25 96
	mul_s	$f7, $1, $12
	.loc	3 81 65
	add_s	$5, $24, $27
	.loc	3 82 65
	add_s	$14, $9, $14
	.loc	3 83 51
	add_s	$9, $25, $26
	.loc	3 83 65
	and_m	$12, $f7, $f9
	lw	$24, 176($sp)
	mul_s	$6, $24, $5
	mul_s	$25, $24, $14
	add_s	$9, $9, $12
	lw	$f6, 132($sp)
	.loc	3 84 28
	mul_s	$24, $f6, $6
	lw	$12, 192($sp)
	.loc	3 84 46
	mul_s	$26, $12, $25
	lw	$12, 176($sp)
	mul_s	$9, $12, $9
	add_s	$12, $24, $26
	lw	$14, 172($sp)
	.loc	3 84 64
	mul_s	$9, $14, $9
	add_s	$9, $12, $9
	lw	$f4, 36($sp)
	.loc	3 85 37
	mul_s	$12, $9, $f4
	.loc	3 60 18
	c_olt_s	$zero, $12
	bc1f	.trax_main.291
	add_s	$14, $2, $4
.trax_main.286:
	add_s	$14, $14, $7
	add_s	$f17, $14, $12
	.loc	3 44 21
	and_m	$12, $f17, $f9
	lw	$f12, 168($sp)
	.loc	3 45 13
	c_olt_s	$12, $f12
	bc1f	.trax_main.288
	nop
.trax_main.287:
	lw	$f27, 148($sp)
	add_s	$f24, $f17, $f27
	.loc	3 46 20
	j	.trax_main.299
	lw	$12, 40($sp)
.trax_main.288:
	lw	$f29, 164($sp)
	.loc	3 47 13
	c_olt_s	$12, $f29
	bc1f	.trax_main.290.d
	mul_s	$12, $12, $f8
.trax_main.289:
	lw	$f10, 160($sp)
	mul_s	$12, $f17, $f10
	.loc	3 49 27
	and_m	$14, $12, $f9
	mul_s	$14, $14, $f8
	.loc	3 49 32
	add_s	$12, $12, $14
	lw	$f2, 152($sp)
	mul_s	$f24, $12, $f2
	.loc	3 49 50
	j	.trax_main.299
	lw	$12, 40($sp)
.trax_main.290:
	mul_s	$12, $12, $f8
.trax_main.290.d:
	.loc	3 51 20
	add_s	$f24, $f17, $12
	j	.trax_main.299
	lw	$12, 40($sp)
.trax_main.291:
	.loc	3 60 51
	c_olt_s	$12, $zero
	bc1f	.trax_main.298
	add_s	$6, $2, $4
.trax_main.292:
	add_s	$6, $6, $7
	add_s	$6, $6, $12
	.loc	3 54 71
	neg_s	$25, $6
	.loc	3 44 21
	and_m	$7, $25, $f9
	lw	$f12, 168($sp)
	.loc	3 45 13
	c_olt_s	$7, $f12
	bc1f	.trax_main.294
	nop
.trax_main.293:
	lw	$f27, 148($sp)
	.loc	3 46 20
	j	.trax_main.297
	add_s	$12, $25, $f27
.trax_main.294:
	lw	$f29, 164($sp)
	.loc	3 47 13
	c_olt_s	$7, $f29
	bc1f	.trax_main.296.d
	mul_s	$f10, $7, $f8
.trax_main.295:
	lw	$f10, 160($sp)
	mul_s	$7, $25, $f10
	.loc	3 49 27
	and_m	$f2, $7, $f9
	mul_s	$f2, $f2, $f8
	.loc	3 49 32
	add_s	$f2, $7, $f2
	lw	$12, 152($sp)
	.loc	3 49 50
	j	.trax_main.297
	mul_s	$12, $f2, $12
.trax_main.296:
	mul_s	$f10, $7, $f8
.trax_main.296.d:
	.loc	3 51 20
	add_s	$12, $25, $f10
.trax_main.297:
	.loc	3 54 71
	neg_s	$f24, $12
	.loc	3 60 74
	j	.trax_main.299
	lw	$12, 40($sp)
.trax_main.298:
	.loc	4 22 82
	add_s	$14, $2, $4
	add_s	$14, $14, $7
	.loc	3 59 19
	add_s	$f24, $14, $12
	lw	$12, 40($sp)
.trax_main.299:
	lw	$12, 40($sp)
	.loc	3 85 65
	mul_s	$12, $9, $12
	.loc	3 60 18
	c_olt_s	$zero, $12
	bc1f	.trax_main.305.d
	.loc	3 60 51
	c_olt_s	$12, $zero
.trax_main.300:
	add_s	$10, $10, $11
	add_s	$10, $10, $13
	add_s	$10, $10, $12
	.loc	3 44 21
	and_m	$11, $10, $f9
	lw	$f12, 168($sp)
	.loc	3 45 13
	c_olt_s	$11, $f12
	bc1f	.trax_main.302
	nop
.trax_main.301:
	lw	$f27, 148($sp)
	add_s	$f26, $10, $f27
	.loc	3 46 20
	j	.trax_main.313
	lw	$f0, 44($sp)
.trax_main.302:
	lw	$f29, 164($sp)
	.loc	3 47 13
	c_olt_s	$11, $f29
	bc1f	.trax_main.304.d
	mul_s	$11, $11, $f8
.trax_main.303:
	lw	$f10, 160($sp)
	mul_s	$10, $10, $f10
	.loc	3 49 27
	and_m	$11, $10, $f9
	mul_s	$11, $11, $f8
	.loc	3 49 32
	add_s	$10, $10, $11
	lw	$f2, 152($sp)
	mul_s	$f26, $10, $f2
	.loc	3 49 50
	j	.trax_main.313
	lw	$f0, 44($sp)
.trax_main.304:
	mul_s	$11, $11, $f8
.trax_main.304.d:
	.loc	3 51 20
	add_s	$f26, $10, $11
	j	.trax_main.313
	lw	$f0, 44($sp)
.trax_main.305:
	.loc	3 60 51
	c_olt_s	$12, $zero
.trax_main.305.d:
	bc1f	.trax_main.312
	add_s	$f10, $10, $11
.trax_main.306:
	add_s	$f10, $f10, $13
	add_s	$f10, $f10, $12
	.loc	3 54 71
	neg_s	$f2, $f10
	.loc	3 44 21
	and_m	$f10, $f2, $f9
	lw	$f12, 168($sp)
	.loc	3 45 13
	c_olt_s	$f10, $f12
	bc1f	.trax_main.308
	nop
.trax_main.307:
	lw	$f27, 148($sp)
	.loc	3 46 20
	j	.trax_main.311
	add_s	$10, $f2, $f27
.trax_main.308:
	lw	$f29, 164($sp)
	.loc	3 47 13
	c_olt_s	$f10, $f29
	bc1f	.trax_main.310.d
	mul_s	$10, $f10, $f8
.trax_main.309:
	lw	$f10, 160($sp)
	mul_s	$f10, $f2, $f10
	.loc	3 49 27
	and_m	$f13, $f10, $f9
	mul_s	$f13, $f13, $f8
	.loc	3 49 32
	add_s	$f12, $f10, $f13
	lw	$f2, 152($sp)
	.loc	3 49 50
	j	.trax_main.311
	mul_s	$10, $f12, $f2
.trax_main.310:
	mul_s	$10, $f10, $f8
.trax_main.310.d:
	.loc	3 51 20
	add_s	$10, $f2, $10
.trax_main.311:
	.loc	3 54 71
	neg_s	$f26, $10
	.loc	3 60 74
	j	.trax_main.313
	lw	$f0, 44($sp)
.trax_main.312:
	.loc	4 22 93
	add_s	$10, $10, $11
	add_s	$10, $10, $13
	.loc	3 59 19
	add_s	$f26, $10, $12
	lw	$f0, 44($sp)
.trax_main.313:
	lw	$f0, 44($sp)
	.loc	3 85 93
	mul_s	$9, $9, $f0
	.loc	3 60 18
	c_olt_s	$zero, $9
	bc1f	.trax_main.319
	add_s	$11, $f1, $f3
.trax_main.314:
	add_s	$10, $11, $f7
	add_s	$9, $10, $9
	.loc	3 44 21
	and_m	$10, $9, $f9
	lw	$f12, 168($sp)
	.loc	3 45 13
	c_olt_s	$10, $f12
	bc1f	.trax_main.316
	nop
.trax_main.315:
	lw	$f27, 148($sp)
	.loc	3 46 20
	j	.trax_main.327
	add_s	$f25, $9, $f27
.trax_main.316:
	lw	$f29, 164($sp)
	.loc	3 47 13
	c_olt_s	$10, $f29
	bc1f	.trax_main.318.d
	mul_s	$27, $10, $f8
.trax_main.317:
	lw	$f10, 160($sp)
	mul_s	$9, $9, $f10
	.loc	3 49 27
	and_m	$10, $9, $f9
	mul_s	$10, $10, $f8
	.loc	3 49 32
	add_s	$9, $9, $10
	lw	$f2, 152($sp)
	.loc	3 49 50
	j	.trax_main.327
	mul_s	$f25, $9, $f2
.trax_main.318:
	mul_s	$27, $10, $f8
.trax_main.318.d:
	.loc	3 51 20
	j	.trax_main.327
	add_s	$f25, $9, $27
.trax_main.319:
	.loc	3 60 51
	c_olt_s	$9, $zero
	bc1f	.trax_main.326
	add_s	$10, $f1, $f3
.trax_main.320:
	add_s	$10, $10, $f7
	add_s	$9, $10, $9
	.loc	3 54 71
	neg_s	$f11, $9
	.loc	3 44 21
	and_m	$9, $f11, $f9
	lw	$f12, 168($sp)
	.loc	3 45 13
	c_olt_s	$9, $f12
	bc1f	.trax_main.322
	nop
.trax_main.321:
	lw	$f27, 148($sp)
	.loc	3 46 20
	j	.trax_main.325
	add_s	$f12, $f11, $f27
.trax_main.322:
	lw	$f29, 164($sp)
	.loc	3 47 13
	c_olt_s	$9, $f29
	bc1f	.trax_main.324.d
	mul_s	$9, $9, $f8
.trax_main.323:
	lw	$f10, 160($sp)
	mul_s	$9, $f11, $f10
	.loc	3 49 27
	and_m	$10, $9, $f9
	mul_s	$10, $10, $f8
	.loc	3 49 32
	add_s	$9, $9, $10
	lw	$f2, 152($sp)
	.loc	3 49 50
	j	.trax_main.325
	mul_s	$f12, $9, $f2
.trax_main.324:
	mul_s	$9, $9, $f8
.trax_main.324.d:
	.loc	3 51 20
	add_s	$f12, $f11, $9
.trax_main.325:
	.loc	3 60 74
	j	.trax_main.327
	.loc	3 54 71
	neg_s	$f25, $f12
.trax_main.326:
	.loc	4 22 104
	add_s	$10, $f1, $f3
	add_s	$10, $10, $f7
	.loc	3 59 19
	add_s	$f25, $10, $9
.trax_main.327:
	lw	$7, 52($sp)
.trax_main.328:
	sll	$f7, $7, 13
	.loc	6 36 15
	xor_m	$f7, $7, $f7
	srl_m	$f10, $f7, 17
	.loc	6 37 15
	xor_m	$f7, $f7, $f10
	sll	$f10, $f7, 5
	.loc	6 38 15
	xor_m	$f2, $f7, $f10
	sll	$f4, $f2, 13
	.loc	6 36 15
	xor_m	$f3, $f2, $f4
	srl_m	$f4, $f3, 17
	.loc	6 37 15
	xor_m	$f3, $f3, $f4
	sll	$f4, $f3, 5
	.loc	6 38 15
	xor_m	$7, $f3, $f4
	srl_m	$f15, $f2, 8
	srl_m	$f5, $7, 8
	.loc	6 40 30
	cvt_s_w	$f15, $f15
	cvt_s_w	$f5, $f5
	lw	$f7, 144($sp)
	mul_s	$f16, $f15, $f7
	mul_s	$f7, $f5, $f7
	lw	$9, 140($sp)
	mul_s	$f17, $9, $f16
	lw	$11, 140($sp)
	mul_s	$f7, $11, $f7
	lw	$9, 84($sp)
	sub_s	$9, $f17, $9
	lw	$10, 84($sp)
	sub_s	$11, $f7, $10
	.loc	1 32 17
	mul_s	$f7, $9, $9
	.loc	1 32 25
	mul_s	$f10, $11, $11
	add_s	$12, $f7, $f10
	.loc	1 33 19
	c_ole_s	$10, $12
	bc1t	.trax_main.328
	nop
.trax_main.330:
	lw	$10, 136($sp)
	c_olt_s	$10, $f6
	lw	$13, 84($sp)
	lw	$f27, 128($sp)
	move	$f2, $f27
	movt	$f2, $13, $fcc0
	lw	$14, 84($sp)
	move	$f4, $14
	movt	$f4, $f27, $fcc0
	lw	$f0, 44($sp)
	.loc	4 31 21
	mul_s	$f13, $f2, $f0
	lw	$13, 40($sp)
	mul_s	$f15, $zero, $13
	lw	$5, 36($sp)
	mul_s	$f10, $zero, $5
	.loc	4 31 56
	mul_s	$f12, $f4, $f0
	.loc	4 31 33
	sub_s	$f3, $f13, $f15
	.loc	4 31 56
	sub_s	$f0, $f10, $f12
	lw	$24, 40($sp)
	.loc	4 31 67
	mul_s	$f10, $f4, $24
	lw	$f4, 36($sp)
	.loc	4 31 79
	mul_s	$f11, $f2, $f4
	.loc	4 27 73
	mul_s	$f15, $f3, $f3
	.loc	4 27 85
	mul_s	$f16, $f0, $f0
	.loc	4 31 79
	sub_s	$f7, $f10, $f11
	.loc	4 27 85
	add_s	$f11, $f15, $f16
	.loc	4 27 97
	mul_s	$f13, $f7, $f7
	lw	$f2, 84($sp)
	sub_s	$f1, $f2, $12
	add_s	$f13, $f11, $f13
	.loc	10 58 18
	FPSQRT	$13, $f1
	FPINVSQRT	$f12, $f13
	.loc	7 70 54
	LOAD	$12, $f22, 10
	lw	$f18, 32($sp)
	addiu	$f18, $f18, 1
	.loc	4 25 78
	mul_s	$27, $f3, $f12
	.loc	4 25 96
	mul_s	$4, $f7, $f12
	.loc	4 25 87
	mul_s	$5, $f0, $f12
	lw	$f5, 40($sp)
	.loc	4 31 21
	mul_s	$f15, $f5, $4
	lw	$f0, 44($sp)
	.loc	4 31 33
	mul_s	$f17, $f0, $5
	.loc	4 31 44
	mul_s	$f10, $f0, $27
	.loc	4 31 56
	mul_s	$f11, $f4, $4
	.loc	4 31 33
	sub_s	$14, $f15, $f17
	.loc	4 31 56
	sub_s	$f10, $f10, $f11
	lw	$f4, 36($sp)
	.loc	4 31 67
	mul_s	$f0, $f4, $5
	lw	$f13, 40($sp)
	.loc	4 31 79
	mul_s	$f1, $f13, $27
	.loc	4 25 78
	mul_s	$24, $27, $9
	mul_s	$14, $14, $11
	.loc	4 25 87
	mul_s	$f13, $5, $9
	mul_s	$f15, $f10, $11
	.loc	4 31 79
	sub_s	$f3, $f0, $f1
	.loc	4 22 82
	add_s	$14, $24, $14
	.loc	4 25 78
	mul_s	$24, $f4, $13
	.loc	4 22 93
	add_s	$f16, $f13, $f15
	lw	$25, 40($sp)
	.loc	4 25 87
	mul_s	$25, $25, $13
	.loc	4 25 96
	mul_s	$f6, $4, $9
	mul_s	$f10, $f3, $11
	.loc	4 22 82
	add_s	$f4, $14, $24
	.loc	4 22 93
	add_s	$f5, $f16, $25
	.loc	4 22 104
	add_s	$f7, $f6, $f10
	lw	$f0, 44($sp)
	.loc	4 25 96
	mul_s	$f10, $f0, $13
	.loc	4 27 73
	mul_s	$9, $f4, $f4
	.loc	4 27 85
	mul_s	$11, $f5, $f5
	.loc	4 22 104
	add_s	$f6, $f7, $f10
	.loc	4 27 85
	add_s	$f10, $9, $11
	.loc	4 27 97
	mul_s	$f12, $f6, $f6
	lw	$f1, 124($sp)
	mul	$f7, $12, $f1
	add_s	$f12, $f10, $f12
	lw	$f3, 120($sp)
	.loc	3 28 90
	addu	$f0, $f3, $f7
	FPINVSQRT	$f13, $f12
	.loc	4 53 63
	LOAD	$f7, $f0, 4
	.loc	4 53 79
	LOAD	$f10, $f0, 5
	.loc	4 53 95
	LOAD	$f11, $f0, 6
	lw	$11, 20($sp)
	.loc	4 24 82
	mul_s	$11, $11, $f7
	lw	$f21, 24($sp)
	.loc	4 24 93
	mul_s	$f21, $f21, $f10
	lw	$14, 28($sp)
	.loc	4 24 104
	mul_s	$14, $14, $f11
	.loc	4 25 78
	mul_s	$f11, $11, $8
	.loc	4 25 87
	mul_s	$f10, $f21, $8
	.loc	4 25 96
	mul_s	$f12, $14, $8
	lw	$f17, 56($sp)
	.loc	4 22 82
	add_s	$f17, $f17, $f11
	lw	$5, 60($sp)
	.loc	4 22 93
	add_s	$5, $5, $f10
	lw	$6, 64($sp)
	.loc	4 22 104
	add_s	$6, $6, $f12
	.loc	4 25 78
	mul_s	$f29, $f4, $f13
	sw	$f29, 12($sp)
	.loc	4 25 87
	mul_s	$f2, $f5, $f13
	sw	$f2, 16($sp)
	lw	$23, 116($sp)
	.loc	1 64 43
	beq	$f18, $23, .trax_main.332
	.loc	4 25 96
	mul_s	$f28, $f6, $f13
.trax_main.331:
	lw	$f29, 12($sp)
	sw	$f21, 24($sp)
	sw	$14, 28($sp)
	sw	$f18, 32($sp)
	sw	$7, 52($sp)
	sw	$f17, 56($sp)
	sw	$5, 60($sp)
	sw	$6, 64($sp)
	sw	$23, 116($sp)
	sw	$f3, 120($sp)
	sw	$f1, 124($sp)
	sw	$10, 136($sp)
	sw	$f8, 156($sp)
	sw	$19, 252($sp)
	.loc	1 64 43
	j	.trax_main.9
	sw	$16, 256($sp)
.trax_main.332:
	lw	$12, 68($sp)
.trax_main.333:
	.loc	4 22 82
	add_s	$12, $12, $f17
	lw	$f23, 72($sp)
	.loc	4 22 93
	add_s	$f23, $f23, $5
	lw	$13, 76($sp)
	.loc	4 22 104
	add_s	$13, $13, $6
	lw	$8, 4($sp)
	addiu	$8, $8, 1
	lw	$26, 8($sp)
	lw	$25, 100($sp)
	.loc	1 58 29
	beq	$8, $25, .trax_main.335
	addiu	$26, $26, 6271
.trax_main.334:
	sw	$8, 4($sp)
	sw	$12, 68($sp)
	sw	$f23, 72($sp)
	sw	$13, 76($sp)
	sw	$23, 116($sp)
	sw	$f3, 120($sp)
	sw	$f1, 124($sp)
	sw	$10, 136($sp)
	sw	$f8, 156($sp)
	sw	$19, 252($sp)
	j	.trax_main.6
	sw	$16, 256($sp)
.trax_main.335:
	lw	$9, 96($sp)
.trax_main.336:
	FPINV	$11, $9
	lw	$8, 0($sp)
	lw	$fp, 92($sp)
	mul	$14, $8, $fp
	lw	$f20, 88($sp)
	.loc	4 58 22
	addu	$8, $f20, $14
	.loc	4 25 78
	mul_s	$25, $12, $11
	.loc	4 25 87
	mul_s	$12, $f23, $11
	lw	$f12, 84($sp)
	FPMIN	$26, $25, $f12
	.loc	4 25 96
	mul_s	$11, $13, $11
	FPMAX	$24, $26, $zero
	lw	$f16, 84($sp)
	FPMIN	$25, $12, $f16
	.loc	4 59 20
	STORE	$8, $24, 0
	FPMAX	$24, $25, $zero
	lw	$12, 84($sp)
	FPMIN	$13, $11, $12
	.loc	4 60 20
	STORE	$8, $24, 1
	FPMAX	$14, $13, $zero
	.loc	4 61 20
	STORE	$8, $14, 2
	.loc	1 51 69
	ATOMIC_INC	$8, $zero
	lw	$f5, 80($sp)
	.loc	1 51 47
	slt	$14, $8, $f5
	beqz	$14, .trax_main.339
	sw	$8, 0($sp)
.trax_main.337:
	lw	$8, 0($sp)
	lw	$2, 368($sp)
	sw	$f5, 80($sp)
	sw	$f20, 88($sp)
	sw	$9, 96($sp)
	sw	$23, 116($sp)
	sw	$f3, 120($sp)
	sw	$f1, 124($sp)
	sw	$10, 136($sp)
	sw	$f8, 156($sp)
	sw	$19, 252($sp)
	j	.trax_main.3
	sw	$16, 256($sp)
.trax_main.339:
	jr	$ra
	addiu	$sp, $sp, 1144
.TRaX_INIT:
