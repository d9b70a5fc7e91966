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
	addiu	$sp, $sp, -1128
	.loc	1 51 30
	ATOMIC_INC	$11, $zero
	sw	$11, 0($sp)
	.loc	2 91 50
	LOAD	$15, $zero, 10
	.loc	2 92 49
	LOAD	$2, $zero, 12
	.loc	3 32 67
	LOAD	$1, $zero, 11
	.loc	2 84 48
	LOAD	$f17, $zero, 1
	sw	$f17, 356($sp)
	.loc	2 85 48
	LOAD	$5, $zero, 4
	.loc	2 95 54
	LOAD	$14, $zero, 17
	sw	$14, 100($sp)
	.loc	2 96 52
	LOAD	$f23, $zero, 16
	sw	$f23, 116($sp)
	.loc	4 53 63
	LOAD	$10, $15, 0
	sw	$10, 276($sp)
	.loc	4 53 79
	LOAD	$12, $15, 1
	sw	$12, 280($sp)
	.loc	4 53 95
	LOAD	$3, $15, 2
	sw	$3, 284($sp)
	sw	$15, 348($sp)
	.loc	2 86 53
	LOAD	$f17, $zero, 2
	sw	$f17, 332($sp)
	.loc	2 87 53
	LOAD	$21, $zero, 5
	sw	$21, 316($sp)
	.loc	2 89 47
	LOAD	$f18, $zero, 8
	.loc	4 53 63
	LOAD	$3, $2, 0
	sw	$3, 264($sp)
	.loc	4 53 79
	LOAD	$6, $2, 1
	sw	$6, 260($sp)
	.loc	4 53 95
	LOAD	$26, $2, 2
	sw	$26, 256($sp)
	.loc	2 90 53
	LOAD	$27, $zero, 9
	sw	$27, 120($sp)
	.loc	4 53 63
	LOAD	$8, $1, 0
	sw	$8, 112($sp)
	.loc	4 53 79
	LOAD	$f11, $1, 1
	sw	$f11, 108($sp)
	.loc	4 53 95
	LOAD	$f10, $1, 2
	sw	$f10, 104($sp)
	.loc	2 88 55
	LOAD	$22, $zero, 7
	lw	$f17, 356($sp)
	sw	$22, 88($sp)
	.loc	1 51 47
	mul	$26, $f17, $5
	sw	$26, 80($sp)
	LOADIMM	$16, 1065353216
	sw	$16, 84($sp)
	LOADIMM	$f3, 3
	sw	$f3, 92($sp)
	LOADIMM	$5, 2139095040
	LOADIMM	$f1, 25
	sw	$f1, 124($sp)
	LOADIMM	$f15, 0
	sw	$f15, 128($sp)
	LOADIMM	$f9, 1056964608
	sw	$f9, 136($sp)
	LOADIMM	$f4, 1073741824
	sw	$f4, 140($sp)
	LOADIMM	$f19, 864026624
	sw	$f19, 144($sp)
	LOADIMM	$f2, 1
	sw	$f2, 148($sp)
	LOADIMM	$f6, 528482304
	sw	$f6, 152($sp)
	LOADIMM	$8, 864026625
	sw	$8, 156($sp)
	.loc	3 49 27
	LOADIMM	$f5, 2147483647
	LOADIMM	$f7, 1602224128
	sw	$f7, 160($sp)
	.loc	3 47 13
	LOADIMM	$f8, 226492416
	sw	$f8, 164($sp)
	.loc	3 45 13
	LOADIMM	$4, 16777216
	sw	$4, 168($sp)
	LOADIMM	$7, 887095302
	sw	$7, 176($sp)
	LOADIMM	$f13, 1166018560
	LOADIMM	$f12, 2
	sw	$f12, 220($sp)
	LOADIMM	$f16, 1065353219
	LOADIMM	$f20, 1077936128
	sw	$f20, 240($sp)
	LOADIMM	$17, 876609538
	LOADIMM	$18, 882900995
	LOADIMM	$f0, 872415233
	sw	$f0, 244($sp)
	.loc	1 51 47
	slt	$8, $11, $26
	LOADIMM	$f30, 4
	sw	$f30, 248($sp)
	.loc	1 50 41
	cvt_s_w	$f29, $14
	sw	$f29, 96($sp)
	LOADIMM	$f14, 5
	sw	$f14, 252($sp)
	LOADIMM	$f21, -2073254261
	sw	$f21, 340($sp)
	LOADIMM	$25, 2146121005
	sw	$25, 344($sp)
	LOADIMM	$24, 9781
	.loc	1 51 47
	beqz	$8, .trax_main.339
	sw	$24, 352($sp)
.trax_main.1:
	lw	$f17, 356($sp)
	lw	$f28, 0($sp)
.trax_main.3:
	.loc	1 52 23
	div	$zero, $f28, $f17
	lw	$15, 348($sp)
	.loc	4 53 63
	LOAD	$20, $15, 12
	sw	$20, 324($sp)
	LOAD	$fp, $15, 15
	sw	$fp, 328($sp)
	LOAD	$19, $15, 18
	sw	$19, 312($sp)
	.loc	4 53 79
	LOAD	$f22, $15, 13
	sw	$f22, 304($sp)
	LOAD	$f24, $15, 16
	sw	$f24, 308($sp)
	LOAD	$f25, $15, 19
	sw	$f25, 300($sp)
	.loc	4 53 95
	LOAD	$f26, $15, 14
	sw	$f26, 292($sp)
	LOAD	$f27, $15, 17
	sw	$f27, 296($sp)
	LOAD	$25, $15, 20
	lw	$24, 352($sp)
	lw	$f28, 0($sp)
	sw	$25, 288($sp)
	mul	$11, $f28, $24
	lw	$f2, 148($sp)
	sw	$11, 8($sp)
	.loc	5 27 14
	negu	$3, $f2
	sw	$3, 268($sp)
	.loc	1 52 23
	mfhi	$25
	.loc	1 52 39
	mflo	$26
	.loc	5 70 24
	cvt_s_w	$3, $25
	sw	$3, 336($sp)
	.loc	5 71 24
	cvt_s_w	$19, $26
	lw	$14, 100($sp)
	.loc	1 58 29
	blez	$14, .trax_main.5
	sw	$19, 320($sp)
.trax_main.4:
	lw	$11, 8($sp)
	lw	$at, 128($sp)
	sw	$at, 4($sp)
	sw	$at, 68($sp)
	sw	$at, 72($sp)
	j	.trax_main.6
	sw	$at, 76($sp)
.trax_main.5:
	lw	$8, 128($sp)
	lw	$9, 128($sp)
	lw	$10, 136($sp)
	lw	$27, 120($sp)
	lw	$4, 240($sp)
	lw	$f1, 124($sp)
	lw	$f4, 156($sp)
	lw	$f10, 244($sp)
	lw	$f17, 116($sp)
	lw	$f29, 96($sp)
	j	.trax_main.336
	lw	$f31, 128($sp)
.trax_main.6:
	addiu	$27, $11, 1
	sw	$11, 8($sp)
	srl_m	$2, $27, 16
	.loc	6 17 15
	xor_m	$27, $27, $2
	lw	$12, 344($sp)
	mul	$26, $27, $12
	srl_m	$1, $26, 15
	.loc	6 19 15
	xor_m	$26, $26, $1
	lw	$f21, 340($sp)
	mul	$25, $26, $f21
	srl_m	$27, $25, 16
	.loc	6 21 15
	xor_m	$26, $25, $27
	ori	$25, $26, 1
	sll	$27, $25, 13
	.loc	6 36 15
	xor_m	$25, $25, $27
	srl_m	$27, $25, 17
	.loc	6 37 15
	xor_m	$25, $25, $27
	sll	$27, $25, 5
	.loc	6 38 15
	xor_m	$8, $25, $27
	sll	$9, $8, 13
	.loc	6 36 15
	xor_m	$9, $8, $9
	srl_m	$10, $9, 17
	.loc	6 37 15
	xor_m	$9, $9, $10
	srl_m	$4, $8, 8
	sll	$10, $9, 5
	.loc	6 40 30
	cvt_s_w	$6, $4
	.loc	6 38 15
	xor_m	$f0, $9, $10
	lw	$f19, 144($sp)
	sw	$f0, 52($sp)
	mul_s	$6, $6, $f19
	srl_m	$11, $f0, 8
	.loc	6 40 30
	cvt_s_w	$11, $11
	lw	$3, 336($sp)
	.loc	5 70 28
	add_s	$7, $3, $6
	mul_s	$12, $11, $f19
	lw	$26, 140($sp)
	mul_s	$7, $7, $26
	lw	$19, 320($sp)
	.loc	5 71 28
	add_s	$12, $19, $12
	lw	$f17, 332($sp)
	.loc	5 70 41
	mul_s	$f0, $7, $f17
	lw	$7, 140($sp)
	mul_s	$12, $12, $7
	lw	$f29, 84($sp)
	sub_s	$8, $f0, $f29
	lw	$21, 316($sp)
	.loc	5 71 41
	mul_s	$13, $12, $21
	lw	$fp, 328($sp)
	.loc	4 25 78
	mul_s	$f2, $fp, $8
	sub_s	$10, $13, $f29
	lw	$f24, 308($sp)
	.loc	4 25 87
	mul_s	$11, $f24, $8
	lw	$20, 324($sp)
	.loc	4 22 82
	add_s	$14, $20, $f2
	lw	$19, 312($sp)
	.loc	4 25 78
	mul_s	$24, $19, $10
	lw	$f22, 304($sp)
	.loc	4 22 93
	add_s	$11, $f22, $11
	lw	$f25, 300($sp)
	.loc	4 25 87
	mul_s	$12, $f25, $10
	lw	$f27, 296($sp)
	.loc	4 25 96
	mul_s	$13, $f27, $8
	.loc	4 22 82
	add_s	$8, $14, $24
	.loc	4 22 93
	add_s	$9, $11, $12
	lw	$f26, 292($sp)
	.loc	4 22 104
	add_s	$11, $f26, $13
	lw	$25, 288($sp)
	.loc	4 25 96
	mul_s	$10, $25, $10
	.loc	4 27 73
	mul_s	$15, $8, $8
	.loc	4 27 85
	mul_s	$25, $9, $9
	.loc	4 22 104
	add_s	$10, $11, $10
	.loc	4 27 85
	add_s	$11, $15, $25
	.loc	4 27 97
	mul_s	$12, $10, $10
	c_ole_s	$zero, $5
	add_s	$11, $11, $12
	lw	$f22, 148($sp)
	move	$f23, $f22
	movf	$f23, $zero, $fcc0
	sw	$f23, 272($sp)
	FPINVSQRT	$11, $11
	.loc	4 25 78
	mul_s	$f25, $8, $11
	sw	$f25, 12($sp)
	.loc	4 25 87
	mul_s	$f2, $9, $11
	sw	$f2, 16($sp)
	lw	$f17, 116($sp)
	.loc	1 64 43
	blez	$f17, .trax_main.8
	.loc	4 25 96
	mul_s	$f24, $10, $11
.trax_main.7:
	sw	$f17, 116($sp)
	lw	$19, 276($sp)
	lw	$20, 284($sp)
	lw	$fp, 280($sp)
	lw	$f25, 12($sp)
	lw	$at, 84($sp)
	sw	$at, 20($sp)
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
	sw	$f17, 116($sp)
	lw	$9, 68($sp)
	lw	$10, 136($sp)
	lw	$24, 128($sp)
	lw	$26, 128($sp)
	lw	$27, 120($sp)
	lw	$4, 240($sp)
	lw	$f1, 124($sp)
	lw	$f4, 156($sp)
	lw	$f10, 244($sp)
	j	.trax_main.333
	lw	$f12, 128($sp)
.trax_main.9:
	.loc	7 94 22
	and_m	$f19, $f25, $f5
	lw	$f2, 16($sp)
	sw	$f25, 12($sp)
	.loc	7 94 43
	and_m	$f27, $f2, $f5
	.loc	7 95 18
	c_ole_s	$f27, $f19
	bc1t	.trax_main.11
	sw	$f19, 228($sp)
.trax_main.10:
	sw	$f27, 224($sp)
	j	.trax_main.14
	sw	$f19, 228($sp)
.trax_main.11:
	sw	$f27, 224($sp)
	.loc	7 94 64
	and_m	$11, $f24, $f5
	.loc	7 95 30
	c_ole_s	$11, $f19
	bc1f	.trax_main.14
	sw	$f19, 228($sp)
.trax_main.12:
	j	.trax_main.15
	lw	$8, 128($sp)
.trax_main.14:
	and_m	$14, $f24, $f5
	lw	$f27, 224($sp)
	c_ole_s	$14, $f27
	lw	$3, 220($sp)
	lw	$f22, 148($sp)
	move	$8, $3
	movt	$8, $f22, $fcc0
.trax_main.15:
	.loc	8 31 26
	sub_s	$15, $19, $19
	.loc	8 31 48
	sub_s	$25, $fp, $fp
	.loc	8 31 70
	sub_s	$24, $20, $20
	.loc	8 31 48
	add_s	$26, $15, $25
	lw	$f9, 12($sp)
	lw	$f25, 12($sp)
	.loc	8 31 92
	sub_s	$25, $f25, $f9
	.loc	8 31 70
	add_s	$26, $26, $24
	lw	$9, 16($sp)
	lw	$f2, 16($sp)
	.loc	8 31 114
	sub_s	$24, $f2, $9
	.loc	8 31 92
	add_s	$25, $26, $25
	.loc	8 31 136
	sub_s	$26, $f24, $f24
	.loc	8 31 114
	add_s	$24, $25, $24
	.loc	8 31 136
	add_s	$24, $24, $26
	.loc	8 32 17
	c_eq_s	$24, $zero
	bc1t	.trax_main.17
	nop
.trax_main.16:
	lw	$9, 128($sp)
	lw	$10, 272($sp)
	j	.trax_main.18
	lw	$f22, 128($sp)
.trax_main.17:
	lw	$f19, 228($sp)
	lw	$f27, 224($sp)
	.loc	8 32 48
	add_s	$25, $f19, $f27
	and_m	$27, $f24, $f5
	.loc	8 32 65
	add_s	$26, $25, $27
	c_olt_s	$zero, $26
	lw	$f22, 148($sp)
	move	$9, $f22
	movf	$9, $zero, $fcc0
	lw	$10, 272($sp)
	lw	$f22, 128($sp)
.trax_main.18:
	move	$27, $10
	movz	$27, $f22, $9
	sw	$f22, 128($sp)
	.loc	9 30 34
	bnez	$27, .trax_main.20
	sw	$10, 272($sp)
.trax_main.19:
	move	$27, $5
	j	.trax_main.81
	lw	$23, 268($sp)
.trax_main.20:
	FPINV	$9, $f24
	lw	$f2, 16($sp)
	FPINV	$10, $f2
	lw	$f25, 12($sp)
	FPINV	$11, $f25
	c_olt_s	$9, $zero
	lw	$f22, 128($sp)
	lw	$f26, 92($sp)
	move	$f1, $f22
	movt	$f1, $f26, $fcc0
	c_olt_s	$10, $zero
	move	$f9, $f22
	movt	$f9, $f26, $fcc0
	c_olt_s	$11, $zero
	move	$6, $f22
	movt	$6, $f26, $fcc0
	subu	$12, $f26, $6
	lw	$f30, 248($sp)
	subu	$15, $f30, $f9
	.loc	8 71 75
	addu	$13, $f18, $12
	lw	$3, 252($sp)
	subu	$2, $3, $f1
	.loc	8 72 79
	addu	$24, $f18, $15
	.loc	8 71 75
	LOAD	$13, $13, 0
	.loc	8 71 29
	addu	$f3, $f18, $6
	.loc	8 73 79
	addu	$4, $f18, $2
	.loc	8 72 79
	LOAD	$27, $24, 0
	addu	$f10, $f18, $f9
	.loc	8 71 29
	LOAD	$f6, $f3, 0
	.loc	8 73 79
	LOAD	$7, $4, 0
	addu	$f15, $f18, $f1
	.loc	8 72 34
	LOAD	$f12, $f10, 1
	.loc	8 73 34
	LOAD	$f17, $f15, 2
	.loc	8 71 81
	sub_s	$3, $13, $19
	.loc	8 72 85
	sub_s	$f0, $27, $fp
	.loc	8 71 35
	sub_s	$f14, $f6, $19
	.loc	8 73 85
	sub_s	$f6, $7, $20
	.loc	8 71 92
	mul_s	$7, $3, $11
	.loc	8 72 39
	sub_s	$f19, $f12, $fp
	.loc	8 72 96
	mul_s	$f3, $f0, $10
	.loc	8 73 39
	sub_s	$13, $f17, $20
	.loc	8 71 46
	mul_s	$f17, $f14, $11
	.loc	8 73 96
	mul_s	$f10, $f6, $9
	mul_s	$f2, $7, $f16
	.loc	8 72 50
	mul_s	$f19, $f19, $10
	mul_s	$f3, $f3, $f16
	.loc	8 73 50
	mul_s	$13, $13, $9
	FPMAX	$14, $f17, $zero
	mul_s	$f4, $f10, $f16
	FPMIN	$f7, $f2, $5
	.loc	8 75 36
	FPMAX	$14, $f19, $14
	.loc	8 76 36
	FPMIN	$f7, $f3, $f7
	.loc	8 75 36
	FPMAX	$f6, $13, $14
	.loc	8 76 36
	FPMIN	$f7, $f4, $f7
	.loc	8 87 12
	c_ole_s	$f6, $f7
	bc1t	.trax_main.22
	move	$27, $5
.trax_main.21:
	j	.trax_main.81
	lw	$23, 268($sp)
.trax_main.22:
	.loc	5 10 25
	c_ole_s	$5, $f6
	bc1f	.trax_main.24
	move	$27, $5
.trax_main.23:
	j	.trax_main.81
	lw	$23, 268($sp)
.trax_main.24:
	xori	$f10, $8, 1
	addiu	$f0, $8, 1
	xori	$f11, $8, 2
	lw	$f2, 16($sp)
	move	$1, $f24
	movz	$1, $f2, $f10
	lw	$f22, 128($sp)
	movz	$f0, $f22, $f11
	lw	$f25, 12($sp)
	movz	$1, $f25, $8
	addiu	$14, $f0, 1
	xori	$f14, $f0, 2
	movz	$14, $f22, $f14
	c_olt_s	$1, $zero
	move	$7, $f0
	movt	$7, $14, $fcc0
	movt	$14, $f0, $fcc0
	xori	$f15, $7, 1
	xori	$f7, $14, 1
	move	$f14, $f24
	movz	$f14, $f2, $f15
	move	$f6, $f24
	movz	$f6, $f2, $f7
	movz	$f14, $f25, $7
	movz	$f6, $f25, $14
	.loc	10 48 16
	div_s	$f10, $f14, $1
	div_s	$f11, $f6, $1
	FPINV	$13, $1
	xori	$25, $7, 1
	xori	$26, $8, 1
	xori	$f19, $14, 1
	move	$24, $20
	movz	$24, $fp, $25
	move	$25, $20
	movz	$25, $fp, $26
	move	$f14, $20
	movz	$f14, $fp, $f19
	movz	$24, $19, $7
	movz	$25, $19, $8
	movz	$f14, $19, $14
	.loc	9 42 57
	addiu	$f17, $sp, 360
	.loc	9 43 47
	addiu	$26, $sp, 616
	move	$27, $5
	lw	$1, 128($sp)
	lw	$f6, 128($sp)
	lw	$23, 268($sp)
.trax_main.25:
	sll	$3, $f6, 3
	.loc	9 33 30
	addu	$f19, $f18, $3
	.loc	9 34 27
	LOAD	$3, $f19, 6
	.loc	9 36 21
	bgez	$3, .trax_main.36
	nop
.trax_main.26:
	LOAD	$f6, $f19, 7
	sll	$3, $f6, 3
	.loc	9 37 52
	addu	$f0, $f18, $3
	.loc	8 71 75
	addu	$4, $f0, $12
	.loc	8 72 79
	addu	$3, $f0, $15
	.loc	8 71 75
	LOAD	$f7, $4, 0
	.loc	8 71 29
	addu	$f12, $f0, $6
	.loc	8 73 79
	addu	$f3, $f0, $2
	.loc	8 72 79
	LOAD	$f8, $3, 0
	addu	$f19, $f0, $f9
	.loc	8 71 29
	LOAD	$f15, $f12, 0
	.loc	8 73 79
	LOAD	$16, $f3, 0
	addu	$f0, $f0, $f1
	.loc	8 72 34
	LOAD	$f4, $f19, 1
	.loc	8 73 34
	LOAD	$f2, $f0, 2
	.loc	8 71 81
	sub_s	$22, $f7, $19
	.loc	8 72 85
	sub_s	$21, $f8, $fp
	.loc	8 71 35
	sub_s	$f7, $f15, $19
	.loc	8 73 85
	sub_s	$f8, $16, $20
	.loc	8 71 92
	mul_s	$16, $22, $11
	.loc	8 72 39
	sub_s	$f4, $f4, $fp
	.loc	8 72 96
	mul_s	$f15, $21, $10
	.loc	8 73 39
	sub_s	$f2, $f2, $20
	.loc	8 71 46
	mul_s	$f7, $f7, $11
	.loc	8 73 96
	mul_s	$f8, $f8, $9
	mul_s	$16, $16, $f16
	.loc	8 72 50
	mul_s	$f4, $f4, $10
	mul_s	$f15, $f15, $f16
	.loc	8 73 50
	mul_s	$f2, $f2, $9
	FPMAX	$f7, $f7, $zero
	mul_s	$f8, $f8, $f16
	.loc	8 76 36
	FPMIN	$21, $16, $27
	.loc	8 75 36
	FPMAX	$f4, $f4, $f7
	.loc	8 76 36
	FPMIN	$f15, $f15, $21
	.loc	8 75 36
	FPMAX	$f7, $f2, $f4
	.loc	8 76 36
	FPMIN	$f2, $f8, $f15
	c_ole_s	$f7, $f2
	movf	$f7, $5, $fcc0
	.loc	5 10 25
	c_olt_s	$f7, $5
	bc1f	.trax_main.31.d
	c_olt_s	$f7, $5
.trax_main.28:
	.loc	8 71 75
	LOAD	$21, $4, 8
	.loc	8 72 79
	LOAD	$16, $3, 8
	.loc	8 71 29
	LOAD	$f8, $f12, 8
	.loc	8 73 79
	LOAD	$f15, $f3, 8
	.loc	8 72 34
	LOAD	$f4, $f19, 9
	.loc	8 73 34
	LOAD	$f2, $f0, 10
	.loc	8 71 81
	sub_s	$22, $21, $19
	.loc	8 72 85
	sub_s	$21, $16, $fp
	.loc	8 71 35
	sub_s	$f8, $f8, $19
	.loc	8 73 85
	sub_s	$f15, $f15, $20
	.loc	8 71 92
	mul_s	$16, $22, $11
	.loc	8 72 39
	sub_s	$f4, $f4, $fp
	.loc	8 72 96
	mul_s	$21, $21, $10
	.loc	8 73 39
	sub_s	$f2, $f2, $20
	.loc	8 71 46
	mul_s	$f8, $f8, $11
	.loc	8 73 96
	mul_s	$f15, $f15, $9
	mul_s	$22, $16, $f16
	.loc	8 72 50
	mul_s	$f4, $f4, $10
	mul_s	$21, $21, $f16
	.loc	8 73 50
	mul_s	$f2, $f2, $9
	FPMAX	$f29, $f8, $zero
	mul_s	$f8, $f15, $f16
	.loc	8 76 36
	FPMIN	$f15, $22, $27
	.loc	8 75 36
	FPMAX	$f4, $f4, $f29
	.loc	8 76 36
	FPMIN	$22, $21, $f15
	.loc	8 75 36
	FPMAX	$f15, $f2, $f4
	.loc	8 76 36
	FPMIN	$f2, $f8, $22
	c_ole_s	$f15, $f2
	movf	$f15, $5, $fcc0
	.loc	5 10 25
	c_olt_s	$f15, $5
	bc1f	.trax_main.31
	addiu	$f8, $f6, 1
.trax_main.30:
	c_ole_s	$f7, $f15
	sll	$3, $1, 2
	move	$4, $f6
	movt	$4, $f8, $fcc0
	.loc	9 42 28
	addu	$f0, $f17, $3
	sw	$4, 0($f0)
	movt	$f7, $f15, $fcc0
	.loc	9 43 25
	addu	$3, $26, $3
	sw	$f7, 0($3)
	movt	$f8, $f6, $fcc0
	addiu	$1, $1, 1
	.loc	9 45 24
	j	.trax_main.25
	move	$f6, $f8
.trax_main.31:
	.loc	5 10 25
	c_olt_s	$f7, $5
.trax_main.31.d:
	bc1t	.trax_main.25
	nop
.trax_main.33:
	LOAD	$f7, $4, 8
	LOAD	$f15, $3, 8
	LOAD	$f2, $f12, 8
	LOAD	$f3, $f3, 8
	LOAD	$4, $f19, 9
	LOAD	$3, $f0, 10
	sub_s	$f12, $f7, $19
	sub_s	$f19, $f15, $fp
	sub_s	$f0, $f2, $19
	sub_s	$f2, $f3, $20
	mul_s	$f15, $f12, $11
	sub_s	$4, $4, $fp
	mul_s	$f3, $f19, $10
	sub_s	$3, $3, $20
	mul_s	$f0, $f0, $11
	mul_s	$f2, $f2, $9
	mul_s	$f19, $f15, $f16
	mul_s	$4, $4, $10
	mul_s	$f3, $f3, $f16
	mul_s	$3, $3, $9
	FPMAX	$f4, $f0, $zero
	mul_s	$f0, $f2, $f16
	FPMIN	$f2, $f19, $27
	FPMAX	$4, $4, $f4
	FPMIN	$f2, $f3, $f2
	FPMAX	$3, $3, $4
	FPMIN	$4, $f0, $f2
	c_ole_s	$3, $4
	movf	$3, $5, $fcc0
	c_olt_s	$3, $5
	bc1t	.trax_main.25
	addiu	$f6, $f6, 1
	j	.trax_main.76
	nop
.trax_main.36:
	.loc	7 262 25
	blez	$3, .trax_main.76
	.loc	9 35 27
	LOAD	$f12, $f19, 7
.trax_main.37:
	lw	$f3, 128($sp)
.trax_main.39:
	.loc	7 184 50
	addu	$f6, $f12, $8
	.loc	7 187 63
	LOAD	$f19, $f6, 6
	.loc	7 186 63
	LOAD	$4, $f6, 3
	.loc	7 184 18
	addu	$f8, $f12, $7
	.loc	7 184 34
	addu	$f20, $f12, $14
	.loc	7 187 23
	LOAD	$f2, $f8, 6
	.loc	7 186 43
	LOAD	$f4, $f20, 3
	.loc	7 187 43
	LOAD	$f0, $f20, 6
	.loc	7 186 23
	LOAD	$f15, $f8, 3
	.loc	7 197 58
	sub_s	$21, $f19, $25
	.loc	7 196 58
	sub_s	$22, $4, $25
	.loc	7 197 22
	sub_s	$4, $f2, $24
	.loc	7 200 29
	mul_s	$f2, $f10, $21
	.loc	7 196 40
	sub_s	$f4, $f4, $f14
	.loc	7 199 51
	mul_s	$f7, $f11, $22
	.loc	7 197 40
	sub_s	$f21, $f0, $f14
	.loc	7 200 51
	mul_s	$f22, $f11, $21
	.loc	7 196 22
	sub_s	$f15, $f15, $24
	.loc	7 199 29
	mul_s	$f25, $f10, $22
	.loc	7 200 29
	sub_s	$f19, $4, $f2
	.loc	7 199 51
	sub_s	$f0, $f4, $f7
	.loc	7 200 51
	sub_s	$f23, $f21, $f22
	.loc	7 199 29
	sub_s	$f7, $f15, $f25
	.loc	7 143 19
	mul_s	$16, $f19, $f0
	.loc	7 143 27
	mul_s	$f15, $f23, $f7
	sub_s	$4, $16, $f15
	.loc	7 144 23
	c_eq_s	$4, $zero
	bc1f	.trax_main.42
	nop
.trax_main.41:
	mul_s	$4, $f13, $f19
	mul_s	$f2, $f13, $f0
	mul_s	$f4, $f13, $f23
	mul_s	$f22, $f13, $f7
	.loc	7 134 27
	sub_s	$f25, $4, $f19
	.loc	7 134 47
	sub_s	$f26, $f2, $f0
	.loc	7 134 27
	sub_s	$f21, $f4, $f23
	.loc	7 134 47
	sub_s	$f27, $f22, $f7
	.loc	7 134 27
	sub_s	$4, $4, $f25
	.loc	7 134 47
	sub_s	$f25, $f2, $f26
	.loc	7 134 27
	sub_s	$f21, $f4, $f21
	.loc	7 134 47
	sub_s	$f29, $f22, $f27
	.loc	7 135 20
	sub_s	$f26, $f19, $4
	.loc	7 136 34
	mul_s	$f2, $4, $f25
	.loc	7 135 20
	sub_s	$f27, $f23, $f21
	.loc	7 136 34
	mul_s	$f4, $f21, $f29
	.loc	7 135 33
	sub_s	$f28, $f0, $f25
	.loc	7 136 34
	sub_s	$f2, $16, $f2
	.loc	7 136 45
	mul_s	$f31, $f26, $f25
	.loc	7 135 33
	sub_s	$f22, $f7, $f29
	.loc	7 136 34
	sub_s	$f15, $f15, $f4
	.loc	7 136 45
	mul_s	$f25, $f27, $f29
	sub_s	$f2, $f2, $f31
	.loc	7 136 56
	mul_s	$f4, $4, $f28
	.loc	7 136 45
	sub_s	$4, $f15, $f25
	.loc	7 136 56
	mul_s	$f21, $f21, $f22
	.loc	7 136 17
	mul_s	$f15, $f26, $f28
	.loc	7 136 56
	sub_s	$f2, $f2, $f4
	.loc	7 136 17
	mul_s	$f4, $f27, $f22
	.loc	7 136 56
	sub_s	$4, $4, $f21
	sub_s	$f2, $f15, $f2
	sub_s	$4, $f4, $4
	.loc	7 145 60
	sub_s	$4, $f2, $4
.trax_main.42:
	.loc	7 185 63
	LOAD	$f6, $f6, 0
	.loc	7 185 23
	LOAD	$f2, $f8, 0
	.loc	7 185 43
	LOAD	$f4, $f20, 0
	.loc	7 195 58
	sub_s	$f6, $f6, $25
	.loc	7 195 22
	sub_s	$f2, $f2, $24
	.loc	7 198 29
	mul_s	$f8, $f10, $f6
	.loc	7 195 40
	sub_s	$f4, $f4, $f14
	.loc	7 198 51
	mul_s	$f15, $f11, $f6
	.loc	7 198 29
	sub_s	$f20, $f2, $f8
	.loc	7 198 51
	sub_s	$16, $f4, $f15
	.loc	7 143 19
	mul_s	$f21, $f20, $f23
	.loc	7 143 27
	mul_s	$f15, $16, $f19
	sub_s	$f8, $f21, $f15
	.loc	7 144 23
	c_eq_s	$f8, $zero
	bc1f	.trax_main.45
	mul_s	$f2, $f13, $f20
.trax_main.44:
	mul_s	$f4, $f13, $f23
	mul_s	$f25, $f13, $16
	mul_s	$f27, $f13, $f19
	.loc	7 134 27
	sub_s	$f8, $f2, $f20
	sub_s	$f22, $f4, $f23
	sub_s	$f26, $f25, $16
	sub_s	$f28, $f27, $f19
	sub_s	$f8, $f2, $f8
	sub_s	$f22, $f4, $f22
	sub_s	$f26, $f25, $f26
	sub_s	$f30, $f27, $f28
	.loc	7 135 20
	sub_s	$f27, $f20, $f8
	.loc	7 136 34
	mul_s	$f2, $f8, $f22
	.loc	7 135 20
	sub_s	$f28, $16, $f26
	.loc	7 136 34
	mul_s	$f4, $f26, $f30
	sub_s	$f29, $f23, $f22
	sub_s	$f2, $f21, $f2
	.loc	7 136 45
	mul_s	$f31, $f27, $f22
	sub_s	$f19, $f19, $f30
	.loc	7 136 34
	sub_s	$f4, $f15, $f4
	.loc	7 136 45
	mul_s	$f15, $f28, $f30
	sub_s	$f2, $f2, $f31
	.loc	7 136 56
	mul_s	$f8, $f8, $f29
	.loc	7 136 45
	sub_s	$f4, $f4, $f15
	.loc	7 136 56
	mul_s	$f21, $f26, $f19
	.loc	7 136 17
	mul_s	$f15, $f27, $f29
	.loc	7 136 56
	sub_s	$f2, $f2, $f8
	.loc	7 136 17
	mul_s	$f8, $f28, $f19
	.loc	7 136 56
	sub_s	$f4, $f4, $f21
	sub_s	$f2, $f15, $f2
	sub_s	$f4, $f8, $f4
	.loc	7 145 60
	sub_s	$f8, $f2, $f4
.trax_main.45:
	.loc	7 143 19
	mul_s	$f21, $f7, $16
	.loc	7 143 27
	mul_s	$f15, $f0, $f20
	sub_s	$f19, $f21, $f15
	.loc	7 144 23
	c_eq_s	$f19, $zero
	bc1f	.trax_main.48
	mul_s	$f2, $f13, $f7
.trax_main.47:
	mul_s	$f4, $f13, $16
	mul_s	$f23, $f13, $f0
	mul_s	$f25, $f13, $f20
	sub_s	$f19, $f2, $f7
	sub_s	$f22, $f4, $16
	sub_s	$f26, $f23, $f0
	sub_s	$f27, $f25, $f20
	sub_s	$f19, $f2, $f19
	sub_s	$f22, $f4, $f22
	sub_s	$f23, $f23, $f26
	sub_s	$f27, $f25, $f27
	sub_s	$f7, $f7, $f19
	.loc	7 136 34
	mul_s	$f2, $f19, $f22
	sub_s	$f0, $f0, $f23
	mul_s	$f4, $f23, $f27
	sub_s	$f26, $16, $f22
	sub_s	$f2, $f21, $f2
	.loc	7 136 45
	mul_s	$f28, $f7, $f22
	sub_s	$16, $f20, $f27
	.loc	7 136 34
	sub_s	$f4, $f15, $f4
	.loc	7 136 45
	mul_s	$f20, $f0, $f27
	sub_s	$f2, $f2, $f28
	.loc	7 136 56
	mul_s	$f15, $f19, $f26
	.loc	7 136 45
	sub_s	$f4, $f4, $f20
	.loc	7 136 56
	mul_s	$f19, $f23, $16
	.loc	7 136 17
	mul_s	$f7, $f7, $f26
	.loc	7 136 56
	sub_s	$f2, $f2, $f15
	.loc	7 136 17
	mul_s	$f0, $f0, $16
	.loc	7 136 56
	sub_s	$f4, $f4, $f19
	sub_s	$f2, $f7, $f2
	sub_s	$f0, $f0, $f4
	.loc	7 145 60
	sub_s	$f19, $f2, $f0
.trax_main.48:
	.loc	7 204 14
	c_olt_s	$4, $zero
	bc1t	.trax_main.55
	.loc	7 204 26
	c_olt_s	$f8, $zero
.trax_main.50:
	bc1t	.trax_main.55
	.loc	7 204 38
	c_olt_s	$f19, $zero
.trax_main.52:
	bc1f	.trax_main.62.d
	.loc	7 206 21
	add_s	$f0, $4, $f8
.trax_main.55:
	.loc	7 204 52
	c_olt_s	$zero, $4
	bc1f	.trax_main.57.d
	.loc	7 204 64
	c_olt_s	$zero, $f8
.trax_main.56:
	lw	$4, 128($sp)
	lw	$f0, 128($sp)
	move	$f2, $5
	.loc	7 204 52
	j	.trax_main.72
	lw	$f4, 128($sp)
.trax_main.57:
	.loc	7 204 64
	c_olt_s	$zero, $f8
.trax_main.57.d:
	bc1f	.trax_main.59.d
	.loc	7 204 76
	c_olt_s	$zero, $f19
.trax_main.58:
	lw	$4, 128($sp)
	lw	$f0, 128($sp)
	move	$f2, $5
	.loc	7 204 64
	j	.trax_main.72
	lw	$f4, 128($sp)
.trax_main.59:
	.loc	7 204 76
	c_olt_s	$zero, $f19
.trax_main.59.d:
	bc1f	.trax_main.62.d
	.loc	7 206 21
	add_s	$f0, $4, $f8
.trax_main.60:
	lw	$4, 128($sp)
	lw	$f0, 128($sp)
	move	$f2, $5
	.loc	7 204 76
	j	.trax_main.72
	lw	$f4, 128($sp)
.trax_main.62:
	.loc	7 206 21
	add_s	$f0, $4, $f8
.trax_main.62.d:
	.loc	7 206 25
	add_s	$f7, $f0, $f19
	.loc	7 207 17
	and_m	$f0, $f7, $f5
	.loc	7 207 24
	c_olt_s	$zero, $f0
	bc1t	.trax_main.64.d
	.loc	7 211 22
	c_olt_s	$f7, $zero
.trax_main.63:
	lw	$4, 128($sp)
	lw	$f0, 128($sp)
	move	$f2, $5
	.loc	7 207 24
	j	.trax_main.72
	lw	$f4, 128($sp)
.trax_main.64:
	.loc	7 211 22
	c_olt_s	$f7, $zero
.trax_main.64.d:
	bc1f	.trax_main.66
	mul_s	$f0, $13, $f6
.trax_main.65:
	mul_s	$f2, $13, $22
	mul_s	$f0, $4, $f0
	mul_s	$f2, $f8, $f2
	mul_s	$f4, $13, $21
	add_s	$f0, $f0, $f2
	mul_s	$f2, $f19, $f4
	add_s	$f0, $f0, $f2
	.loc	7 211 30
	j	.trax_main.67
	neg_s	$f15, $f0
.trax_main.66:
	.loc	7 209 24
	mul_s	$f0, $13, $f6
	.loc	7 209 41
	mul_s	$f2, $13, $22
	.loc	7 210 26
	mul_s	$f0, $4, $f0
	.loc	7 210 35
	mul_s	$f2, $f8, $f2
	.loc	7 209 58
	mul_s	$f4, $13, $21
	.loc	7 210 35
	add_s	$f0, $f0, $f2
	.loc	7 210 44
	mul_s	$f2, $f19, $f4
	add_s	$f15, $f0, $f2
.trax_main.67:
	.loc	7 212 30
	neg_s	$f0, $f7
	c_olt_s	$f7, $zero
	movf	$f0, $f7, $fcc0
	mul_s	$f2, $zero, $f0
	.loc	7 213 23
	c_olt_s	$f2, $f15
	bc1t	.trax_main.69.d
	.loc	7 213 42
	mul_s	$f0, $27, $f0
.trax_main.68:
	lw	$4, 128($sp)
	lw	$f0, 128($sp)
	move	$f2, $5
	.loc	7 213 23
	j	.trax_main.72
	lw	$f4, 128($sp)
.trax_main.69:
	.loc	7 213 42
	mul_s	$f0, $27, $f0
.trax_main.69.d:
	c_ole_s	$f15, $f0
	bc1t	.trax_main.71.d
	FPINV	$f0, $f7
.trax_main.70:
	lw	$4, 128($sp)
	lw	$f0, 128($sp)
	move	$f2, $5
	j	.trax_main.72
	lw	$f4, 128($sp)
.trax_main.71:
	FPINV	$f0, $f7
.trax_main.71.d:
	mul_s	$f2, $13, $f6
	mul_s	$f4, $13, $22
	mul_s	$f2, $4, $f2
	mul_s	$f4, $f8, $f4
	mul_s	$f6, $13, $21
	add_s	$f2, $f2, $f4
	mul_s	$f4, $f19, $f6
	add_s	$f2, $f2, $f4
	.loc	7 216 26
	mul_s	$f2, $f2, $f0
	.loc	7 232 16
	mul_s	$4, $4, $f0
	.loc	7 233 16
	mul_s	$f4, $f8, $f0
	.loc	7 234 16
	mul_s	$f0, $f19, $f0
.trax_main.72:
	c_olt_s	$f2, $27
	addiu	$f3, $f3, 1
	FPMIN	$27, $f2, $27
	movt	$23, $f12, $fcc0
	.loc	7 262 25
	bne	$f3, $3, .trax_main.39
	addiu	$f12, $f12, 11
.trax_main.76:
	.loc	9 61 23
	beqz	$1, .trax_main.81
	sll	$3, $1, 2
.trax_main.78:
	addu	$4, $26, $3
	.loc	9 64 25
	lw	$4, -4($4)
	.loc	9 64 31
	c_olt_s	$4, $27
	bc1f	.trax_main.80
	addu	$3, $f17, $3
.trax_main.79:
	.loc	9 67 27
	lw	$f6, -4($3)
	j	.trax_main.25
	addiu	$1, $1, -1
.trax_main.80:
	.loc	9 64 31
	j	.trax_main.76
	addiu	$1, $1, -1
.trax_main.81:
	.loc	1 66 29
	bgez	$23, .trax_main.83
	nop
.trax_main.82:
	lw	$f10, 112($sp)
	lw	$f21, 20($sp)
	.loc	4 24 82
	mul_s	$8, $f21, $f10
	lw	$f1, 108($sp)
	lw	$21, 24($sp)
	.loc	4 24 93
	mul_s	$9, $21, $f1
	lw	$13, 28($sp)
	lw	$f11, 104($sp)
	.loc	4 24 104
	mul_s	$10, $13, $f11
	lw	$26, 56($sp)
	.loc	4 22 82
	add_s	$26, $26, $8
	lw	$24, 60($sp)
	sw	$26, 56($sp)
	.loc	4 22 93
	add_s	$24, $24, $9
	lw	$f12, 64($sp)
	sw	$24, 60($sp)
	.loc	4 22 104
	add_s	$f12, $f12, $10
	sw	$f12, 64($sp)
	lw	$9, 68($sp)
	lw	$10, 136($sp)
	lw	$27, 120($sp)
	lw	$4, 240($sp)
	lw	$f1, 124($sp)
	lw	$f4, 156($sp)
	lw	$f10, 244($sp)
	.loc	1 67 68
	j	.trax_main.333
	lw	$f17, 116($sp)
.trax_main.83:
	.loc	4 53 79
	LOAD	$27, $23, 4
	sw	$27, 200($sp)
	LOAD	$1, $23, 1
	sw	$1, 204($sp)
	.loc	4 53 95
	LOAD	$22, $23, 8
	sw	$22, 180($sp)
	LOAD	$15, $23, 2
	sw	$15, 188($sp)
	LOAD	$f28, $23, 5
	sw	$f28, 184($sp)
	.loc	4 53 79
	LOAD	$11, $23, 7
	sw	$11, 196($sp)
	.loc	4 53 63
	LOAD	$2, $23, 6
	sw	$2, 208($sp)
	LOAD	$f31, $23, 0
	sw	$f31, 216($sp)
	LOAD	$6, $23, 3
	.loc	4 23 93
	sub_s	$f19, $27, $1
	.loc	4 23 104
	sub_s	$8, $22, $15
	sub_s	$9, $f28, $15
	.loc	4 23 93
	sub_s	$10, $11, $1
	.loc	4 23 82
	sub_s	$11, $2, $f31
	sub_s	$12, $6, $f31
	.loc	4 31 21
	mul_s	$13, $f19, $8
	.loc	4 31 33
	mul_s	$14, $9, $10
	.loc	4 31 44
	mul_s	$9, $9, $11
	.loc	4 31 56
	mul_s	$15, $12, $8
	.loc	4 31 33
	sub_s	$8, $13, $14
	.loc	4 31 56
	sub_s	$9, $9, $15
	.loc	4 31 67
	mul_s	$10, $12, $10
	.loc	4 31 79
	mul_s	$12, $f19, $11
	.loc	4 27 73
	mul_s	$11, $8, $8
	.loc	4 27 85
	mul_s	$13, $9, $9
	.loc	4 31 79
	sub_s	$10, $10, $12
	.loc	4 27 85
	add_s	$11, $11, $13
	.loc	4 27 97
	mul_s	$12, $10, $10
	add_s	$11, $11, $12
	FPINVSQRT	$11, $11
	.loc	4 25 78
	mul_s	$f15, $8, $11
	sw	$f15, 36($sp)
	.loc	4 25 87
	mul_s	$9, $9, $11
	lw	$f25, 12($sp)
	sw	$9, 40($sp)
	.loc	4 27 73
	mul_s	$8, $f15, $f25
	lw	$12, 40($sp)
	lw	$f2, 16($sp)
	.loc	4 27 85
	mul_s	$9, $12, $f2
	.loc	4 25 96
	mul_s	$14, $10, $11
	.loc	4 27 85
	add_s	$8, $8, $9
	.loc	4 27 97
	mul_s	$9, $14, $f24
	add_s	$8, $8, $9
	.loc	3 35 98
	c_olt_s	$zero, $8
	bc1t	.trax_main.85
	sw	$14, 44($sp)
.trax_main.84:
	lw	$f19, 228($sp)
	j	.trax_main.86
	lw	$f27, 224($sp)
.trax_main.85:
	lw	$f15, 36($sp)
	.loc	4 26 62
	neg_s	$f15, $f15
	lw	$9, 40($sp)
	sw	$f15, 36($sp)
	.loc	4 26 68
	neg_s	$9, $9
	lw	$14, 44($sp)
	sw	$9, 40($sp)
	.loc	4 26 74
	neg_s	$14, $14
	sw	$14, 44($sp)
	lw	$f19, 228($sp)
	lw	$f27, 224($sp)
.trax_main.86:
	lw	$f19, 228($sp)
	lw	$f27, 224($sp)
	.loc	7 95 18
	c_ole_s	$f27, $f19
	bc1f	.trax_main.91
	and_m	$8, $f24, $f5
.trax_main.88:
	lw	$f19, 228($sp)
	.loc	7 95 30
	c_ole_s	$8, $f19
	bc1f	.trax_main.91.d
	and_m	$8, $f24, $f5
.trax_main.89:
	j	.trax_main.92
	lw	$f7, 128($sp)
.trax_main.91:
	and_m	$8, $f24, $f5
.trax_main.91.d:
	lw	$f27, 224($sp)
	c_ole_s	$8, $f27
	lw	$3, 220($sp)
	lw	$f22, 148($sp)
	move	$f7, $3
	movt	$f7, $f22, $fcc0
.trax_main.92:
	xori	$10, $f7, 1
	addiu	$9, $f7, 1
	xori	$11, $f7, 2
	lw	$f2, 16($sp)
	move	$8, $f24
	movz	$8, $f2, $10
	lw	$f22, 128($sp)
	movz	$9, $f22, $11
	lw	$f25, 12($sp)
	movz	$8, $f25, $f7
	addiu	$10, $9, 1
	xori	$11, $9, 2
	movz	$10, $f22, $11
	c_olt_s	$8, $zero
	move	$12, $9
	movt	$12, $10, $fcc0
	movt	$10, $9, $fcc0
	xori	$11, $12, 1
	xori	$14, $10, 1
	move	$9, $f24
	movz	$9, $f2, $11
	move	$13, $f24
	movz	$13, $f2, $14
	movz	$9, $f25, $12
	movz	$13, $f25, $10
	.loc	10 48 16
	div_s	$11, $9, $8
	div_s	$9, $13, $8
	.loc	7 184 50
	addu	$13, $23, $f7
	.loc	7 187 63
	LOAD	$1, $13, 6
	.loc	7 186 63
	LOAD	$24, $13, 3
	.loc	7 184 18
	addu	$25, $23, $12
	xori	$15, $f7, 1
	.loc	7 184 34
	addu	$14, $23, $10
	.loc	7 187 23
	LOAD	$2, $25, 6
	move	$26, $20
	movz	$26, $fp, $15
	.loc	7 186 43
	LOAD	$3, $14, 3
	.loc	7 187 43
	LOAD	$27, $14, 6
	.loc	7 186 23
	LOAD	$15, $25, 3
	xori	$f1, $12, 1
	movz	$26, $19, $f7
	xori	$4, $10, 1
	move	$f0, $20
	movz	$f0, $fp, $f1
	.loc	7 197 58
	sub_s	$f3, $1, $26
	move	$1, $20
	movz	$1, $fp, $4
	.loc	7 196 58
	sub_s	$f9, $24, $26
	movz	$f0, $19, $12
	movz	$1, $19, $10
	.loc	7 197 22
	sub_s	$7, $2, $f0
	.loc	7 200 29
	mul_s	$f1, $11, $f3
	.loc	7 196 40
	sub_s	$24, $3, $1
	.loc	7 199 51
	mul_s	$2, $9, $f9
	.loc	7 197 40
	sub_s	$27, $27, $1
	.loc	7 200 51
	mul_s	$3, $9, $f3
	.loc	7 196 22
	sub_s	$15, $15, $f0
	.loc	7 199 29
	mul_s	$4, $11, $f9
	.loc	7 200 29
	sub_s	$12, $7, $f1
	.loc	7 199 51
	sub_s	$f7, $24, $2
	.loc	7 200 51
	sub_s	$7, $27, $3
	.loc	7 199 29
	sub_s	$10, $15, $4
	.loc	7 143 19
	mul_s	$24, $12, $f7
	.loc	7 143 27
	mul_s	$15, $7, $10
	sub_s	$f1, $24, $15
	.loc	7 144 23
	c_eq_s	$f1, $zero
	bc1f	.trax_main.95
	.loc	7 133 26
	mul_s	$3, $f13, $12
.trax_main.94:
	.loc	7 133 44
	mul_s	$4, $f13, $f7
	.loc	7 133 26
	mul_s	$27, $f13, $7
	.loc	7 133 44
	mul_s	$f1, $f13, $10
	.loc	7 134 27
	sub_s	$f2, $3, $12
	.loc	7 134 47
	sub_s	$f4, $4, $f7
	.loc	7 134 27
	sub_s	$f6, $27, $7
	.loc	7 134 47
	sub_s	$f10, $f1, $10
	.loc	7 134 27
	sub_s	$2, $3, $f2
	.loc	7 134 47
	sub_s	$f8, $4, $f4
	.loc	7 134 27
	sub_s	$27, $27, $f6
	.loc	7 134 47
	sub_s	$4, $f1, $f10
	.loc	7 135 20
	sub_s	$f1, $12, $2
	.loc	7 136 34
	mul_s	$f10, $2, $f8
	.loc	7 135 20
	sub_s	$3, $7, $27
	.loc	7 136 34
	mul_s	$f2, $27, $4
	.loc	7 135 33
	sub_s	$f6, $f7, $f8
	.loc	7 136 34
	sub_s	$f4, $24, $f10
	.loc	7 136 45
	mul_s	$f8, $f1, $f8
	.loc	7 135 33
	sub_s	$24, $10, $4
	.loc	7 136 34
	sub_s	$f2, $15, $f2
	.loc	7 136 45
	mul_s	$4, $3, $4
	sub_s	$f8, $f4, $f8
	.loc	7 136 56
	mul_s	$f10, $2, $f6
	.loc	7 136 45
	sub_s	$2, $f2, $4
	.loc	7 136 56
	mul_s	$4, $27, $24
	.loc	7 136 17
	mul_s	$f11, $f1, $f6
	.loc	7 136 56
	sub_s	$f10, $f8, $f10
	.loc	7 136 17
	mul_s	$3, $3, $24
	.loc	7 136 56
	sub_s	$4, $2, $4
	sub_s	$2, $f11, $f10
	sub_s	$3, $3, $4
	.loc	7 145 60
	sub_s	$f1, $2, $3
.trax_main.95:
	.loc	7 185 63
	LOAD	$27, $13, 0
	.loc	7 185 23
	LOAD	$2, $25, 0
	.loc	7 185 43
	LOAD	$13, $14, 0
	.loc	7 195 58
	sub_s	$f6, $27, $26
	.loc	7 195 22
	sub_s	$26, $2, $f0
	.loc	7 198 29
	mul_s	$2, $11, $f6
	.loc	7 195 40
	sub_s	$14, $13, $1
	.loc	7 198 51
	mul_s	$25, $9, $f6
	.loc	7 198 29
	sub_s	$24, $26, $2
	.loc	7 198 51
	sub_s	$f8, $14, $25
	.loc	7 143 19
	mul_s	$11, $24, $7
	.loc	7 143 27
	mul_s	$9, $f8, $12
	sub_s	$15, $11, $9
	.loc	7 144 23
	c_eq_s	$15, $zero
	bc1f	.trax_main.98
	.loc	7 133 26
	mul_s	$1, $f13, $24
.trax_main.97:
	mul_s	$27, $f13, $7
	mul_s	$13, $f13, $f8
	mul_s	$14, $f13, $12
	.loc	7 134 27
	sub_s	$f0, $1, $24
	sub_s	$f2, $27, $7
	sub_s	$15, $13, $f8
	sub_s	$26, $14, $12
	sub_s	$25, $1, $f0
	sub_s	$4, $27, $f2
	sub_s	$13, $13, $15
	sub_s	$15, $14, $26
	.loc	7 135 20
	sub_s	$f0, $24, $25
	.loc	7 136 34
	mul_s	$f2, $25, $4
	.loc	7 135 20
	sub_s	$14, $f8, $13
	.loc	7 136 34
	mul_s	$26, $13, $15
	sub_s	$7, $7, $4
	sub_s	$f2, $11, $f2
	.loc	7 136 45
	mul_s	$f4, $f0, $4
	sub_s	$12, $12, $15
	.loc	7 136 34
	sub_s	$26, $9, $26
	.loc	7 136 45
	mul_s	$27, $14, $15
	sub_s	$f2, $f2, $f4
	.loc	7 136 56
	mul_s	$f4, $25, $7
	.loc	7 136 45
	sub_s	$15, $26, $27
	.loc	7 136 56
	mul_s	$25, $13, $12
	.loc	7 136 17
	mul_s	$f10, $f0, $7
	.loc	7 136 56
	sub_s	$f11, $f2, $f4
	.loc	7 136 17
	mul_s	$26, $14, $12
	.loc	7 136 56
	sub_s	$27, $15, $25
	sub_s	$25, $f10, $f11
	sub_s	$26, $26, $27
	.loc	7 145 60
	sub_s	$15, $25, $26
.trax_main.98:
	.loc	7 143 19
	mul_s	$12, $10, $f8
	.loc	7 143 27
	mul_s	$11, $f7, $24
	sub_s	$9, $12, $11
	.loc	7 144 23
	c_eq_s	$9, $zero
	bc1f	.trax_main.101
	mul_s	$2, $f13, $10
.trax_main.100:
	mul_s	$27, $f13, $f8
	mul_s	$9, $f13, $f7
	mul_s	$13, $f13, $24
	sub_s	$7, $2, $10
	sub_s	$f0, $27, $f8
	sub_s	$14, $9, $f7
	sub_s	$26, $13, $24
	sub_s	$25, $2, $7
	sub_s	$4, $27, $f0
	sub_s	$9, $9, $14
	sub_s	$13, $13, $26
	sub_s	$7, $10, $25
	.loc	7 136 34
	mul_s	$f2, $25, $4
	sub_s	$10, $f7, $9
	mul_s	$14, $9, $13
	sub_s	$f0, $f8, $4
	sub_s	$f2, $12, $f2
	.loc	7 136 45
	mul_s	$f4, $7, $4
	sub_s	$12, $24, $13
	.loc	7 136 34
	sub_s	$14, $11, $14
	.loc	7 136 45
	mul_s	$24, $10, $13
	sub_s	$f2, $f2, $f4
	.loc	7 136 56
	mul_s	$f4, $25, $f0
	.loc	7 136 45
	sub_s	$13, $14, $24
	.loc	7 136 56
	mul_s	$24, $9, $12
	.loc	7 136 17
	mul_s	$f7, $7, $f0
	.loc	7 136 56
	sub_s	$f8, $f2, $f4
	.loc	7 136 17
	mul_s	$25, $10, $12
	.loc	7 136 56
	sub_s	$26, $13, $24
	sub_s	$24, $f7, $f8
	sub_s	$25, $25, $26
	.loc	7 145 60
	sub_s	$9, $24, $25
.trax_main.101:
	.loc	7 204 14
	c_olt_s	$f1, $zero
	bc1t	.trax_main.108
	.loc	7 204 26
	c_olt_s	$15, $zero
.trax_main.103:
	bc1t	.trax_main.108
	.loc	7 204 38
	c_olt_s	$9, $zero
.trax_main.105:
	bc1f	.trax_main.115.d
	.loc	7 206 21
	add_s	$f4, $f1, $15
.trax_main.108:
	.loc	7 204 52
	c_olt_s	$zero, $f1
	bc1f	.trax_main.110.d
	.loc	7 204 64
	c_olt_s	$zero, $15
.trax_main.109:
	lw	$f1, 128($sp)
	move	$f3, $5
	lw	$f6, 128($sp)
	lw	$f7, 128($sp)
	.loc	7 204 52
	j	.trax_main.125
	lw	$f31, 216($sp)
.trax_main.110:
	.loc	7 204 64
	c_olt_s	$zero, $15
.trax_main.110.d:
	bc1f	.trax_main.112.d
	.loc	7 204 76
	c_olt_s	$zero, $9
.trax_main.111:
	lw	$f1, 128($sp)
	move	$f3, $5
	lw	$f6, 128($sp)
	lw	$f7, 128($sp)
	.loc	7 204 64
	j	.trax_main.125
	lw	$f31, 216($sp)
.trax_main.112:
	.loc	7 204 76
	c_olt_s	$zero, $9
.trax_main.112.d:
	bc1f	.trax_main.115.d
	.loc	7 206 21
	add_s	$f4, $f1, $15
.trax_main.113:
	lw	$f1, 128($sp)
	move	$f3, $5
	lw	$f6, 128($sp)
	lw	$f7, 128($sp)
	.loc	7 204 76
	j	.trax_main.125
	lw	$f31, 216($sp)
.trax_main.115:
	.loc	7 206 21
	add_s	$f4, $f1, $15
.trax_main.115.d:
	.loc	7 206 25
	add_s	$10, $f4, $9
	.loc	7 207 17
	and_m	$f7, $10, $f5
	.loc	7 207 24
	c_olt_s	$zero, $f7
	bc1t	.trax_main.117.d
	.loc	7 211 22
	c_olt_s	$10, $zero
.trax_main.116:
	lw	$f1, 128($sp)
	move	$f3, $5
	lw	$f6, 128($sp)
	lw	$f7, 128($sp)
	.loc	7 207 24
	j	.trax_main.125
	lw	$f31, 216($sp)
.trax_main.117:
	.loc	7 211 22
	c_olt_s	$10, $zero
.trax_main.117.d:
	bc1f	.trax_main.119
	FPINV	$3, $8
.trax_main.118:
	mul_s	$f0, $3, $f6
	mul_s	$f2, $3, $f9
	mul_s	$7, $f1, $f0
	mul_s	$f2, $15, $f2
	mul_s	$f0, $3, $f3
	add_s	$7, $7, $f2
	mul_s	$f0, $9, $f0
	add_s	$7, $7, $f0
	.loc	7 211 30
	j	.trax_main.120
	neg_s	$11, $7
.trax_main.119:
	FPINV	$f15, $8
	.loc	7 209 24
	mul_s	$11, $f15, $f6
	.loc	7 209 41
	mul_s	$12, $f15, $f9
	.loc	7 210 26
	mul_s	$f19, $f1, $11
	.loc	7 210 35
	mul_s	$11, $15, $12
	.loc	7 209 58
	mul_s	$12, $f15, $f3
	.loc	7 210 35
	add_s	$f19, $f19, $11
	.loc	7 210 44
	mul_s	$11, $9, $12
	add_s	$11, $f19, $11
.trax_main.120:
	.loc	7 212 30
	neg_s	$f8, $10
	c_olt_s	$10, $zero
	movf	$f8, $10, $fcc0
	mul_s	$f12, $zero, $f8
	.loc	7 213 23
	c_olt_s	$f12, $11
	bc1t	.trax_main.122.d
	mul_s	$f14, $5, $f8
.trax_main.121:
	lw	$f1, 128($sp)
	move	$f3, $5
	lw	$f6, 128($sp)
	lw	$f7, 128($sp)
	j	.trax_main.125
	lw	$f31, 216($sp)
.trax_main.122:
	mul_s	$f14, $5, $f8
.trax_main.122.d:
	.loc	7 213 42
	c_ole_s	$11, $f14
	bc1t	.trax_main.124.d
	FPINV	$f8, $8
.trax_main.123:
	lw	$f1, 128($sp)
	move	$f3, $5
	lw	$f6, 128($sp)
	lw	$f7, 128($sp)
	j	.trax_main.125
	lw	$f31, 216($sp)
.trax_main.124:
	FPINV	$f8, $8
.trax_main.124.d:
	FPINV	$f7, $10
	mul_s	$f15, $f8, $f6
	mul_s	$f17, $f8, $f9
	mul_s	$f14, $f1, $f15
	mul_s	$f15, $15, $f17
	mul_s	$f12, $f8, $f3
	add_s	$f11, $f14, $f15
	mul_s	$f14, $9, $f12
	.loc	7 232 16
	mul_s	$f1, $f1, $f7
	add_s	$f12, $f11, $f14
	.loc	7 233 16
	mul_s	$f6, $15, $f7
	.loc	7 216 26
	mul_s	$f3, $f12, $f7
	.loc	7 234 16
	mul_s	$f7, $9, $f7
	lw	$f31, 216($sp)
.trax_main.125:
	lw	$f31, 216($sp)
	.loc	4 25 78
	mul_s	$8, $f31, $f1
	mul_s	$13, $6, $f6
	lw	$1, 204($sp)
	sw	$6, 212($sp)
	.loc	4 25 87
	mul_s	$f3, $1, $f1
	lw	$27, 200($sp)
	mul_s	$f9, $27, $f6
	.loc	3 81 37
	and_m	$f14, $8, $f5
	.loc	3 81 51
	and_m	$f17, $13, $f5
	lw	$2, 208($sp)
	.loc	4 25 78
	mul_s	$14, $2, $f7
	.loc	3 82 37
	and_m	$f11, $f3, $f5
	.loc	3 82 51
	and_m	$f15, $f9, $f5
	lw	$11, 196($sp)
	.loc	4 25 87
	mul_s	$f10, $11, $f7
	lw	$15, 188($sp)
	.loc	4 25 96
	mul_s	$10, $15, $f1
	lw	$f28, 184($sp)
	mul_s	$11, $f28, $f6
	.loc	3 81 51
	add_s	$9, $f14, $f17
	.loc	3 82 51
	add_s	$f15, $f11, $f15
	.loc	3 81 65
	and_m	$15, $14, $f5
	.loc	3 82 65
	and_m	$f19, $f10, $f5
	.loc	3 83 37
	and_m	$f12, $10, $f5
	.loc	3 83 51
	and_m	$f14, $11, $f5
	lw	$22, 180($sp)
	.loc	4 25 96
	mul_s	$12, $22, $f7
	.loc	3 81 65
	add_s	$9, $9, $15
	.loc	3 82 65
	add_s	$15, $f15, $f19
	.loc	3 83 51
	add_s	$f15, $f12, $f14
	.loc	3 83 65
	and_m	$f17, $12, $f5
	lw	$f26, 176($sp)
	mul_s	$9, $f26, $9
	mul_s	$15, $f26, $15
	add_s	$f19, $f15, $f17
	lw	$f15, 36($sp)
	.loc	3 84 21
	and_m	$7, $f15, $f5
	lw	$f15, 40($sp)
	sw	$7, 132($sp)
	.loc	3 84 39
	and_m	$f11, $f15, $f5
	.loc	3 84 28
	mul_s	$9, $7, $9
	.loc	3 84 46
	mul_s	$15, $f11, $15
	mul_s	$24, $f26, $f19
	lw	$f6, 44($sp)
	.loc	3 84 57
	and_m	$25, $f6, $f5
	sw	$25, 172($sp)
	.loc	3 84 46
	add_s	$9, $9, $15
	lw	$15, 172($sp)
	.loc	3 84 64
	mul_s	$24, $15, $24
	add_s	$9, $9, $24
	lw	$f15, 36($sp)
	.loc	3 85 37
	mul_s	$f6, $9, $f15
	.loc	3 60 18
	c_olt_s	$zero, $f6
	bc1f	.trax_main.131
	sw	$f11, 192($sp)
.trax_main.126:
	add_s	$f7, $8, $13
	add_s	$f7, $f7, $14
	add_s	$6, $f7, $f6
	.loc	3 44 21
	and_m	$f6, $6, $f5
	lw	$f8, 168($sp)
	.loc	3 45 13
	c_olt_s	$f6, $f8
	bc1f	.trax_main.128
	nop
.trax_main.127:
	lw	$f22, 148($sp)
	sw	$f8, 168($sp)
	add_s	$f1, $6, $f22
	lw	$f4, 156($sp)
	.loc	3 46 20
	j	.trax_main.139
	lw	$f6, 40($sp)
.trax_main.128:
	lw	$f7, 164($sp)
	.loc	3 47 13
	c_olt_s	$f6, $f7
	bc1f	.trax_main.130
	sw	$f8, 168($sp)
.trax_main.129:
	lw	$8, 160($sp)
	sw	$f7, 164($sp)
	mul_s	$f6, $6, $8
	.loc	3 49 27
	and_m	$f11, $f6, $f5
	lw	$f4, 156($sp)
	mul_s	$f11, $f11, $f4
	.loc	3 49 32
	add_s	$f8, $f6, $f11
	lw	$f22, 152($sp)
	mul_s	$f1, $f8, $f22
	.loc	3 49 50
	j	.trax_main.139
	lw	$f6, 40($sp)
.trax_main.130:
	lw	$f4, 156($sp)
	sw	$f7, 164($sp)
	mul_s	$f17, $f6, $f4
	.loc	3 51 20
	add_s	$f1, $6, $f17
	j	.trax_main.139
	lw	$f6, 40($sp)
.trax_main.131:
	.loc	3 60 51
	c_olt_s	$f6, $zero
	bc1f	.trax_main.138
	lw	$f4, 156($sp)
.trax_main.132:
	add_s	$8, $8, $13
	add_s	$8, $8, $14
	add_s	$8, $8, $f6
	.loc	3 54 71
	neg_s	$8, $8
	.loc	3 44 21
	and_m	$13, $8, $f5
	lw	$f8, 168($sp)
	.loc	3 45 13
	c_olt_s	$13, $f8
	bc1f	.trax_main.134
	nop
.trax_main.133:
	lw	$f22, 148($sp)
	.loc	3 46 20
	j	.trax_main.137
	add_s	$f8, $8, $f22
.trax_main.134:
	lw	$f7, 164($sp)
	.loc	3 47 13
	c_olt_s	$13, $f7
	bc1f	.trax_main.136.d
	mul_s	$24, $13, $f4
.trax_main.135:
	lw	$f6, 160($sp)
	mul_s	$8, $8, $f6
	.loc	3 49 27
	and_m	$13, $8, $f5
	mul_s	$13, $13, $f4
	.loc	3 49 32
	add_s	$8, $8, $13
	lw	$f22, 152($sp)
	.loc	3 49 50
	j	.trax_main.137
	mul_s	$f8, $8, $f22
.trax_main.136:
	mul_s	$24, $13, $f4
.trax_main.136.d:
	.loc	3 51 20
	add_s	$f8, $8, $24
.trax_main.137:
	.loc	3 54 71
	neg_s	$f1, $f8
	.loc	3 60 74
	j	.trax_main.139
	lw	$f6, 40($sp)
.trax_main.138:
	.loc	4 22 82
	add_s	$f1, $8, $13
	add_s	$f1, $f1, $14
	.loc	3 59 19
	add_s	$f1, $f1, $f6
	lw	$f6, 40($sp)
.trax_main.139:
	lw	$f6, 40($sp)
	.loc	3 85 65
	mul_s	$f14, $9, $f6
	.loc	3 60 18
	c_olt_s	$zero, $f14
	bc1f	.trax_main.145
	add_s	$f17, $f3, $f9
.trax_main.140:
	add_s	$f17, $f17, $f10
	add_s	$f8, $f17, $f14
	.loc	3 44 21
	and_m	$f17, $f8, $f5
	lw	$26, 168($sp)
	.loc	3 45 13
	c_olt_s	$f17, $26
	bc1f	.trax_main.142
	nop
.trax_main.141:
	lw	$f22, 148($sp)
	add_s	$f9, $f8, $f22
	.loc	3 46 20
	j	.trax_main.153
	lw	$14, 44($sp)
.trax_main.142:
	lw	$f7, 164($sp)
	.loc	3 47 13
	c_olt_s	$f17, $f7
	bc1f	.trax_main.144.d
	mul_s	$8, $f17, $f4
.trax_main.143:
	lw	$f6, 160($sp)
	mul_s	$f17, $f8, $f6
	.loc	3 49 27
	and_m	$8, $f17, $f5
	mul_s	$8, $8, $f4
	.loc	3 49 32
	add_s	$f19, $f17, $8
	lw	$f22, 152($sp)
	mul_s	$f9, $f19, $f22
	.loc	3 49 50
	j	.trax_main.153
	lw	$14, 44($sp)
.trax_main.144:
	mul_s	$8, $f17, $f4
.trax_main.144.d:
	.loc	3 51 20
	add_s	$f9, $f8, $8
	j	.trax_main.153
	lw	$14, 44($sp)
.trax_main.145:
	.loc	3 60 51
	c_olt_s	$f14, $zero
	bc1f	.trax_main.152
	add_s	$24, $f3, $f9
.trax_main.146:
	add_s	$24, $24, $f10
	add_s	$24, $24, $f14
	.loc	3 54 71
	neg_s	$8, $24
	.loc	3 44 21
	and_m	$25, $8, $f5
	lw	$f8, 168($sp)
	.loc	3 45 13
	c_olt_s	$25, $f8
	bc1f	.trax_main.148
	nop
.trax_main.147:
	lw	$f22, 148($sp)
	.loc	3 46 20
	j	.trax_main.151
	add_s	$26, $8, $f22
.trax_main.148:
	lw	$f7, 164($sp)
	.loc	3 47 13
	c_olt_s	$25, $f7
	bc1f	.trax_main.150.d
	mul_s	$f0, $25, $f4
.trax_main.149:
	lw	$f6, 160($sp)
	mul_s	$25, $8, $f6
	.loc	3 49 27
	and_m	$1, $25, $f5
	mul_s	$1, $1, $f4
	.loc	3 49 32
	add_s	$27, $25, $1
	lw	$f22, 152($sp)
	.loc	3 49 50
	j	.trax_main.151
	mul_s	$26, $27, $f22
.trax_main.150:
	mul_s	$f0, $25, $f4
.trax_main.150.d:
	.loc	3 51 20
	add_s	$26, $8, $f0
.trax_main.151:
	.loc	3 54 71
	neg_s	$f9, $26
	.loc	3 60 74
	j	.trax_main.153
	lw	$14, 44($sp)
.trax_main.152:
	.loc	4 22 93
	add_s	$f12, $f3, $f9
	add_s	$f12, $f12, $f10
	.loc	3 59 19
	add_s	$f9, $f12, $f14
	lw	$14, 44($sp)
.trax_main.153:
	lw	$14, 44($sp)
	.loc	3 85 93
	mul_s	$8, $9, $14
	.loc	3 60 18
	c_olt_s	$zero, $8
	bc1f	.trax_main.159
	add_s	$9, $10, $11
.trax_main.154:
	add_s	$9, $9, $12
	add_s	$f19, $9, $8
	.loc	3 44 21
	and_m	$8, $f19, $f5
	lw	$f8, 168($sp)
	.loc	3 45 13
	c_olt_s	$8, $f8
	bc1f	.trax_main.156
	nop
.trax_main.155:
	lw	$f22, 148($sp)
	add_s	$f17, $f19, $f22
	.loc	3 46 20
	j	.trax_main.167
	lw	$14, 264($sp)
.trax_main.156:
	lw	$f7, 164($sp)
	.loc	3 47 13
	c_olt_s	$8, $f7
	bc1f	.trax_main.158.d
	mul_s	$8, $8, $f4
.trax_main.157:
	lw	$f6, 160($sp)
	mul_s	$8, $f19, $f6
	.loc	3 49 27
	and_m	$9, $8, $f5
	mul_s	$9, $9, $f4
	.loc	3 49 32
	add_s	$8, $8, $9
	lw	$f22, 152($sp)
	mul_s	$f17, $8, $f22
	.loc	3 49 50
	j	.trax_main.167
	lw	$14, 264($sp)
.trax_main.158:
	mul_s	$8, $8, $f4
.trax_main.158.d:
	.loc	3 51 20
	add_s	$f17, $f19, $8
	j	.trax_main.167
	lw	$14, 264($sp)
.trax_main.159:
	.loc	3 60 51
	c_olt_s	$8, $zero
	bc1f	.trax_main.166
	add_s	$7, $10, $11
.trax_main.160:
	add_s	$7, $7, $12
	add_s	$7, $7, $8
	.loc	3 54 71
	neg_s	$26, $7
	.loc	3 44 21
	and_m	$f0, $26, $f5
	lw	$f8, 168($sp)
	.loc	3 45 13
	c_olt_s	$f0, $f8
	bc1f	.trax_main.162
	nop
.trax_main.161:
	lw	$f22, 148($sp)
	.loc	3 46 20
	j	.trax_main.165
	add_s	$8, $26, $f22
.trax_main.162:
	lw	$f7, 164($sp)
	.loc	3 47 13
	c_olt_s	$f0, $f7
	bc1f	.trax_main.164.d
	mul_s	$f10, $f0, $f4
.trax_main.163:
	lw	$f6, 160($sp)
	mul_s	$f0, $26, $f6
	.loc	3 49 27
	and_m	$f3, $f0, $f5
	mul_s	$f3, $f3, $f4
	.loc	3 49 32
	add_s	$f2, $f0, $f3
	lw	$f22, 152($sp)
	.loc	3 49 50
	j	.trax_main.165
	mul_s	$8, $f2, $f22
.trax_main.164:
	mul_s	$f10, $f0, $f4
.trax_main.164.d:
	.loc	3 51 20
	add_s	$8, $26, $f10
.trax_main.165:
	.loc	3 54 71
	neg_s	$f17, $8
	.loc	3 60 74
	j	.trax_main.167
	lw	$14, 264($sp)
.trax_main.166:
	.loc	4 22 104
	add_s	$9, $10, $11
	add_s	$9, $9, $12
	.loc	3 59 19
	add_s	$f17, $9, $8
	lw	$14, 264($sp)
.trax_main.167:
	.loc	4 23 82
	sub_s	$12, $14, $f1
	lw	$25, 260($sp)
	sw	$14, 264($sp)
	.loc	4 23 93
	sub_s	$13, $25, $f9
	.loc	4 27 73
	mul_s	$27, $12, $12
	.loc	4 27 85
	mul_s	$2, $13, $13
	lw	$f23, 256($sp)
	.loc	4 23 104
	sub_s	$15, $f23, $f17
	.loc	4 27 85
	add_s	$27, $27, $2
	.loc	4 27 97
	mul_s	$2, $15, $15
	add_s	$1, $27, $2
	FPINVSQRT	$24, $1
	.loc	10 58 18
	FPSQRT	$f23, $1
	.loc	4 25 78
	mul_s	$11, $12, $24
	.loc	4 25 87
	mul_s	$14, $13, $24
	lw	$f15, 36($sp)
	.loc	4 27 73
	mul_s	$2, $f15, $11
	lw	$9, 40($sp)
	.loc	4 27 85
	mul_s	$4, $9, $14
	.loc	4 25 96
	mul_s	$15, $15, $24
	.loc	4 27 85
	add_s	$1, $2, $4
	lw	$8, 44($sp)
	.loc	4 27 97
	mul_s	$3, $8, $15
	add_s	$4, $1, $3
	.loc	11 75 16
	c_ole_s	$4, $zero
	bc1f	.trax_main.169
	nop
.trax_main.168:
	lw	$4, 240($sp)
	lw	$f9, 128($sp)
	lw	$f10, 244($sp)
	lw	$f19, 228($sp)
	j	.trax_main.246
	lw	$f27, 224($sp)
.trax_main.169:
	.loc	7 94 22
	and_m	$9, $11, $f5
	.loc	7 94 43
	and_m	$12, $14, $f5
	.loc	7 95 18
	c_ole_s	$12, $9
	bc1f	.trax_main.174
	sw	$4, 48($sp)
.trax_main.171:
	.loc	7 94 64
	and_m	$f2, $15, $f5
	.loc	7 95 30
	c_ole_s	$f2, $9
	bc1f	.trax_main.174.d
	and_m	$f6, $15, $f5
.trax_main.172:
	j	.trax_main.175
	lw	$f30, 128($sp)
.trax_main.174:
	and_m	$f6, $15, $f5
.trax_main.174.d:
	c_ole_s	$f6, $12
	lw	$3, 220($sp)
	lw	$f22, 148($sp)
	move	$f30, $3
	movt	$f30, $f22, $fcc0
.trax_main.175:
	.loc	8 31 26
	sub_s	$f6, $f1, $f1
	.loc	8 31 48
	sub_s	$f8, $f9, $f9
	.loc	8 31 70
	sub_s	$f7, $f17, $f17
	.loc	8 31 48
	add_s	$f8, $f6, $f8
	.loc	8 31 92
	sub_s	$f6, $11, $11
	.loc	8 31 70
	add_s	$f8, $f8, $f7
	.loc	8 31 114
	sub_s	$f7, $14, $14
	.loc	8 31 92
	add_s	$f6, $f8, $f6
	.loc	8 31 136
	sub_s	$f8, $15, $15
	.loc	8 31 114
	add_s	$f6, $f6, $f7
	.loc	8 31 136
	add_s	$f6, $f6, $f8
	.loc	8 32 17
	c_eq_s	$f6, $zero
	bc1t	.trax_main.177.d
	.loc	8 32 48
	add_s	$f6, $9, $12
.trax_main.176:
	.loc	8 32 17
	j	.trax_main.178
	lw	$8, 128($sp)
.trax_main.177:
	.loc	8 32 48
	add_s	$f6, $9, $12
.trax_main.177.d:
	and_m	$f7, $15, $f5
	.loc	8 32 65
	add_s	$f6, $f6, $f7
	c_olt_s	$zero, $f6
	lw	$f22, 148($sp)
	move	$8, $f22
	movf	$8, $zero, $fcc0
.trax_main.178:
	c_ole_s	$zero, $f23
	lw	$f22, 148($sp)
	move	$f8, $f22
	movf	$f8, $zero, $fcc0
	lw	$f22, 128($sp)
	movz	$f8, $f22, $8
	.loc	9 79 34
	bnez	$f8, .trax_main.180.d
	FPINV	$12, $15
.trax_main.179:
	lw	$12, 128($sp)
	lw	$4, 240($sp)
	lw	$f9, 48($sp)
	lw	$f10, 244($sp)
	j	.trax_main.245
	lw	$f22, 128($sp)
.trax_main.180:
	FPINV	$12, $15
.trax_main.180.d:
	FPINV	$f14, $14
	FPINV	$3, $11
	c_olt_s	$12, $zero
	lw	$f22, 128($sp)
	lw	$f26, 92($sp)
	move	$21, $f22
	movt	$21, $f26, $fcc0
	c_olt_s	$f14, $zero
	move	$f21, $f22
	movt	$f21, $f26, $fcc0
	c_olt_s	$3, $zero
	move	$13, $f22
	movt	$13, $f26, $fcc0
	subu	$26, $f26, $13
	lw	$8, 248($sp)
	sw	$26, 232($sp)
	subu	$f12, $8, $f21
	sw	$f12, 236($sp)
	.loc	8 71 75
	addu	$6, $f18, $26
	lw	$8, 252($sp)
	subu	$f12, $8, $21
	lw	$10, 236($sp)
	.loc	8 72 79
	addu	$f6, $f18, $10
	.loc	8 71 75
	LOAD	$f0, $6, 0
	.loc	8 71 29
	addu	$9, $f18, $13
	.loc	8 73 79
	addu	$f15, $f18, $f12
	.loc	8 72 79
	LOAD	$f7, $f6, 0
	addu	$8, $f18, $f21
	.loc	8 71 29
	LOAD	$10, $9, 0
	.loc	8 73 79
	LOAD	$f15, $f15, 0
	addu	$24, $f18, $21
	.loc	8 72 34
	LOAD	$9, $8, 1
	.loc	8 73 34
	LOAD	$8, $24, 2
	.loc	8 71 81
	sub_s	$f10, $f0, $f1
	.loc	8 72 85
	sub_s	$f19, $f7, $f9
	.loc	8 71 35
	sub_s	$10, $10, $f1
	.loc	8 73 85
	sub_s	$25, $f15, $f17
	.loc	8 71 92
	mul_s	$f15, $f10, $3
	.loc	8 72 39
	sub_s	$9, $9, $f9
	.loc	8 72 96
	mul_s	$f19, $f19, $f14
	.loc	8 73 39
	sub_s	$8, $8, $f17
	.loc	8 71 46
	mul_s	$10, $10, $3
	.loc	8 73 96
	mul_s	$25, $25, $12
	mul_s	$27, $f15, $f16
	.loc	8 72 50
	mul_s	$9, $9, $f14
	mul_s	$f19, $f19, $f16
	.loc	8 73 50
	mul_s	$8, $8, $12
	FPMAX	$24, $10, $zero
	mul_s	$10, $25, $f16
	.loc	8 76 36
	FPMIN	$25, $27, $f23
	.loc	8 75 36
	FPMAX	$9, $9, $24
	.loc	8 76 36
	FPMIN	$24, $f19, $25
	.loc	8 75 36
	FPMAX	$8, $8, $9
	.loc	8 76 36
	FPMIN	$9, $10, $24
	.loc	8 87 12
	c_ole_s	$8, $9
	bc1t	.trax_main.182.d
	.loc	5 10 25
	c_ole_s	$5, $8
.trax_main.181:
	lw	$12, 128($sp)
	lw	$4, 240($sp)
	lw	$f9, 48($sp)
	lw	$f10, 244($sp)
	.loc	8 87 12
	j	.trax_main.245
	lw	$f22, 128($sp)
.trax_main.182:
	.loc	5 10 25
	c_ole_s	$5, $8
.trax_main.182.d:
	bc1f	.trax_main.184.d
	xori	$8, $f30, 1
.trax_main.183:
	lw	$12, 128($sp)
	lw	$4, 240($sp)
	lw	$f9, 48($sp)
	lw	$f10, 244($sp)
	j	.trax_main.245
	lw	$f22, 128($sp)
.trax_main.184:
	xori	$8, $f30, 1
.trax_main.184.d:
	addiu	$f11, $f30, 1
	xori	$9, $f30, 2
	move	$f10, $15
	movz	$f10, $14, $8
	lw	$f22, 128($sp)
	movz	$f11, $f22, $9
	movz	$f10, $11, $f30
	addiu	$8, $f11, 1
	xori	$9, $f11, 2
	movz	$8, $f22, $9
	c_olt_s	$f10, $zero
	move	$10, $8
	movt	$10, $f11, $fcc0
	movt	$f11, $8, $fcc0
	xori	$9, $f11, 1
	xori	$24, $10, 1
	move	$8, $15
	movz	$8, $14, $9
	movz	$15, $14, $24
	movz	$8, $11, $f11
	movz	$15, $11, $10
	.loc	10 48 16
	div_s	$22, $8, $f10
	div_s	$f28, $15, $f10
	FPINV	$11, $f10
	xori	$8, $f11, 1
	xori	$9, $f30, 1
	xori	$14, $10, 1
	move	$27, $f17
	movz	$27, $f9, $8
	move	$2, $f17
	movz	$2, $f9, $9
	move	$6, $f17
	movz	$6, $f9, $14
	movz	$27, $f1, $f11
	movz	$2, $f1, $f30
	movz	$6, $f1, $10
	.loc	9 89 39
	addiu	$7, $sp, 872
	lw	$15, 128($sp)
	lw	$f7, 128($sp)
.trax_main.185:
	sll	$8, $f7, 3
	.loc	9 82 30
	addu	$8, $f18, $8
	.loc	9 83 27
	LOAD	$1, $8, 6
	.loc	9 85 21
	bgez	$1, .trax_main.197
	nop
.trax_main.186:
	LOAD	$14, $8, 7
	sll	$8, $14, 3
	.loc	9 86 51
	addu	$f15, $f18, $8
	lw	$26, 232($sp)
	.loc	8 71 75
	addu	$f10, $f15, $26
	lw	$f0, 236($sp)
	.loc	8 72 79
	addu	$f19, $f15, $f0
	.loc	8 71 75
	LOAD	$8, $f10, 0
	.loc	8 71 29
	addu	$9, $f15, $13
	.loc	8 73 79
	addu	$25, $f15, $f12
	.loc	8 72 79
	LOAD	$f2, $f19, 0
	addu	$1, $f15, $f21
	.loc	8 71 29
	LOAD	$f6, $9, 0
	.loc	8 73 79
	LOAD	$f7, $25, 0
	addu	$4, $f15, $21
	.loc	8 72 34
	LOAD	$f3, $1, 1
	.loc	8 73 34
	LOAD	$f0, $4, 2
	.loc	8 71 81
	sub_s	$26, $8, $f1
	.loc	8 72 85
	sub_s	$24, $f2, $f9
	.loc	8 71 35
	sub_s	$8, $f6, $f1
	.loc	8 73 85
	sub_s	$f6, $f7, $f17
	.loc	8 71 92
	mul_s	$f8, $26, $3
	.loc	8 72 39
	sub_s	$f2, $f3, $f9
	.loc	8 72 96
	mul_s	$f7, $24, $f14
	.loc	8 73 39
	sub_s	$f0, $f0, $f17
	.loc	8 71 46
	mul_s	$f3, $8, $3
	.loc	8 73 96
	mul_s	$8, $f6, $12
	mul_s	$f6, $f8, $f16
	.loc	8 72 50
	mul_s	$f2, $f2, $f14
	mul_s	$f7, $f7, $f16
	.loc	8 73 50
	mul_s	$f0, $f0, $12
	FPMAX	$24, $f3, $zero
	mul_s	$8, $8, $f16
	.loc	8 76 36
	FPMIN	$f3, $f6, $f23
	.loc	8 75 36
	FPMAX	$26, $f2, $24
	.loc	8 76 36
	FPMIN	$24, $f7, $f3
	.loc	8 75 36
	FPMAX	$f0, $f0, $26
	.loc	8 76 36
	FPMIN	$8, $8, $24
	c_ole_s	$f0, $8
	movf	$f0, $5, $fcc0
	.loc	9 88 17
	c_olt_s	$f0, $5
	bc1f	.trax_main.191.d
	.loc	9 93 17
	c_olt_s	$f0, $5
.trax_main.188:
	.loc	8 71 75
	LOAD	$f8, $f10, 8
	.loc	8 72 79
	LOAD	$f6, $f19, 8
	.loc	8 71 29
	LOAD	$f3, $9, 8
	.loc	8 73 79
	LOAD	$f7, $25, 8
	.loc	8 72 34
	LOAD	$f2, $1, 9
	.loc	8 73 34
	LOAD	$8, $4, 10
	.loc	8 71 81
	sub_s	$26, $f8, $f1
	.loc	8 72 85
	sub_s	$24, $f6, $f9
	.loc	8 71 35
	sub_s	$f6, $f3, $f1
	.loc	8 73 85
	sub_s	$f7, $f7, $f17
	.loc	8 71 92
	mul_s	$f15, $26, $3
	.loc	8 72 39
	sub_s	$f3, $f2, $f9
	.loc	8 72 96
	mul_s	$f8, $24, $f14
	.loc	8 73 39
	sub_s	$f2, $8, $f17
	.loc	8 71 46
	mul_s	$f6, $f6, $3
	.loc	8 73 96
	mul_s	$8, $f7, $12
	mul_s	$f7, $f15, $f16
	.loc	8 72 50
	mul_s	$f3, $f3, $f14
	mul_s	$f8, $f8, $f16
	.loc	8 73 50
	mul_s	$f2, $f2, $12
	FPMAX	$24, $f6, $zero
	mul_s	$8, $8, $f16
	.loc	8 76 36
	FPMIN	$f6, $f7, $f23
	.loc	8 75 36
	FPMAX	$26, $f3, $24
	.loc	8 76 36
	FPMIN	$f3, $f8, $f6
	.loc	8 75 36
	FPMAX	$24, $f2, $26
	.loc	8 76 36
	FPMIN	$8, $8, $f3
	c_ole_s	$24, $8
	movf	$24, $5, $fcc0
	.loc	9 88 23
	c_olt_s	$24, $5
	bc1f	.trax_main.191
	addiu	$8, $14, 1
.trax_main.190:
	sll	$9, $15, 2
	.loc	9 89 23
	addu	$9, $7, $9
	sw	$8, 0($9)
	addiu	$15, $15, 1
	.loc	9 90 24
	j	.trax_main.185
	move	$f7, $14
.trax_main.191:
	.loc	9 93 17
	c_olt_s	$f0, $5
.trax_main.191.d:
	bc1t	.trax_main.196.d
	addiu	$f7, $14, 1
.trax_main.193:
	LOAD	$f3, $f10, 8
	LOAD	$f2, $f19, 8
	LOAD	$8, $9, 8
	LOAD	$9, $25, 8
	LOAD	$1, $1, 9
	LOAD	$25, $4, 10
	sub_s	$26, $f3, $f1
	sub_s	$24, $f2, $f9
	sub_s	$f2, $8, $f1
	sub_s	$8, $9, $f17
	mul_s	$f3, $26, $3
	sub_s	$1, $1, $f9
	mul_s	$9, $24, $f14
	sub_s	$4, $25, $f17
	mul_s	$25, $f2, $3
	mul_s	$8, $8, $12
	mul_s	$f2, $f3, $f16
	mul_s	$1, $1, $f14
	mul_s	$9, $9, $f16
	mul_s	$4, $4, $12
	FPMAX	$f3, $25, $zero
	mul_s	$8, $8, $f16
	FPMIN	$24, $f2, $f23
	FPMAX	$f2, $1, $f3
	FPMIN	$24, $9, $24
	FPMAX	$9, $4, $f2
	FPMIN	$8, $8, $24
	c_ole_s	$9, $8
	movf	$9, $5, $fcc0
	.loc	9 93 23
	c_olt_s	$9, $5
	bc1t	.trax_main.196.d
	addiu	$f7, $14, 1
.trax_main.195:
	lw	$4, 240($sp)
	j	.trax_main.242
	lw	$f10, 244($sp)
.trax_main.196:
	addiu	$f7, $14, 1
.trax_main.196.d:
	c_olt_s	$f0, $5
	.loc	9 94 24
	j	.trax_main.185
	movt	$f7, $14, $fcc0
.trax_main.197:
	.loc	9 98 33
	blez	$1, .trax_main.199
	.loc	9 84 27
	LOAD	$f31, $8, 7
.trax_main.198:
	.loc	9 98 33
	j	.trax_main.200
	lw	$f3, 128($sp)
.trax_main.199:
	lw	$4, 240($sp)
	j	.trax_main.242
	lw	$f10, 244($sp)
.trax_main.200:
	.loc	7 184 34
	addu	$25, $f31, $10
	.loc	7 184 50
	addu	$8, $f31, $f30
	.loc	7 184 18
	addu	$4, $f31, $f11
	.loc	7 187 43
	LOAD	$f0, $25, 6
	.loc	7 185 43
	LOAD	$9, $25, 0
	.loc	7 186 63
	LOAD	$f19, $8, 3
	.loc	7 185 63
	LOAD	$14, $8, 0
	.loc	7 187 63
	LOAD	$8, $8, 6
	.loc	7 186 43
	LOAD	$f15, $25, 3
	.loc	7 186 23
	LOAD	$f10, $4, 3
	.loc	7 185 23
	LOAD	$25, $4, 0
	.loc	7 187 23
	LOAD	$4, $4, 6
	.loc	7 191 54
	sub_s	$f6, $f0, $9
	.loc	7 191 102
	sub_s	$f2, $f19, $14
	.loc	7 191 65
	sub_s	$f26, $8, $14
	.loc	7 191 91
	sub_s	$f7, $f15, $9
	.loc	7 191 80
	sub_s	$f8, $f10, $25
	.loc	7 191 43
	sub_s	$f20, $4, $25
	.loc	4 31 21
	mul_s	$24, $f6, $f2
	.loc	4 31 33
	mul_s	$26, $f26, $f7
	.loc	4 31 44
	mul_s	$f29, $f26, $f8
	.loc	4 31 56
	mul_s	$f2, $f20, $f2
	.loc	4 31 33
	sub_s	$24, $24, $26
	.loc	4 31 56
	sub_s	$26, $f29, $f2
	.loc	4 31 67
	mul_s	$f2, $f20, $f7
	.loc	4 31 79
	mul_s	$f6, $f6, $f8
	.loc	4 27 73
	mul_s	$24, $24, $24
	.loc	4 27 85
	mul_s	$26, $26, $26
	.loc	4 31 79
	sub_s	$f2, $f2, $f6
	.loc	4 27 85
	add_s	$24, $24, $26
	.loc	4 27 97
	mul_s	$26, $f2, $f2
	add_s	$24, $24, $26
	.loc	7 192 29
	c_eq_s	$24, $zero
	bc1f	.trax_main.202.d
	.loc	7 197 58
	sub_s	$f26, $8, $2
.trax_main.201:
	lw	$4, 240($sp)
	.loc	7 192 29
	j	.trax_main.239
	lw	$f10, 244($sp)
.trax_main.202:
	.loc	7 197 58
	sub_s	$f26, $8, $2
.trax_main.202.d:
	.loc	7 196 58
	sub_s	$f27, $f19, $2
	.loc	7 197 22
	sub_s	$8, $4, $27
	.loc	7 200 29
	mul_s	$4, $22, $f26
	.loc	7 196 40
	sub_s	$f2, $f15, $6
	.loc	7 199 51
	mul_s	$f6, $f28, $f27
	.loc	7 197 40
	sub_s	$f0, $f0, $6
	.loc	7 200 51
	mul_s	$f7, $f28, $f26
	.loc	7 196 22
	sub_s	$f8, $f10, $27
	.loc	7 199 29
	mul_s	$24, $22, $f27
	.loc	7 200 29
	sub_s	$f10, $8, $4
	.loc	7 199 51
	sub_s	$f20, $f2, $f6
	.loc	7 200 51
	sub_s	$4, $f0, $f7
	.loc	7 199 29
	sub_s	$f19, $f8, $24
	.loc	7 143 19
	mul_s	$f0, $f10, $f20
	.loc	7 143 27
	mul_s	$8, $4, $f19
	sub_s	$16, $f0, $8
	.loc	7 144 23
	c_eq_s	$16, $zero
	bc1f	.trax_main.205
	.loc	7 133 26
	mul_s	$f2, $f13, $f10
.trax_main.204:
	.loc	7 133 44
	mul_s	$f6, $f13, $f20
	.loc	7 133 26
	mul_s	$f7, $f13, $4
	.loc	7 133 44
	mul_s	$f8, $f13, $f19
	.loc	7 134 27
	sub_s	$24, $f2, $f10
	.loc	7 134 47
	sub_s	$26, $f6, $f20
	.loc	7 134 27
	sub_s	$f25, $f7, $4
	.loc	7 134 47
	sub_s	$16, $f8, $f19
	.loc	7 134 27
	sub_s	$f15, $f2, $24
	.loc	7 134 47
	sub_s	$f22, $f6, $26
	.loc	7 134 27
	sub_s	$f29, $f7, $f25
	.loc	7 134 47
	sub_s	$f7, $f8, $16
	.loc	7 135 20
	sub_s	$f8, $f10, $f15
	.loc	7 136 34
	mul_s	$24, $f15, $f22
	.loc	7 135 20
	sub_s	$16, $4, $f29
	.loc	7 136 34
	mul_s	$f25, $f29, $f7
	.loc	7 135 33
	sub_s	$f6, $f20, $f22
	.loc	7 136 34
	sub_s	$f2, $f0, $24
	.loc	7 136 45
	mul_s	$24, $f8, $f22
	.loc	7 135 33
	sub_s	$f0, $f19, $f7
	.loc	7 136 34
	sub_s	$8, $8, $f25
	.loc	7 136 45
	mul_s	$26, $16, $f7
	sub_s	$f2, $f2, $24
	.loc	7 136 56
	mul_s	$24, $f15, $f6
	.loc	7 136 45
	sub_s	$8, $8, $26
	.loc	7 136 56
	mul_s	$f7, $f29, $f0
	.loc	7 136 17
	mul_s	$26, $f8, $f6
	.loc	7 136 56
	sub_s	$f2, $f2, $24
	.loc	7 136 17
	mul_s	$24, $16, $f0
	.loc	7 136 56
	sub_s	$8, $8, $f7
	sub_s	$26, $26, $f2
	sub_s	$8, $24, $8
	.loc	7 145 60
	sub_s	$16, $26, $8
.trax_main.205:
	.loc	7 195 58
	sub_s	$f0, $14, $2
	.loc	7 195 22
	sub_s	$8, $25, $27
	.loc	7 198 29
	mul_s	$14, $22, $f0
	.loc	7 195 40
	sub_s	$9, $9, $6
	.loc	7 198 51
	mul_s	$24, $f28, $f0
	.loc	7 198 29
	sub_s	$f29, $8, $14
	.loc	7 198 51
	sub_s	$25, $9, $24
	.loc	7 143 19
	mul_s	$8, $f29, $4
	.loc	7 143 27
	mul_s	$f15, $25, $f10
	sub_s	$14, $8, $f15
	.loc	7 144 23
	c_eq_s	$14, $zero
	bc1f	.trax_main.208
	.loc	7 133 26
	mul_s	$9, $f13, $f29
.trax_main.207:
	mul_s	$14, $f13, $4
	mul_s	$f2, $f13, $25
	mul_s	$f6, $f13, $f10
	.loc	7 134 27
	sub_s	$24, $9, $f29
	sub_s	$26, $14, $4
	sub_s	$f7, $f2, $25
	sub_s	$f8, $f6, $f10
	sub_s	$9, $9, $24
	sub_s	$f25, $14, $26
	sub_s	$14, $f2, $f7
	sub_s	$f22, $f6, $f8
	.loc	7 135 20
	sub_s	$f8, $f29, $9
	.loc	7 136 34
	mul_s	$26, $9, $f25
	.loc	7 135 20
	sub_s	$f7, $25, $14
	.loc	7 136 34
	mul_s	$24, $14, $f22
	sub_s	$f6, $4, $f25
	sub_s	$f2, $8, $26
	.loc	7 136 45
	mul_s	$26, $f8, $f25
	sub_s	$8, $f10, $f22
	.loc	7 136 34
	sub_s	$f15, $f15, $24
	.loc	7 136 45
	mul_s	$f22, $f7, $f22
	sub_s	$f2, $f2, $26
	.loc	7 136 56
	mul_s	$24, $9, $f6
	.loc	7 136 45
	sub_s	$9, $f15, $f22
	.loc	7 136 56
	mul_s	$26, $14, $8
	.loc	7 136 17
	mul_s	$14, $f8, $f6
	.loc	7 136 56
	sub_s	$24, $f2, $24
	.loc	7 136 17
	mul_s	$8, $f7, $8
	.loc	7 136 56
	sub_s	$9, $9, $26
	sub_s	$14, $14, $24
	sub_s	$8, $8, $9
	.loc	7 145 60
	sub_s	$14, $14, $8
.trax_main.208:
	.loc	7 143 19
	mul_s	$f15, $f19, $25
	.loc	7 143 27
	mul_s	$8, $f20, $f29
	sub_s	$9, $f15, $8
	.loc	7 144 23
	c_eq_s	$9, $zero
	bc1f	.trax_main.211.d
	.loc	7 204 14
	c_olt_s	$16, $zero
.trax_main.210:
	mul_s	$9, $f13, $f19
	mul_s	$f2, $f13, $25
	mul_s	$f6, $f13, $f20
	mul_s	$f7, $f13, $f29
	sub_s	$24, $9, $f19
	sub_s	$26, $f2, $25
	sub_s	$f8, $f6, $f20
	sub_s	$f22, $f7, $f29
	sub_s	$9, $9, $24
	sub_s	$f2, $f2, $26
	sub_s	$f8, $f6, $f8
	sub_s	$f25, $f7, $f22
	sub_s	$f7, $f19, $9
	.loc	7 136 34
	mul_s	$24, $9, $f2
	sub_s	$f6, $f20, $f8
	mul_s	$26, $f8, $f25
	sub_s	$f22, $25, $f2
	sub_s	$24, $f15, $24
	.loc	7 136 45
	mul_s	$f15, $f7, $f2
	sub_s	$f2, $f29, $f25
	.loc	7 136 34
	sub_s	$8, $8, $26
	.loc	7 136 45
	mul_s	$f25, $f6, $f25
	sub_s	$24, $24, $f15
	.loc	7 136 56
	mul_s	$26, $9, $f22
	.loc	7 136 45
	sub_s	$8, $8, $f25
	.loc	7 136 56
	mul_s	$9, $f8, $f2
	.loc	7 136 17
	mul_s	$f7, $f7, $f22
	.loc	7 136 56
	sub_s	$f8, $24, $26
	.loc	7 136 17
	mul_s	$24, $f6, $f2
	.loc	7 136 56
	sub_s	$8, $8, $9
	sub_s	$9, $f7, $f8
	sub_s	$8, $24, $8
	.loc	7 145 60
	sub_s	$9, $9, $8
.trax_main.211:
	.loc	7 204 14
	c_olt_s	$16, $zero
.trax_main.211.d:
	bc1t	.trax_main.218
	.loc	7 204 26
	c_olt_s	$14, $zero
.trax_main.213:
	bc1t	.trax_main.218
	.loc	7 204 38
	c_olt_s	$9, $zero
.trax_main.215:
	bc1f	.trax_main.225.d
	.loc	7 206 21
	add_s	$f2, $16, $14
.trax_main.218:
	.loc	7 204 52
	c_olt_s	$zero, $16
	bc1f	.trax_main.220.d
	.loc	7 204 64
	c_olt_s	$zero, $14
.trax_main.219:
	lw	$4, 240($sp)
	.loc	7 204 52
	j	.trax_main.239
	lw	$f10, 244($sp)
.trax_main.220:
	.loc	7 204 64
	c_olt_s	$zero, $14
.trax_main.220.d:
	bc1f	.trax_main.222.d
	.loc	7 204 76
	c_olt_s	$zero, $9
.trax_main.221:
	lw	$4, 240($sp)
	.loc	7 204 64
	j	.trax_main.239
	lw	$f10, 244($sp)
.trax_main.222:
	.loc	7 204 76
	c_olt_s	$zero, $9
.trax_main.222.d:
	bc1f	.trax_main.225.d
	.loc	7 206 21
	add_s	$f2, $16, $14
.trax_main.223:
	lw	$4, 240($sp)
	.loc	7 204 76
	j	.trax_main.239
	lw	$f10, 244($sp)
.trax_main.225:
	.loc	7 206 21
	add_s	$f2, $16, $14
.trax_main.225.d:
	.loc	7 206 25
	add_s	$f15, $f2, $9
	.loc	7 207 17
	and_m	$f2, $f15, $f5
	.loc	7 207 24
	c_olt_s	$zero, $f2
	bc1t	.trax_main.227.d
	.loc	7 211 22
	c_olt_s	$f15, $zero
.trax_main.226:
	lw	$4, 240($sp)
	.loc	7 207 24
	j	.trax_main.239
	lw	$f10, 244($sp)
.trax_main.227:
	.loc	7 211 22
	c_olt_s	$f15, $zero
.trax_main.227.d:
	bc1f	.trax_main.229
	mul_s	$24, $11, $f0
.trax_main.228:
	mul_s	$26, $11, $f27
	mul_s	$24, $16, $24
	mul_s	$26, $14, $26
	mul_s	$f2, $11, $f26
	add_s	$24, $24, $26
	mul_s	$26, $9, $f2
	add_s	$24, $24, $26
	.loc	7 211 30
	j	.trax_main.230
	neg_s	$8, $24
.trax_main.229:
	.loc	7 209 24
	mul_s	$f6, $11, $f0
	.loc	7 209 41
	mul_s	$f7, $11, $f27
	.loc	7 210 26
	mul_s	$f6, $16, $f6
	.loc	7 210 35
	mul_s	$f7, $14, $f7
	.loc	7 209 58
	mul_s	$f8, $11, $f26
	.loc	7 210 35
	add_s	$f6, $f6, $f7
	.loc	7 210 44
	mul_s	$f7, $9, $f8
	add_s	$8, $f6, $f7
.trax_main.230:
	.loc	7 212 30
	neg_s	$f2, $f15
	c_olt_s	$f15, $zero
	movf	$f2, $f15, $fcc0
	mul_s	$f6, $zero, $f2
	.loc	7 213 23
	c_olt_s	$f6, $8
	bc1t	.trax_main.232.d
	.loc	7 213 42
	mul_s	$f2, $f23, $f2
.trax_main.231:
	lw	$4, 240($sp)
	.loc	7 213 23
	j	.trax_main.239
	lw	$f10, 244($sp)
.trax_main.232:
	.loc	7 213 42
	mul_s	$f2, $f23, $f2
.trax_main.232.d:
	c_ole_s	$8, $f2
	bc1t	.trax_main.234.d
	mul_s	$8, $11, $f0
.trax_main.233:
	lw	$4, 240($sp)
	j	.trax_main.239
	lw	$f10, 244($sp)
.trax_main.234:
	mul_s	$8, $11, $f0
.trax_main.234.d:
	mul_s	$f27, $11, $f27
	mul_s	$f0, $11, $f26
	.loc	7 219 38
	and_m	$24, $8, $f5
	.loc	7 219 49
	and_m	$f2, $f27, $f5
	.loc	7 221 38
	and_m	$26, $25, $f5
	.loc	7 221 49
	and_m	$f6, $f20, $f5
	.loc	7 219 49
	FPMAX	$25, $24, $f2
	.loc	7 219 61
	and_m	$f2, $f0, $f5
	.loc	7 221 49
	FPMAX	$24, $26, $f6
	.loc	7 221 61
	and_m	$26, $4, $f5
	.loc	7 219 61
	FPMAX	$25, $25, $f2
	.loc	7 220 38
	and_m	$f2, $f29, $f5
	.loc	7 220 49
	and_m	$f6, $f19, $f5
	.loc	7 221 61
	FPMAX	$4, $24, $26
	.loc	7 220 49
	FPMAX	$26, $f2, $f6
	.loc	7 220 61
	and_m	$f2, $f10, $f5
	.loc	7 224 49
	add_s	$f6, $4, $25
	.loc	7 220 61
	FPMAX	$f2, $26, $f2
	lw	$f10, 244($sp)
	mul_s	$24, $f10, $f2
	mul_s	$26, $18, $f6
	.loc	7 223 49
	add_s	$f6, $f2, $25
	FPINV	$f15, $f15
	.loc	7 225 56
	mul_s	$24, $24, $4
	.loc	7 225 75
	mul_s	$26, $26, $f2
	mul_s	$f6, $18, $f6
	add_s	$f2, $24, $26
	.loc	7 225 94
	mul_s	$24, $f6, $4
	.loc	7 226 37
	and_m	$26, $16, $f5
	.loc	7 226 47
	and_m	$4, $14, $f5
	FPMAX	$26, $26, $4
	.loc	7 226 58
	and_m	$4, $9, $f5
	.loc	7 225 94
	add_s	$24, $f2, $24
	.loc	7 226 58
	FPMAX	$4, $26, $4
	mul_s	$f19, $17, $4
	lw	$26, 140($sp)
	mul_s	$26, $26, $24
	.loc	7 227 55
	mul_s	$24, $f19, $25
	.loc	7 227 74
	mul_s	$26, $26, $25
	mul_s	$25, $17, $25
	mul_s	$8, $16, $8
	mul_s	$f2, $14, $f27
	add_s	$14, $24, $26
	.loc	7 227 93
	mul_s	$24, $25, $4
	add_s	$8, $8, $f2
	mul_s	$9, $9, $f0
	add_s	$24, $14, $24
	add_s	$8, $8, $9
	lw	$4, 240($sp)
	mul_s	$14, $4, $24
	.loc	7 227 108
	and_m	$25, $f15, $f5
	.loc	7 216 26
	mul_s	$24, $8, $f15
	.loc	7 227 108
	mul_s	$25, $14, $25
	.loc	7 228 19
	c_olt_s	$25, $24
	bc1f	.trax_main.239
	.loc	5 10 25
	c_olt_s	$24, $5
.trax_main.236:
	bc1f	.trax_main.239.d
	addiu	$f3, $f3, 1
.trax_main.237:
	lw	$12, 148($sp)
	lw	$f9, 48($sp)
	j	.trax_main.245
	lw	$f22, 128($sp)
.trax_main.239:
	addiu	$f3, $f3, 1
.trax_main.239.d:
	.loc	9 98 33
	beq	$f3, $1, .trax_main.242
	addiu	$f31, $f31, 11
.trax_main.240:
	sw	$4, 240($sp)
	j	.trax_main.200
	sw	$f10, 244($sp)
.trax_main.242:
	.loc	9 103 19
	bnez	$15, .trax_main.244.d
	sll	$1, $15, 2
.trax_main.243:
	lw	$12, 128($sp)
	lw	$f9, 48($sp)
	j	.trax_main.245
	lw	$f22, 128($sp)
.trax_main.244:
	sll	$1, $15, 2
.trax_main.244.d:
	addu	$1, $7, $1
	.loc	9 105 22
	lw	$f7, -4($1)
	addiu	$15, $15, -1
	sw	$4, 240($sp)
	j	.trax_main.185
	sw	$f10, 244($sp)
.trax_main.245:
	lw	$f22, 128($sp)
	movn	$f9, $f22, $12
	lw	$f19, 228($sp)
	lw	$f27, 224($sp)
.trax_main.246:
	lw	$f19, 228($sp)
	lw	$f27, 224($sp)
	.loc	7 95 18
	c_ole_s	$f27, $f19
	bc1f	.trax_main.251
	and_m	$8, $f24, $f5
.trax_main.248:
	lw	$f19, 228($sp)
	.loc	7 95 30
	c_ole_s	$8, $f19
	bc1f	.trax_main.251.d
	and_m	$8, $f24, $f5
.trax_main.249:
	j	.trax_main.252
	lw	$6, 128($sp)
.trax_main.251:
	and_m	$8, $f24, $f5
.trax_main.251.d:
	lw	$f27, 224($sp)
	c_ole_s	$8, $f27
	lw	$3, 220($sp)
	lw	$f22, 148($sp)
	move	$6, $3
	movt	$6, $f22, $fcc0
.trax_main.252:
	xori	$8, $6, 1
	addiu	$f6, $6, 1
	xori	$9, $6, 2
	lw	$f2, 16($sp)
	move	$10, $f24
	movz	$10, $f2, $8
	lw	$f22, 128($sp)
	movz	$f6, $f22, $9
	lw	$f25, 12($sp)
	movz	$10, $f25, $6
	addiu	$f11, $f6, 1
	xori	$8, $f6, 2
	movz	$f11, $f22, $8
	c_olt_s	$10, $zero
	move	$8, $f6
	movt	$8, $f11, $fcc0
	movt	$f11, $f6, $fcc0
	xori	$11, $8, 1
	xori	$f14, $f11, 1
	move	$9, $f24
	movz	$9, $f2, $11
	movz	$f24, $f2, $f14
	movz	$9, $f25, $8
	movz	$f24, $f25, $f11
	.loc	10 48 16
	div_s	$11, $9, $10
	div_s	$9, $f24, $10
	.loc	7 184 50
	addu	$13, $23, $6
	.loc	7 187 63
	LOAD	$15, $13, 6
	.loc	7 186 63
	LOAD	$f19, $13, 3
	.loc	7 184 18
	addu	$24, $23, $8
	xori	$12, $6, 1
	.loc	7 184 34
	addu	$27, $23, $f11
	.loc	7 187 23
	LOAD	$25, $24, 6
	move	$2, $20
	movz	$2, $fp, $12
	.loc	7 186 43
	LOAD	$26, $27, 3
	.loc	7 187 43
	LOAD	$14, $27, 6
	.loc	7 186 23
	LOAD	$12, $24, 3
	xori	$1, $8, 1
	movz	$2, $19, $6
	xori	$6, $f11, 1
	move	$3, $20
	movz	$3, $fp, $1
	.loc	7 197 58
	sub_s	$15, $15, $2
	movz	$20, $fp, $6
	.loc	7 196 58
	sub_s	$1, $f19, $2
	movz	$3, $19, $8
	movz	$20, $19, $f11
	.loc	7 197 22
	sub_s	$25, $25, $3
	.loc	7 200 29
	mul_s	$6, $11, $15
	.loc	7 196 40
	sub_s	$8, $26, $20
	.loc	7 199 51
	mul_s	$26, $9, $1
	.loc	7 197 40
	sub_s	$14, $14, $20
	.loc	7 200 51
	mul_s	$7, $9, $15
	.loc	7 196 22
	sub_s	$f0, $12, $3
	.loc	7 199 29
	mul_s	$f1, $11, $1
	.loc	7 200 29
	sub_s	$12, $25, $6
	.loc	7 199 51
	sub_s	$25, $8, $26
	.loc	7 200 51
	sub_s	$14, $14, $7
	.loc	7 199 29
	sub_s	$f11, $f0, $f1
	.loc	7 143 19
	mul_s	$8, $12, $25
	.loc	7 143 27
	mul_s	$f19, $14, $f11
	sub_s	$26, $8, $f19
	.loc	7 144 23
	c_eq_s	$26, $zero
	bc1f	.trax_main.255
	nop
.trax_main.254:
	.loc	7 133 26
	mul_s	$26, $f13, $12
	.loc	7 133 44
	mul_s	$6, $f13, $25
	.loc	7 133 26
	mul_s	$7, $f13, $14
	.loc	7 133 44
	mul_s	$f0, $f13, $f11
	.loc	7 134 27
	sub_s	$f1, $26, $12
	.loc	7 134 47
	sub_s	$f2, $6, $25
	.loc	7 134 27
	sub_s	$f3, $7, $14
	.loc	7 134 47
	sub_s	$f6, $f0, $f11
	.loc	7 134 27
	sub_s	$26, $26, $f1
	.loc	7 134 47
	sub_s	$f2, $6, $f2
	.loc	7 134 27
	sub_s	$6, $7, $f3
	.loc	7 134 47
	sub_s	$f3, $f0, $f6
	.loc	7 135 20
	sub_s	$7, $12, $26
	.loc	7 136 34
	mul_s	$f6, $26, $f2
	.loc	7 135 20
	sub_s	$f0, $14, $6
	.loc	7 136 34
	mul_s	$f7, $6, $f3
	.loc	7 135 33
	sub_s	$f1, $25, $f2
	.loc	7 136 34
	sub_s	$f6, $8, $f6
	.loc	7 136 45
	mul_s	$f2, $7, $f2
	.loc	7 135 33
	sub_s	$8, $f11, $f3
	.loc	7 136 34
	sub_s	$f7, $f19, $f7
	.loc	7 136 45
	mul_s	$f8, $f0, $f3
	sub_s	$f2, $f6, $f2
	.loc	7 136 56
	mul_s	$f3, $26, $f1
	.loc	7 136 45
	sub_s	$26, $f7, $f8
	.loc	7 136 56
	mul_s	$f6, $6, $8
	.loc	7 136 17
	mul_s	$6, $7, $f1
	.loc	7 136 56
	sub_s	$7, $f2, $f3
	.loc	7 136 17
	mul_s	$8, $f0, $8
	.loc	7 136 56
	sub_s	$26, $26, $f6
	sub_s	$6, $6, $7
	sub_s	$8, $8, $26
	.loc	7 145 60
	sub_s	$26, $6, $8
.trax_main.255:
	.loc	7 185 63
	LOAD	$6, $13, 0
	.loc	7 185 23
	LOAD	$8, $24, 0
	.loc	7 185 43
	LOAD	$13, $27, 0
	.loc	7 195 58
	sub_s	$24, $6, $2
	.loc	7 195 22
	sub_s	$8, $8, $3
	.loc	7 198 29
	mul_s	$11, $11, $24
	.loc	7 195 40
	sub_s	$13, $13, $20
	.loc	7 198 51
	mul_s	$27, $9, $24
	.loc	7 198 29
	sub_s	$9, $8, $11
	.loc	7 198 51
	sub_s	$2, $13, $27
	.loc	7 143 19
	mul_s	$8, $9, $14
	.loc	7 143 27
	mul_s	$f15, $2, $12
	sub_s	$11, $8, $f15
	.loc	7 144 23
	c_eq_s	$11, $zero
	bc1f	.trax_main.258
	nop
.trax_main.257:
	.loc	7 133 26
	mul_s	$11, $f13, $9
	mul_s	$13, $f13, $14
	mul_s	$27, $f13, $2
	mul_s	$3, $f13, $12
	.loc	7 134 27
	sub_s	$6, $11, $9
	sub_s	$7, $13, $14
	sub_s	$f0, $27, $2
	sub_s	$f1, $3, $12
	sub_s	$11, $11, $6
	sub_s	$7, $13, $7
	sub_s	$13, $27, $f0
	sub_s	$6, $3, $f1
	.loc	7 135 20
	sub_s	$27, $9, $11
	.loc	7 136 34
	mul_s	$f0, $11, $7
	.loc	7 135 20
	sub_s	$3, $2, $13
	.loc	7 136 34
	mul_s	$f1, $13, $6
	sub_s	$14, $14, $7
	sub_s	$f0, $8, $f0
	.loc	7 136 45
	mul_s	$7, $27, $7
	sub_s	$8, $12, $6
	.loc	7 136 34
	sub_s	$12, $f15, $f1
	.loc	7 136 45
	mul_s	$f1, $3, $6
	sub_s	$6, $f0, $7
	.loc	7 136 56
	mul_s	$7, $11, $14
	.loc	7 136 45
	sub_s	$11, $12, $f1
	.loc	7 136 56
	mul_s	$12, $13, $8
	.loc	7 136 17
	mul_s	$27, $27, $14
	.loc	7 136 56
	sub_s	$6, $6, $7
	.loc	7 136 17
	mul_s	$8, $3, $8
	.loc	7 136 56
	sub_s	$11, $11, $12
	sub_s	$12, $27, $6
	sub_s	$8, $8, $11
	.loc	7 145 60
	sub_s	$11, $12, $8
.trax_main.258:
	.loc	7 143 19
	mul_s	$8, $f11, $2
	.loc	7 143 27
	mul_s	$f14, $25, $9
	sub_s	$f19, $8, $f14
	.loc	7 144 23
	c_eq_s	$f19, $zero
	bc1f	.trax_main.261
	mul_s	$12, $f13, $f11
.trax_main.260:
	mul_s	$13, $f13, $2
	mul_s	$14, $f13, $25
	mul_s	$27, $f13, $9
	sub_s	$3, $12, $f11
	sub_s	$6, $13, $2
	sub_s	$7, $14, $25
	sub_s	$f0, $27, $9
	sub_s	$12, $12, $3
	sub_s	$6, $13, $6
	sub_s	$13, $14, $7
	sub_s	$3, $27, $f0
	sub_s	$14, $f11, $12
	.loc	7 136 34
	mul_s	$f0, $12, $6
	sub_s	$25, $25, $13
	mul_s	$7, $13, $3
	sub_s	$27, $2, $6
	sub_s	$2, $8, $f0
	.loc	7 136 45
	mul_s	$6, $14, $6
	sub_s	$8, $9, $3
	.loc	7 136 34
	sub_s	$9, $f14, $7
	.loc	7 136 45
	mul_s	$7, $25, $3
	sub_s	$2, $2, $6
	.loc	7 136 56
	mul_s	$3, $12, $27
	.loc	7 136 45
	sub_s	$9, $9, $7
	.loc	7 136 56
	mul_s	$12, $13, $8
	.loc	7 136 17
	mul_s	$27, $14, $27
	.loc	7 136 56
	sub_s	$2, $2, $3
	.loc	7 136 17
	mul_s	$8, $25, $8
	.loc	7 136 56
	sub_s	$9, $9, $12
	sub_s	$12, $27, $2
	sub_s	$8, $8, $9
	.loc	7 145 60
	sub_s	$f19, $12, $8
.trax_main.261:
	.loc	7 204 14
	c_olt_s	$26, $zero
	bc1t	.trax_main.268
	.loc	7 204 26
	c_olt_s	$11, $zero
.trax_main.263:
	bc1t	.trax_main.268
	.loc	7 204 38
	c_olt_s	$f19, $zero
.trax_main.265:
	bc1f	.trax_main.275.d
	.loc	7 206 21
	add_s	$25, $26, $11
.trax_main.268:
	.loc	7 204 52
	c_olt_s	$zero, $26
	bc1f	.trax_main.270.d
	.loc	7 204 64
	c_olt_s	$zero, $11
.trax_main.269:
	lw	$26, 128($sp)
	move	$1, $5
	lw	$2, 128($sp)
	lw	$6, 128($sp)
	.loc	7 204 52
	j	.trax_main.285
	lw	$f31, 216($sp)
.trax_main.270:
	.loc	7 204 64
	c_olt_s	$zero, $11
.trax_main.270.d:
	bc1f	.trax_main.272.d
	.loc	7 204 76
	c_olt_s	$zero, $f19
.trax_main.271:
	lw	$26, 128($sp)
	move	$1, $5
	lw	$2, 128($sp)
	lw	$6, 128($sp)
	.loc	7 204 64
	j	.trax_main.285
	lw	$f31, 216($sp)
.trax_main.272:
	.loc	7 204 76
	c_olt_s	$zero, $f19
.trax_main.272.d:
	bc1f	.trax_main.275.d
	.loc	7 206 21
	add_s	$25, $26, $11
.trax_main.273:
	lw	$26, 128($sp)
	move	$1, $5
	lw	$2, 128($sp)
	lw	$6, 128($sp)
	.loc	7 204 76
	j	.trax_main.285
	lw	$f31, 216($sp)
.trax_main.275:
	.loc	7 206 21
	add_s	$25, $26, $11
.trax_main.275.d:
	.loc	7 206 25
	add_s	$f15, $25, $f19
	.loc	7 207 17
	and_m	$25, $f15, $f5
	.loc	7 207 24
	c_olt_s	$zero, $25
	bc1t	.trax_main.277.d
	.loc	7 211 22
	c_olt_s	$f15, $zero
.trax_main.276:
	lw	$26, 128($sp)
	move	$1, $5
	lw	$2, 128($sp)
	lw	$6, 128($sp)
	.loc	7 207 24
	j	.trax_main.285
	lw	$f31, 216($sp)
.trax_main.277:
	.loc	7 211 22
	c_olt_s	$f15, $zero
.trax_main.277.d:
	bc1f	.trax_main.279
	FPINV	$8, $10
.trax_main.278:
	mul_s	$12, $8, $24
	mul_s	$13, $8, $1
	mul_s	$12, $26, $12
	mul_s	$13, $11, $13
	mul_s	$14, $8, $15
	add_s	$9, $12, $13
	mul_s	$12, $f19, $14
	add_s	$12, $9, $12
	.loc	7 211 30
	j	.trax_main.280
	neg_s	$8, $12
.trax_main.279:
	FPINV	$7, $10
	.loc	7 209 24
	mul_s	$f6, $7, $24
	.loc	7 209 41
	mul_s	$f7, $7, $1
	.loc	7 210 26
	mul_s	$f3, $26, $f6
	.loc	7 210 35
	mul_s	$f6, $11, $f7
	.loc	7 209 58
	mul_s	$f7, $7, $15
	.loc	7 210 35
	add_s	$f2, $f3, $f6
	.loc	7 210 44
	mul_s	$f6, $f19, $f7
	add_s	$8, $f2, $f6
.trax_main.280:
	.loc	7 212 30
	neg_s	$27, $f15
	c_olt_s	$f15, $zero
	movf	$27, $f15, $fcc0
	mul_s	$6, $zero, $27
	.loc	7 213 23
	c_olt_s	$6, $8
	bc1t	.trax_main.282.d
	mul_s	$6, $5, $27
.trax_main.281:
	lw	$26, 128($sp)
	move	$1, $5
	lw	$2, 128($sp)
	lw	$6, 128($sp)
	j	.trax_main.285
	lw	$f31, 216($sp)
.trax_main.282:
	mul_s	$6, $5, $27
.trax_main.282.d:
	.loc	7 213 42
	c_ole_s	$8, $6
	bc1t	.trax_main.284.d
	FPINV	$27, $10
.trax_main.283:
	lw	$26, 128($sp)
	move	$1, $5
	lw	$2, 128($sp)
	lw	$6, 128($sp)
	j	.trax_main.285
	lw	$f31, 216($sp)
.trax_main.284:
	FPINV	$27, $10
.trax_main.284.d:
	FPINV	$13, $f15
	mul_s	$7, $27, $24
	mul_s	$f0, $27, $1
	mul_s	$6, $26, $7
	mul_s	$7, $11, $f0
	mul_s	$f0, $27, $15
	add_s	$3, $6, $7
	mul_s	$6, $f19, $f0
	.loc	7 232 16
	mul_s	$26, $26, $13
	add_s	$6, $3, $6
	.loc	7 233 16
	mul_s	$2, $11, $13
	.loc	7 216 26
	mul_s	$1, $6, $13
	.loc	7 234 16
	mul_s	$6, $f19, $13
	lw	$f31, 216($sp)
.trax_main.285:
	lw	$f31, 216($sp)
	.loc	4 25 78
	mul_s	$f11, $f31, $26
	lw	$f2, 212($sp)
	mul_s	$f15, $f2, $2
	lw	$1, 204($sp)
	.loc	4 25 87
	mul_s	$9, $1, $26
	lw	$27, 200($sp)
	mul_s	$10, $27, $2
	.loc	3 81 37
	and_m	$7, $f11, $f5
	.loc	3 81 51
	and_m	$f0, $f15, $f5
	lw	$f6, 208($sp)
	.loc	4 25 78
	mul_s	$f17, $f6, $6
	.loc	3 82 37
	and_m	$25, $9, $f5
	.loc	3 82 51
	and_m	$27, $10, $f5
	lw	$11, 196($sp)
	.loc	4 25 87
	mul_s	$11, $11, $6
	lw	$15, 188($sp)
	.loc	4 25 96
	mul_s	$f12, $15, $26
	lw	$f28, 184($sp)
	mul_s	$f14, $f28, $2
	.loc	3 81 51
	add_s	$f1, $7, $f0
	.loc	3 82 51
	add_s	$1, $25, $27
	.loc	3 81 65
	and_m	$f6, $f17, $f5
	.loc	3 82 65
	and_m	$7, $11, $f5
	.loc	3 83 37
	and_m	$14, $f12, $f5
	.loc	3 83 51
	and_m	$24, $f14, $f5
	lw	$22, 180($sp)
	.loc	4 25 96
	mul_s	$f19, $22, $6
	.loc	3 81 65
	add_s	$f7, $f1, $f6
	.loc	3 82 65
	add_s	$7, $1, $7
	.loc	3 83 51
	add_s	$24, $14, $24
	.loc	3 83 65
	and_m	$26, $f19, $f5
	lw	$f26, 176($sp)
	mul_s	$8, $f26, $f7
	mul_s	$f2, $f26, $7
	add_s	$27, $24, $26
	lw	$7, 132($sp)
	.loc	3 84 28
	mul_s	$f1, $7, $8
	lw	$6, 192($sp)
	.loc	3 84 46
	mul_s	$f3, $6, $f2
	mul_s	$1, $f26, $27
	add_s	$26, $f1, $f3
	lw	$f6, 172($sp)
	.loc	3 84 64
	mul_s	$1, $f6, $1
	add_s	$24, $26, $1
	lw	$f0, 36($sp)
	.loc	3 85 37
	mul_s	$8, $24, $f0
	.loc	3 60 18
	c_olt_s	$zero, $8
	bc1f	.trax_main.291
	add_s	$12, $f11, $f15
.trax_main.286:
	add_s	$12, $12, $f17
	add_s	$8, $12, $8
	.loc	3 44 21
	and_m	$12, $8, $f5
	lw	$f8, 168($sp)
	.loc	3 45 13
	c_olt_s	$12, $f8
	bc1f	.trax_main.288
	nop
.trax_main.287:
	lw	$f22, 148($sp)
	add_s	$19, $8, $f22
	.loc	3 46 20
	j	.trax_main.299
	lw	$8, 40($sp)
.trax_main.288:
	lw	$f7, 164($sp)
	.loc	3 47 13
	c_olt_s	$12, $f7
	bc1f	.trax_main.290.d
	mul_s	$12, $12, $f4
.trax_main.289:
	lw	$f6, 160($sp)
	mul_s	$8, $8, $f6
	.loc	3 49 27
	and_m	$12, $8, $f5
	mul_s	$12, $12, $f4
	.loc	3 49 32
	add_s	$8, $8, $12
	lw	$f22, 152($sp)
	mul_s	$19, $8, $f22
	.loc	3 49 50
	j	.trax_main.299
	lw	$8, 40($sp)
.trax_main.290:
	mul_s	$12, $12, $f4
.trax_main.290.d:
	.loc	3 51 20
	add_s	$19, $8, $12
	j	.trax_main.299
	lw	$8, 40($sp)
.trax_main.291:
	.loc	3 60 51
	c_olt_s	$8, $zero
	bc1f	.trax_main.298.d
	.loc	4 22 82
	add_s	$12, $f11, $f15
.trax_main.292:
	add_s	$f11, $f11, $f15
	add_s	$f11, $f11, $f17
	add_s	$f11, $f11, $8
	.loc	3 54 71
	neg_s	$f2, $f11
	.loc	3 44 21
	and_m	$f11, $f2, $f5
	lw	$f8, 168($sp)
	.loc	3 45 13
	c_olt_s	$f11, $f8
	bc1f	.trax_main.294
	nop
.trax_main.293:
	lw	$f22, 148($sp)
	.loc	3 46 20
	j	.trax_main.297
	add_s	$3, $f2, $f22
.trax_main.294:
	lw	$f7, 164($sp)
	.loc	3 47 13
	c_olt_s	$f11, $f7
	bc1f	.trax_main.296.d
	mul_s	$8, $f11, $f4
.trax_main.295:
	lw	$f6, 160($sp)
	mul_s	$f11, $f2, $f6
	.loc	3 49 27
	and_m	$f15, $f11, $f5
	mul_s	$f15, $f15, $f4
	.loc	3 49 32
	add_s	$f15, $f11, $f15
	lw	$f22, 152($sp)
	.loc	3 49 50
	j	.trax_main.297
	mul_s	$3, $f15, $f22
.trax_main.296:
	mul_s	$8, $f11, $f4
.trax_main.296.d:
	.loc	3 51 20
	add_s	$3, $f2, $8
.trax_main.297:
	.loc	3 54 71
	neg_s	$19, $3
	.loc	3 60 74
	j	.trax_main.299
	lw	$8, 40($sp)
.trax_main.298:
	.loc	4 22 82
	add_s	$12, $f11, $f15
.trax_main.298.d:
	add_s	$12, $12, $f17
	.loc	3 59 19
	add_s	$19, $12, $8
	lw	$8, 40($sp)
.trax_main.299:
	lw	$8, 40($sp)
	.loc	3 85 65
	mul_s	$12, $24, $8
	.loc	3 60 18
	c_olt_s	$zero, $12
	bc1f	.trax_main.305
	add_s	$13, $9, $10
.trax_main.300:
	add_s	$13, $13, $11
	add_s	$8, $13, $12
	.loc	3 44 21
	and_m	$13, $8, $f5
	lw	$f8, 168($sp)
	.loc	3 45 13
	c_olt_s	$13, $f8
	bc1f	.trax_main.302
	nop
.trax_main.301:
	lw	$f22, 148($sp)
	add_s	$fp, $8, $f22
	.loc	3 46 20
	j	.trax_main.313
	lw	$14, 44($sp)
.trax_main.302:
	lw	$f7, 164($sp)
	.loc	3 47 13
	c_olt_s	$13, $f7
	bc1f	.trax_main.304.d
	mul_s	$6, $13, $f4
.trax_main.303:
	lw	$f6, 160($sp)
	mul_s	$13, $8, $f6
	.loc	3 49 27
	and_m	$25, $13, $f5
	mul_s	$25, $25, $f4
	.loc	3 49 32
	add_s	$15, $13, $25
	lw	$f22, 152($sp)
	mul_s	$fp, $15, $f22
	.loc	3 49 50
	j	.trax_main.313
	lw	$14, 44($sp)
.trax_main.304:
	mul_s	$6, $13, $f4
.trax_main.304.d:
	.loc	3 51 20
	add_s	$fp, $8, $6
	j	.trax_main.313
	lw	$14, 44($sp)
.trax_main.305:
	.loc	3 60 51
	c_olt_s	$12, $zero
	bc1f	.trax_main.312
	add_s	$8, $9, $10
.trax_main.306:
	add_s	$8, $8, $11
	add_s	$8, $8, $12
	.loc	3 54 71
	neg_s	$f15, $8
	.loc	3 44 21
	and_m	$8, $f15, $f5
	lw	$f8, 168($sp)
	.loc	3 45 13
	c_olt_s	$8, $f8
	bc1f	.trax_main.308
	nop
.trax_main.307:
	lw	$f22, 148($sp)
	.loc	3 46 20
	j	.trax_main.311
	add_s	$8, $f15, $f22
.trax_main.308:
	lw	$f7, 164($sp)
	.loc	3 47 13
	c_olt_s	$8, $f7
	bc1f	.trax_main.310.d
	mul_s	$8, $8, $f4
.trax_main.309:
	lw	$f6, 160($sp)
	mul_s	$8, $f15, $f6
	.loc	3 49 27
	and_m	$9, $8, $f5
	mul_s	$9, $9, $f4
	.loc	3 49 32
	add_s	$8, $8, $9
	lw	$f22, 152($sp)
	.loc	3 49 50
	j	.trax_main.311
	mul_s	$8, $8, $f22
.trax_main.310:
	mul_s	$8, $8, $f4
.trax_main.310.d:
	.loc	3 51 20
	add_s	$8, $f15, $8
.trax_main.311:
	.loc	3 54 71
	neg_s	$fp, $8
	.loc	3 60 74
	j	.trax_main.313
	lw	$14, 44($sp)
.trax_main.312:
	.loc	4 22 93
	add_s	$8, $9, $10
	add_s	$8, $8, $11
	.loc	3 59 19
	add_s	$fp, $8, $12
	lw	$14, 44($sp)
.trax_main.313:
	lw	$14, 44($sp)
	.loc	3 85 93
	mul_s	$1, $24, $14
	.loc	3 60 18
	c_olt_s	$zero, $1
	bc1f	.trax_main.319
	add_s	$6, $f12, $f14
.trax_main.314:
	add_s	$3, $6, $f19
	add_s	$8, $3, $1
	.loc	3 44 21
	and_m	$2, $8, $f5
	lw	$f8, 168($sp)
	.loc	3 45 13
	c_olt_s	$2, $f8
	bc1f	.trax_main.316
	nop
.trax_main.315:
	lw	$f22, 148($sp)
	.loc	3 46 20
	j	.trax_main.327
	add_s	$20, $8, $f22
.trax_main.316:
	lw	$f7, 164($sp)
	.loc	3 47 13
	c_olt_s	$2, $f7
	bc1f	.trax_main.318.d
	mul_s	$f6, $2, $f4
.trax_main.317:
	lw	$f6, 160($sp)
	mul_s	$26, $8, $f6
	.loc	3 49 27
	and_m	$2, $26, $f5
	mul_s	$2, $2, $f4
	.loc	3 49 32
	add_s	$27, $26, $2
	lw	$f22, 152($sp)
	.loc	3 49 50
	j	.trax_main.327
	mul_s	$20, $27, $f22
.trax_main.318:
	mul_s	$f6, $2, $f4
.trax_main.318.d:
	.loc	3 51 20
	j	.trax_main.327
	add_s	$20, $8, $f6
.trax_main.319:
	.loc	3 60 51
	c_olt_s	$1, $zero
	bc1f	.trax_main.326
	add_s	$8, $f12, $f14
.trax_main.320:
	add_s	$8, $8, $f19
	add_s	$8, $8, $1
	.loc	3 54 71
	neg_s	$8, $8
	.loc	3 44 21
	and_m	$9, $8, $f5
	lw	$f8, 168($sp)
	.loc	3 45 13
	c_olt_s	$9, $f8
	bc1f	.trax_main.322
	nop
.trax_main.321:
	lw	$f22, 148($sp)
	.loc	3 46 20
	j	.trax_main.325
	add_s	$8, $8, $f22
.trax_main.322:
	lw	$f7, 164($sp)
	.loc	3 47 13
	c_olt_s	$9, $f7
	bc1f	.trax_main.324.d
	mul_s	$9, $9, $f4
.trax_main.323:
	lw	$f6, 160($sp)
	mul_s	$8, $8, $f6
	.loc	3 49 27
	and_m	$9, $8, $f5
	mul_s	$9, $9, $f4
	.loc	3 49 32
	add_s	$8, $8, $9
	lw	$f22, 152($sp)
	.loc	3 49 50
	j	.trax_main.325
	mul_s	$8, $8, $f22
.trax_main.324:
	mul_s	$9, $9, $f4
.trax_main.324.d:
	.loc	3 51 20
	add_s	$8, $8, $9
.trax_main.325:
	.loc	3 60 74
	j	.trax_main.327
	.loc	3 54 71
	neg_s	$20, $8
.trax_main.326:
	.loc	4 22 104
	add_s	$26, $f12, $f14
	add_s	$26, $26, $f19
	.loc	3 59 19
	add_s	$20, $26, $1
.trax_main.327:
	lw	$f0, 52($sp)
.trax_main.328:
	sll	$f19, $f0, 13
	.loc	6 36 15
	xor_m	$f19, $f0, $f19
	srl_m	$8, $f19, 17
	.loc	6 37 15
	xor_m	$f19, $f19, $8
	sll	$8, $f19, 5
	.loc	6 38 15
	xor_m	$f14, $f19, $8
	sll	$f17, $f14, 13
	.loc	6 36 15
	xor_m	$f15, $f14, $f17
	srl_m	$f17, $f15, 17
	.loc	6 37 15
	xor_m	$f15, $f15, $f17
	sll	$f17, $f15, 5
	.loc	6 38 15
	xor_m	$f0, $f15, $f17
	srl_m	$8, $f14, 8
	srl_m	$f17, $f0, 8
	.loc	6 40 30
	cvt_s_w	$8, $8
	cvt_s_w	$f17, $f17
	lw	$f19, 144($sp)
	mul_s	$8, $8, $f19
	mul_s	$f19, $f17, $f19
	lw	$f14, 140($sp)
	mul_s	$8, $f14, $8
	lw	$f15, 140($sp)
	mul_s	$f19, $f15, $f19
	lw	$f29, 84($sp)
	sub_s	$9, $8, $f29
	sub_s	$11, $f19, $f29
	.loc	1 32 17
	mul_s	$f19, $9, $9
	.loc	1 32 25
	mul_s	$8, $11, $11
	add_s	$3, $f19, $8
	.loc	1 33 19
	c_ole_s	$f29, $3
	bc1t	.trax_main.328
	nop
.trax_main.330:
	lw	$10, 136($sp)
	c_olt_s	$10, $7
	lw	$f22, 128($sp)
	lw	$f29, 84($sp)
	move	$f14, $f22
	movt	$f14, $f29, $fcc0
	move	$f17, $f29
	movt	$f17, $f22, $fcc0
	lw	$14, 44($sp)
	.loc	4 31 21
	mul_s	$8, $f14, $14
	lw	$12, 40($sp)
	mul_s	$12, $zero, $12
	lw	$f15, 36($sp)
	mul_s	$13, $zero, $f15
	.loc	4 31 56
	mul_s	$14, $f17, $14
	.loc	4 31 33
	sub_s	$f15, $8, $12
	.loc	4 31 56
	sub_s	$f12, $13, $14
	lw	$8, 40($sp)
	.loc	4 31 67
	mul_s	$8, $f17, $8
	lw	$12, 36($sp)
	.loc	4 31 79
	mul_s	$13, $f14, $12
	.loc	4 27 73
	mul_s	$12, $f15, $f15
	.loc	4 27 85
	mul_s	$14, $f12, $f12
	.loc	4 31 79
	sub_s	$f19, $8, $13
	.loc	4 27 85
	add_s	$8, $12, $14
	.loc	4 27 97
	mul_s	$12, $f19, $f19
	sub_s	$f14, $f29, $3
	add_s	$8, $8, $12
	.loc	10 58 18
	FPSQRT	$1, $f14
	FPINVSQRT	$8, $8
	.loc	7 70 54
	LOAD	$12, $23, 10
	lw	$f14, 32($sp)
	addiu	$f14, $f14, 1
	.loc	4 25 78
	mul_s	$f6, $f15, $8
	.loc	4 25 96
	mul_s	$f11, $f19, $8
	.loc	4 25 87
	mul_s	$f7, $f12, $8
	lw	$13, 40($sp)
	.loc	4 31 21
	mul_s	$8, $13, $f11
	lw	$14, 44($sp)
	.loc	4 31 33
	mul_s	$13, $14, $f7
	.loc	4 31 44
	mul_s	$14, $14, $f6
	lw	$f15, 36($sp)
	.loc	4 31 56
	mul_s	$15, $f15, $f11
	.loc	4 31 33
	sub_s	$13, $8, $13
	.loc	4 31 56
	sub_s	$8, $14, $15
	.loc	4 31 67
	mul_s	$f12, $f15, $f7
	lw	$2, 40($sp)
	.loc	4 31 79
	mul_s	$f15, $2, $f6
	.loc	4 25 78
	mul_s	$14, $f6, $9
	mul_s	$13, $13, $11
	.loc	4 25 87
	mul_s	$15, $f7, $9
	mul_s	$24, $8, $11
	.loc	4 31 79
	sub_s	$f15, $f12, $f15
	.loc	4 22 82
	add_s	$8, $14, $13
	lw	$f17, 36($sp)
	.loc	4 25 78
	mul_s	$13, $f17, $1
	.loc	4 22 93
	add_s	$14, $15, $24
	lw	$f3, 40($sp)
	.loc	4 25 87
	mul_s	$15, $f3, $1
	.loc	4 25 96
	mul_s	$f19, $f11, $9
	mul_s	$9, $f15, $11
	.loc	4 22 82
	add_s	$f15, $8, $13
	.loc	4 22 93
	add_s	$f17, $14, $15
	.loc	4 22 104
	add_s	$f19, $f19, $9
	lw	$14, 44($sp)
	.loc	4 25 96
	mul_s	$9, $14, $1
	.loc	4 27 73
	mul_s	$8, $f15, $f15
	.loc	4 27 85
	mul_s	$11, $f17, $f17
	.loc	4 22 104
	add_s	$f19, $f19, $9
	.loc	4 27 85
	add_s	$8, $8, $11
	.loc	4 27 97
	mul_s	$9, $f19, $f19
	lw	$f1, 124($sp)
	mul	$11, $12, $f1
	add_s	$8, $8, $9
	lw	$27, 120($sp)
	.loc	3 28 90
	addu	$f12, $27, $11
	FPINVSQRT	$8, $8
	.loc	4 53 63
	LOAD	$9, $f12, 4
	.loc	4 53 79
	LOAD	$11, $f12, 5
	.loc	4 53 95
	LOAD	$12, $f12, 6
	lw	$f21, 20($sp)
	.loc	4 24 82
	mul_s	$f21, $f21, $9
	lw	$21, 24($sp)
	.loc	4 24 93
	mul_s	$21, $21, $11
	lw	$13, 28($sp)
	.loc	4 24 104
	mul_s	$13, $13, $12
	.loc	4 25 78
	mul_s	$9, $f21, $f9
	.loc	4 25 87
	mul_s	$11, $21, $f9
	.loc	4 25 96
	mul_s	$12, $13, $f9
	lw	$26, 56($sp)
	.loc	4 22 82
	add_s	$26, $26, $9
	lw	$24, 60($sp)
	.loc	4 22 93
	add_s	$24, $24, $11
	lw	$f12, 64($sp)
	.loc	4 22 104
	add_s	$f12, $f12, $12
	.loc	4 25 78
	mul_s	$f25, $f15, $8
	sw	$f25, 12($sp)
	.loc	4 25 87
	mul_s	$f2, $f17, $8
	sw	$f2, 16($sp)
	lw	$f17, 116($sp)
	.loc	1 64 43
	beq	$f14, $f17, .trax_main.332
	.loc	4 25 96
	mul_s	$f24, $f19, $8
.trax_main.331:
	lw	$f25, 12($sp)
	sw	$f21, 20($sp)
	sw	$21, 24($sp)
	sw	$13, 28($sp)
	sw	$f14, 32($sp)
	sw	$f0, 52($sp)
	sw	$26, 56($sp)
	sw	$24, 60($sp)
	sw	$f12, 64($sp)
	sw	$f17, 116($sp)
	sw	$27, 120($sp)
	sw	$f1, 124($sp)
	sw	$10, 136($sp)
	sw	$f4, 156($sp)
	sw	$4, 240($sp)
	.loc	1 64 43
	j	.trax_main.9
	sw	$f10, 244($sp)
.trax_main.332:
	lw	$9, 68($sp)
.trax_main.333:
	.loc	4 22 82
	add_s	$9, $9, $26
	lw	$f31, 72($sp)
	.loc	4 22 93
	add_s	$f31, $f31, $24
	lw	$8, 76($sp)
	.loc	4 22 104
	add_s	$8, $8, $f12
	lw	$f28, 4($sp)
	addiu	$f28, $f28, 1
	lw	$11, 8($sp)
	lw	$14, 100($sp)
	.loc	1 58 29
	beq	$f28, $14, .trax_main.335
	addiu	$11, $11, 6271
.trax_main.334:
	sw	$f28, 4($sp)
	sw	$9, 68($sp)
	sw	$f31, 72($sp)
	sw	$8, 76($sp)
	sw	$f17, 116($sp)
	sw	$27, 120($sp)
	sw	$f1, 124($sp)
	sw	$10, 136($sp)
	sw	$f4, 156($sp)
	sw	$4, 240($sp)
	j	.trax_main.6
	sw	$f10, 244($sp)
.trax_main.335:
	lw	$f29, 96($sp)
.trax_main.336:
	FPINV	$25, $f29
	lw	$f26, 92($sp)
	lw	$f28, 0($sp)
	mul	$6, $f28, $f26
	lw	$22, 88($sp)
	.loc	4 58 22
	addu	$14, $22, $6
	.loc	4 25 78
	mul_s	$f2, $9, $25
	.loc	4 25 87
	mul_s	$6, $f31, $25
	lw	$1, 84($sp)
	FPMIN	$f3, $f2, $1
	.loc	4 25 96
	mul_s	$2, $8, $25
	FPMAX	$f2, $f3, $zero
	lw	$7, 84($sp)
	FPMIN	$f0, $6, $7
	.loc	4 59 20
	STORE	$14, $f2, 0
	FPMAX	$f2, $f0, $zero
	lw	$f0, 84($sp)
	FPMIN	$6, $2, $f0
	.loc	4 60 20
	STORE	$14, $f2, 1
	FPMAX	$7, $6, $zero
	.loc	4 61 20
	STORE	$14, $7, 2
	.loc	1 51 69
	ATOMIC_INC	$f28, $zero
	lw	$26, 80($sp)
	.loc	1 51 47
	slt	$7, $f28, $26
	beqz	$7, .trax_main.339
	sw	$f28, 0($sp)
.trax_main.337:
	sw	$f10, 244($sp)
	sw	$4, 240($sp)
	sw	$f4, 156($sp)
	sw	$10, 136($sp)
	sw	$f1, 124($sp)
	sw	$27, 120($sp)
	sw	$f17, 116($sp)
	sw	$f29, 96($sp)
	sw	$22, 88($sp)
	sw	$26, 80($sp)
	lw	$f28, 0($sp)
	j	.trax_main.3
	lw	$f17, 356($sp)
.trax_main.339:
	jr	$ra
	addiu	$sp, $sp, 1128
.TRaX_INIT:
