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
	.file	10 "runtime/scene.h"
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -968
	.loc	1 50 30
	ATOMIC_INC	$8, $zero
	sw	$8, 0($sp)
	.loc	2 91 50
	LOAD	$12, $zero, 10
	.loc	2 92 49
	LOAD	$10, $zero, 12
	.loc	3 22 67
	LOAD	$9, $zero, 11
	.loc	2 84 48
	LOAD	$f19, $zero, 1
	sw	$f19, 184($sp)
	.loc	2 85 48
	LOAD	$8, $zero, 4
	.loc	2 95 54
	LOAD	$13, $zero, 17
	sw	$13, 56($sp)
	.loc	2 96 52
	LOAD	$5, $zero, 16
	sw	$5, 72($sp)
	.loc	4 60 63
	LOAD	$f17, $12, 0
	sw	$f17, 120($sp)
	.loc	4 60 79
	LOAD	$f17, $12, 1
	sw	$f17, 124($sp)
	.loc	4 60 95
	LOAD	$2, $12, 2
	sw	$2, 128($sp)
	sw	$12, 188($sp)
	.loc	2 86 53
	LOAD	$f13, $zero, 2
	sw	$f13, 172($sp)
	.loc	2 87 53
	LOAD	$f8, $zero, 5
	sw	$f8, 160($sp)
	.loc	2 89 47
	LOAD	$11, $zero, 8
	.loc	4 60 63
	LOAD	$15, $10, 0
	sw	$15, 112($sp)
	.loc	4 60 79
	LOAD	$24, $10, 1
	sw	$24, 108($sp)
	.loc	4 60 95
	LOAD	$25, $10, 2
	sw	$25, 104($sp)
	.loc	2 90 53
	LOAD	$f11, $zero, 9
	sw	$f11, 76($sp)
	.loc	4 60 63
	LOAD	$27, $9, 0
	sw	$27, 68($sp)
	.loc	4 60 79
	LOAD	$1, $9, 1
	sw	$1, 64($sp)
	.loc	4 60 95
	LOAD	$f5, $9, 2
	sw	$f5, 60($sp)
	.loc	2 88 55
	LOAD	$16, $zero, 7
	sw	$16, 48($sp)
	.loc	1 50 47
	mul	$26, $f19, $8
	sw	$26, 44($sp)
	LOADIMM	$f18, 1065353216
	LOADIMM	$3, 3
	LOADIMM	$14, 25
	sw	$14, 80($sp)
	LOADIMM	$f9, 0
	LOADIMM	$f16, 1056964608
	sw	$f16, 84($sp)
	.loc	1 36 27
	LOADIMM	$4, 2147483647
	LOADIMM	$f6, 897988541
	move	$f22, $f6
	LOADIMM	$6, 1073741824
	LOADIMM	$7, 864026624
	.loc	5 8 16
	LOADIMM	$f10, 1
	sw	$f10, 88($sp)
	LOADIMM	$f1, 1900671690
	.loc	6 18 26
	LOADIMM	$f2, 730643660
	LOADIMM	$f3, 1065353219
	LOADIMM	$f4, -246811958
	LOADIMM	$f7, 4
	sw	$f7, 92($sp)
	LOADIMM	$f0, 5
	sw	$f0, 96($sp)
	LOADIMM	$8, 2
	sw	$8, 100($sp)
	LOADIMM	$f14, -2073254261
	sw	$f14, 176($sp)
	LOADIMM	$9, 2146121005
	sw	$9, 180($sp)
	LOADIMM	$17, 9781
	sw	$17, 192($sp)
	.loc	1 74 69
	cvt_s_w	$f12, $13
	lw	$8, 0($sp)
	.loc	1 50 47
	slt	$f7, $8, $26
	beqz	$f7, .trax_main.128
	sw	$f12, 52($sp)
.trax_main.1:
	lw	$f23, 188($sp)
.trax_main.3:
	.loc	4 60 63
	LOAD	$22, $f23, 12
	sw	$22, 164($sp)
	LOAD	$22, $f23, 15
	sw	$22, 168($sp)
	LOAD	$23, $f23, 18
	sw	$23, 156($sp)
	.loc	4 60 79
	LOAD	$20, $f23, 13
	sw	$20, 148($sp)
	LOAD	$23, $f23, 16
	sw	$23, 152($sp)
	LOAD	$21, $f23, 19
	sw	$21, 144($sp)
	.loc	4 60 95
	LOAD	$f21, $f23, 14
	sw	$f21, 136($sp)
	LOAD	$23, $f23, 17
	sw	$23, 140($sp)
	LOAD	$f19, $f23, 20
	lw	$8, 0($sp)
	lw	$17, 192($sp)
	sw	$f19, 132($sp)
	sw	$f23, 188($sp)
	mul	$12, $8, $17
	lw	$f10, 88($sp)
	sw	$12, 8($sp)
	.loc	5 25 14
	negu	$2, $f10
	lw	$13, 56($sp)
	.loc	1 52 29
	blez	$13, .trax_main.5
	sw	$2, 116($sp)
.trax_main.4:
	lw	$12, 8($sp)
	sw	$f9, 4($sp)
	sw	$f9, 32($sp)
	sw	$f9, 36($sp)
	j	.trax_main.6
	sw	$f9, 40($sp)
.trax_main.5:
	move	$f30, $f9
	lw	$f19, 76($sp)
	lw	$f12, 72($sp)
	lw	$f11, 80($sp)
	move	$f6, $f22
	move	$f22, $f9
	lw	$24, 52($sp)
	move	$13, $f9
	j	.trax_main.125
	lw	$8, 84($sp)
.trax_main.6:
	addiu	$f17, $12, 1
	sw	$12, 8($sp)
	srl_m	$f19, $f17, 16
	.loc	7 17 15
	xor_m	$f17, $f17, $f19
	lw	$9, 180($sp)
	mul	$f16, $f17, $9
	srl_m	$f19, $f16, 15
	.loc	7 19 15
	xor_m	$f16, $f16, $f19
	lw	$8, 0($sp)
	lw	$18, 184($sp)
	.loc	1 55 59
	div	$zero, $8, $18
	lw	$f14, 176($sp)
	mul	$f16, $f16, $f14
	srl_m	$f19, $f16, 16
	.loc	7 21 15
	xor_m	$f17, $f16, $f19
	ori	$f16, $f17, 1
	sll	$f19, $f16, 13
	.loc	7 36 15
	xor_m	$f16, $f16, $f19
	srl_m	$f19, $f16, 17
	.loc	7 37 15
	xor_m	$f16, $f16, $f19
	sll	$f19, $f16, 5
	.loc	7 38 15
	xor_m	$f5, $f16, $f19
	sll	$f6, $f5, 13
	.loc	7 36 15
	xor_m	$f6, $f5, $f6
	srl_m	$f7, $f6, 17
	.loc	7 37 15
	xor_m	$f6, $f6, $f7
	srl_m	$8, $f5, 8
	sll	$f7, $f6, 5
	.loc	7 40 30
	cvt_s_w	$8, $8
	.loc	7 38 15
	xor_m	$f26, $f6, $f7
	.loc	1 55 59
	mfhi	$9
	mul_s	$8, $8, $7
	srl_m	$f10, $f26, 8
	.loc	5 62 24
	cvt_s_w	$9, $9
	.loc	7 40 30
	cvt_s_w	$f11, $f10
	.loc	1 55 71
	mflo	$10
	.loc	5 62 28
	add_s	$8, $9, $8
	mul_s	$f13, $f11, $7
	.loc	5 63 24
	cvt_s_w	$f14, $10
	mul_s	$8, $8, $6
	.loc	5 63 28
	add_s	$f14, $f14, $f13
	lw	$f13, 172($sp)
	.loc	5 62 41
	mul_s	$8, $8, $f13
	mul_s	$f14, $f14, $6
	sub_s	$f5, $8, $f18
	lw	$f8, 160($sp)
	.loc	5 63 41
	mul_s	$f15, $f14, $f8
	lw	$22, 168($sp)
	.loc	4 24 78
	mul_s	$8, $22, $f5
	sub_s	$f7, $f15, $f18
	lw	$23, 152($sp)
	.loc	4 24 87
	mul_s	$f13, $23, $f5
	lw	$22, 164($sp)
	.loc	4 21 82
	add_s	$f16, $22, $8
	lw	$23, 156($sp)
	.loc	4 24 78
	mul_s	$f19, $23, $f7
	lw	$20, 148($sp)
	.loc	4 21 93
	add_s	$f12, $20, $f13
	lw	$21, 144($sp)
	.loc	4 24 87
	mul_s	$f14, $21, $f7
	lw	$23, 140($sp)
	.loc	4 24 96
	mul_s	$f10, $23, $f5
	.loc	4 21 82
	add_s	$f5, $f16, $f19
	.loc	4 21 93
	add_s	$f6, $f12, $f14
	lw	$f21, 136($sp)
	.loc	4 21 104
	add_s	$f8, $f21, $f10
	lw	$f19, 132($sp)
	.loc	4 24 96
	mul_s	$f10, $f19, $f7
	.loc	4 26 73
	mul_s	$f17, $f5, $f5
	.loc	4 26 85
	mul_s	$f19, $f6, $f6
	.loc	4 21 104
	add_s	$f7, $f8, $f10
	.loc	4 26 85
	add_s	$f10, $f17, $f19
	.loc	4 26 97
	mul_s	$f12, $f7, $f7
	add_s	$f11, $f10, $f12
	FPINVSQRT	$f10, $f11
	.loc	4 24 78
	mul_s	$9, $f5, $f10
	.loc	4 24 87
	mul_s	$18, $f6, $f10
	lw	$5, 72($sp)
	.loc	1 58 43
	blez	$5, .trax_main.8
	.loc	4 24 96
	mul_s	$f14, $f7, $f10
.trax_main.7:
	sw	$5, 72($sp)
	lw	$26, 120($sp)
	lw	$f8, 124($sp)
	lw	$f13, 128($sp)
	move	$f21, $f9
	move	$f29, $f9
	sw	$f18, 12($sp)
	sw	$f18, 16($sp)
	sw	$f18, 20($sp)
	sw	$f9, 24($sp)
	.loc	1 58 43
	j	.trax_main.9
	sw	$f9, 28($sp)
.trax_main.8:
	sw	$5, 72($sp)
	lw	$8, 84($sp)
	lw	$12, 4($sp)
	move	$25, $f9
	move	$f6, $f22
	lw	$f11, 80($sp)
	lw	$f12, 72($sp)
	lw	$f19, 76($sp)
	move	$f28, $f9
	j	.trax_main.122
	move	$f29, $f9
.trax_main.9:
	.loc	6 54 22
	and_m	$f5, $9, $4
	.loc	6 54 43
	and_m	$f7, $18, $4
	.loc	6 55 17
	c_olt_s	$f7, $f5
	bc1f	.trax_main.11
	nop
.trax_main.10:
	and_m	$f7, $f14, $4
	c_olt_s	$f7, $f5
	lw	$f17, 100($sp)
	move	$f10, $f17
	.loc	6 55 28
	j	.trax_main.12
	movt	$f10, $f9, $fcc0
.trax_main.11:
	lw	$f17, 100($sp)
	.loc	6 54 64
	and_m	$f15, $f14, $4
	c_olt_s	$f15, $f7
	lw	$f0, 88($sp)
	move	$f10, $f17
	movt	$f10, $f0, $fcc0
.trax_main.12:
	FPINV	$f12, $f14
	FPINV	$f31, $18
	FPINV	$16, $9
	c_olt_s	$f12, $zero
	lw	$f7, 96($sp)
	move	$17, $f17
	movt	$17, $f7, $fcc0
	sw	$f17, 100($sp)
	c_olt_s	$f31, $zero
	lw	$f0, 88($sp)
	lw	$f15, 92($sp)
	move	$19, $f0
	movt	$19, $f15, $fcc0
	c_olt_s	$16, $zero
	move	$21, $f9
	movt	$21, $3, $fcc0
	c_olt_s	$f12, $zero
	move	$f10, $f9
	movt	$f10, $3, $fcc0
	c_olt_s	$f31, $zero
	move	$f6, $f9
	movt	$f6, $3, $fcc0
	subu	$22, $3, $21
	subu	$23, $f15, $f6
	.loc	8 35 75
	addu	$f5, $11, $22
	subu	$f20, $f7, $f10
	.loc	8 36 79
	addu	$f10, $11, $23
	.loc	8 35 75
	LOAD	$f7, $f5, 0
	.loc	8 35 29
	addu	$10, $11, $21
	.loc	8 37 79
	addu	$f17, $11, $f20
	.loc	8 36 79
	LOAD	$f15, $f10, 0
	.loc	8 36 34
	addu	$8, $11, $19
	.loc	8 35 29
	LOAD	$12, $10, 0
	.loc	8 37 79
	LOAD	$13, $f17, 0
	.loc	8 37 34
	addu	$14, $11, $17
	.loc	8 36 34
	LOAD	$10, $8, 0
	.loc	8 37 34
	LOAD	$8, $14, 0
	.loc	8 35 81
	sub_s	$f16, $f7, $26
	.loc	8 36 85
	sub_s	$15, $f15, $f8
	.loc	8 35 35
	sub_s	$14, $12, $26
	.loc	8 37 85
	sub_s	$13, $13, $f13
	.loc	8 35 92
	mul_s	$f19, $f16, $16
	.loc	8 36 39
	sub_s	$12, $10, $f8
	.loc	8 36 96
	mul_s	$15, $15, $f31
	.loc	8 37 39
	sub_s	$10, $8, $f13
	.loc	8 35 46
	mul_s	$8, $14, $16
	.loc	8 37 96
	mul_s	$13, $13, $f12
	FPMIN	$14, $f19, $f1
	.loc	8 36 50
	mul_s	$12, $12, $f31
	.loc	5 8 16
	FPMIN	$14, $15, $14
	.loc	8 37 50
	mul_s	$10, $10, $f12
	FPMAX	$8, $8, $f4
	.loc	5 8 16
	FPMIN	$13, $13, $14
	FPMAX	$12, $12, $8
	mul_s	$8, $13, $f3
	FPMAX	$10, $10, $12
	.loc	8 41 23
	c_ole_s	$10, $8
	bc1t	.trax_main.14
	move	$f5, $f1
.trax_main.13:
	j	.trax_main.15.d
	.loc	5 8 16
	c_ole_s	$f1, $f5
.trax_main.14:
	FPMIN	$f5, $10, $f1
	c_ole_s	$zero, $8
	movf	$f5, $f1, $fcc0
.trax_main.15:
	c_ole_s	$f1, $f5
.trax_main.15.d:
	bc1f	.trax_main.17.d
	.loc	9 41 57
	addiu	$f19, $sp, 196
.trax_main.16:
	lw	$2, 116($sp)
	.loc	5 8 16
	j	.trax_main.59
	move	$20, $f1
.trax_main.17:
	.loc	9 41 57
	addiu	$f19, $sp, 196
.trax_main.17.d:
	.loc	9 42 47
	addiu	$13, $sp, 452
	lw	$2, 116($sp)
	move	$f11, $f9
	move	$20, $f1
	move	$fp, $f9
.trax_main.18:
	sll	$8, $f11, 3
	.loc	9 32 30
	addu	$10, $11, $8
	.loc	9 33 27
	LOAD	$8, $10, 6
	.loc	9 35 21
	bgez	$8, .trax_main.35
	nop
.trax_main.19:
	LOAD	$8, $10, 7
	sll	$10, $8, 3
	.loc	9 36 52
	addu	$f10, $11, $10
	.loc	8 35 75
	addu	$f11, $f10, $22
	.loc	8 36 79
	addu	$f15, $f10, $23
	.loc	8 35 75
	LOAD	$f11, $f11, 0
	.loc	8 35 29
	addu	$14, $f10, $21
	.loc	8 37 79
	addu	$24, $f10, $f20
	.loc	8 36 79
	LOAD	$12, $f15, 0
	.loc	8 36 34
	addu	$10, $f10, $19
	.loc	8 35 29
	LOAD	$15, $14, 0
	.loc	8 37 79
	LOAD	$24, $24, 0
	.loc	8 37 34
	addu	$25, $f10, $17
	.loc	8 36 34
	LOAD	$14, $10, 0
	.loc	8 37 34
	LOAD	$10, $25, 0
	.loc	8 35 81
	sub_s	$25, $f11, $26
	.loc	8 36 85
	sub_s	$12, $12, $f8
	.loc	8 35 35
	sub_s	$15, $15, $26
	.loc	8 37 85
	sub_s	$24, $24, $f13
	.loc	8 35 92
	mul_s	$25, $25, $16
	.loc	8 36 39
	sub_s	$14, $14, $f8
	.loc	8 36 96
	mul_s	$27, $12, $f31
	.loc	8 37 39
	sub_s	$12, $10, $f13
	.loc	8 35 46
	mul_s	$10, $15, $16
	.loc	8 37 96
	mul_s	$15, $24, $f12
	FPMIN	$24, $25, $f1
	.loc	8 36 50
	mul_s	$14, $14, $f31
	.loc	5 8 16
	FPMIN	$24, $27, $24
	.loc	8 37 50
	mul_s	$12, $12, $f12
	FPMAX	$25, $10, $f4
	.loc	5 8 16
	FPMIN	$10, $15, $24
	FPMAX	$14, $14, $25
	mul_s	$10, $10, $f3
	FPMAX	$12, $12, $14
	.loc	8 41 23
	c_ole_s	$12, $10
	bc1t	.trax_main.21.d
	c_olt_s	$12, $20
.trax_main.20:
	j	.trax_main.22
	move	$12, $f1
.trax_main.21:
	c_olt_s	$12, $20
.trax_main.21.d:
	movf	$12, $f1, $fcc0
	c_ole_s	$zero, $10
	movf	$12, $f1, $fcc0
.trax_main.22:
	addiu	$f11, $8, 1
	sll	$10, $f11, 3
	.loc	9 37 61
	addu	$f10, $11, $10
	.loc	8 35 75
	addu	$f15, $f10, $22
	.loc	8 36 79
	addu	$f16, $f10, $23
	.loc	8 35 75
	LOAD	$f15, $f15, 0
	.loc	8 35 29
	addu	$15, $f10, $21
	.loc	8 37 79
	addu	$25, $f10, $f20
	.loc	8 36 79
	LOAD	$14, $f16, 0
	.loc	8 36 34
	addu	$10, $f10, $19
	.loc	8 35 29
	LOAD	$24, $15, 0
	.loc	8 37 79
	LOAD	$25, $25, 0
	.loc	8 37 34
	addu	$27, $f10, $17
	.loc	8 36 34
	LOAD	$15, $10, 0
	.loc	8 37 34
	LOAD	$10, $27, 0
	.loc	8 35 81
	sub_s	$f17, $f15, $26
	.loc	8 36 85
	sub_s	$5, $14, $f8
	.loc	8 35 35
	sub_s	$24, $24, $26
	.loc	8 37 85
	sub_s	$27, $25, $f13
	.loc	8 35 92
	mul_s	$1, $f17, $16
	.loc	8 36 39
	sub_s	$14, $15, $f8
	.loc	8 36 96
	mul_s	$15, $5, $f31
	.loc	8 37 39
	sub_s	$25, $10, $f13
	.loc	8 35 46
	mul_s	$10, $24, $16
	.loc	8 37 96
	mul_s	$24, $27, $f12
	FPMIN	$27, $1, $f1
	.loc	8 36 50
	mul_s	$14, $14, $f31
	.loc	5 8 16
	FPMIN	$27, $15, $27
	.loc	8 37 50
	mul_s	$15, $25, $f12
	FPMAX	$25, $10, $f4
	.loc	5 8 16
	FPMIN	$10, $24, $27
	FPMAX	$24, $14, $25
	mul_s	$14, $10, $f3
	FPMAX	$10, $15, $24
	.loc	8 41 23
	c_ole_s	$10, $14
	bc1t	.trax_main.24.d
	c_olt_s	$10, $20
.trax_main.23:
	j	.trax_main.25
	move	$10, $f1
.trax_main.24:
	c_olt_s	$10, $20
.trax_main.24.d:
	movf	$10, $f1, $fcc0
	c_ole_s	$zero, $14
	movf	$10, $f1, $fcc0
.trax_main.25:
	.loc	5 8 16
	c_olt_s	$12, $f1
	bc1f	.trax_main.30
	c_olt_s	$10, $f1
.trax_main.27:
	bc1f	.trax_main.30
	c_ole_s	$12, $10
.trax_main.29:
	sll	$14, $fp, 2
	move	$15, $8
	movt	$15, $f11, $fcc0
	.loc	9 41 28
	addu	$24, $f19, $14
	sw	$15, 0($24)
	movt	$12, $10, $fcc0
	.loc	9 42 25
	addu	$10, $13, $14
	sw	$12, 0($10)
	movt	$f11, $8, $fcc0
	.loc	9 44 24
	j	.trax_main.18
	addiu	$fp, $fp, 1
.trax_main.30:
	.loc	5 8 16
	c_olt_s	$12, $f1
	bc1f	.trax_main.32.d
	c_olt_s	$10, $f1
.trax_main.31:
	j	.trax_main.18
	move	$f11, $8
.trax_main.32:
	c_olt_s	$10, $f1
.trax_main.32.d:
	bc1t	.trax_main.18
	nop
	j	.trax_main.54
	nop
.trax_main.35:
	.loc	6 116 25
	blez	$8, .trax_main.54
	.loc	9 34 27
	LOAD	$f5, $10, 7
.trax_main.36:
	move	$f11, $f9
.trax_main.38:
	.loc	4 60 63
	LOAD	$25, $f5, 0
	.loc	4 60 95
	LOAD	$f17, $f5, 8
	LOAD	$f16, $f5, 2
	.loc	4 60 79
	LOAD	$14, $f5, 7
	LOAD	$10, $f5, 1
	.loc	4 60 63
	LOAD	$f15, $f5, 6
	LOAD	$24, $f5, 3
	.loc	4 22 104
	sub_s	$12, $f17, $f16
	.loc	4 22 93
	sub_s	$14, $14, $10
	.loc	4 60 79
	LOAD	$27, $f5, 4
	.loc	4 22 82
	sub_s	$15, $f15, $25
	.loc	4 30 21
	mul_s	$f0, $18, $12
	.loc	4 30 33
	mul_s	$f7, $f14, $14
	.loc	4 30 44
	mul_s	$f6, $f14, $15
	.loc	4 30 56
	mul_s	$f10, $9, $12
	.loc	4 60 95
	LOAD	$5, $f5, 5
	.loc	4 22 82
	sub_s	$1, $24, $25
	.loc	4 30 33
	sub_s	$f0, $f0, $f7
	.loc	4 22 93
	sub_s	$27, $27, $10
	.loc	4 30 56
	sub_s	$f6, $f6, $f10
	.loc	4 30 67
	mul_s	$24, $9, $14
	.loc	4 30 79
	mul_s	$f10, $18, $15
	.loc	4 26 73
	mul_s	$f7, $1, $f0
	.loc	4 26 85
	mul_s	$f15, $27, $f6
	.loc	4 22 104
	sub_s	$5, $5, $f16
	.loc	4 30 79
	sub_s	$f17, $24, $f10
	.loc	4 26 85
	add_s	$24, $f7, $f15
	.loc	4 26 97
	mul_s	$f7, $5, $f17
	add_s	$24, $24, $f7
	.loc	6 97 15
	and_m	$f7, $24, $4
	.loc	6 18 26
	c_olt_s	$f7, $f2
	bc1f	.trax_main.40
	move	$f15, $f1
.trax_main.39:
	j	.trax_main.49.d
	c_olt_s	$f15, $20
.trax_main.40:
	FPINV	$24, $24
	.loc	4 22 82
	sub_s	$25, $26, $25
	.loc	4 22 93
	sub_s	$10, $f8, $10
	.loc	4 26 73
	mul_s	$f7, $25, $f0
	.loc	4 26 85
	mul_s	$f6, $10, $f6
	.loc	4 22 104
	sub_s	$f0, $f13, $f16
	.loc	4 26 85
	add_s	$f6, $f7, $f6
	.loc	4 26 97
	mul_s	$f7, $f0, $f17
	add_s	$f6, $f6, $f7
	.loc	6 101 32
	mul_s	$f16, $f6, $24
	.loc	6 102 13
	c_olt_s	$f16, $zero
	bc1f	.trax_main.42
	move	$f15, $f1
.trax_main.41:
	j	.trax_main.49
	nop
.trax_main.42:
	.loc	6 102 25
	c_olt_s	$f18, $f16
	bc1f	.trax_main.44
	move	$f15, $f1
.trax_main.43:
	j	.trax_main.49
	nop
.trax_main.44:
	.loc	4 30 21
	mul_s	$f6, $10, $5
	.loc	4 30 33
	mul_s	$f7, $f0, $27
	.loc	4 30 44
	mul_s	$f0, $f0, $1
	.loc	4 30 56
	mul_s	$5, $25, $5
	.loc	4 30 33
	sub_s	$f17, $f6, $f7
	.loc	4 30 56
	sub_s	$5, $f0, $5
	.loc	4 30 67
	mul_s	$25, $25, $27
	.loc	4 30 79
	mul_s	$10, $10, $1
	.loc	4 26 73
	mul_s	$27, $9, $f17
	.loc	4 26 85
	mul_s	$1, $18, $5
	.loc	4 30 79
	sub_s	$10, $25, $10
	.loc	4 26 85
	add_s	$25, $27, $1
	.loc	4 26 97
	mul_s	$27, $f14, $10
	add_s	$25, $25, $27
	.loc	6 105 35
	mul_s	$25, $25, $24
	.loc	6 106 13
	c_olt_s	$25, $zero
	bc1f	.trax_main.46
	move	$f15, $f1
.trax_main.45:
	j	.trax_main.49
	nop
.trax_main.46:
	.loc	6 106 25
	add_s	$25, $f16, $25
	.loc	6 106 29
	c_olt_s	$f18, $25
	bc1f	.trax_main.48
	move	$f15, $f1
.trax_main.47:
	j	.trax_main.49
	nop
.trax_main.48:
	.loc	4 26 73
	mul_s	$15, $15, $f17
	.loc	4 26 85
	mul_s	$14, $14, $5
	.loc	4 26 97
	mul_s	$10, $12, $10
	.loc	4 26 85
	add_s	$12, $15, $14
	.loc	4 26 97
	add_s	$10, $12, $10
	.loc	6 108 32
	mul_s	$10, $10, $24
	c_olt_s	$10, $20
	move	$f15, $f1
	movt	$f15, $10, $fcc0
	c_olt_s	$zero, $10
	movf	$f15, $f1, $fcc0
.trax_main.49:
	c_olt_s	$f15, $20
.trax_main.49.d:
	addiu	$f11, $f11, 1
	FPMIN	$20, $f15, $20
	movt	$2, $f5, $fcc0
	.loc	6 116 25
	bne	$f11, $8, .trax_main.38
	addiu	$f5, $f5, 11
.trax_main.54:
	.loc	9 60 23
	beqz	$fp, .trax_main.59
	addiu	$fp, $fp, -1
.trax_main.56:
	sll	$f5, $fp, 2
	.loc	9 63 25
	addu	$f6, $13, $f5
	lw	$f6, 0($f6)
	.loc	9 63 31
	c_olt_s	$f6, $20
	bc1f	.trax_main.54
	.loc	9 66 27
	addu	$f5, $f19, $f5
.trax_main.58:
	j	.trax_main.18
	lw	$f11, 0($f5)
.trax_main.59:
	.loc	1 60 29
	bgez	$2, .trax_main.61.d
	move	$f28, $f21
.trax_main.60:
	lw	$1, 68($sp)
	lw	$f10, 12($sp)
	.loc	4 23 82
	mul_s	$12, $f10, $1
	lw	$f5, 64($sp)
	lw	$f27, 16($sp)
	.loc	4 23 93
	mul_s	$13, $f27, $f5
	lw	$15, 60($sp)
	lw	$f24, 20($sp)
	.loc	4 23 104
	mul_s	$10, $f24, $15
	lw	$f28, 28($sp)
	.loc	4 21 82
	add_s	$f28, $f28, $12
	sw	$f28, 28($sp)
	.loc	4 21 93
	add_s	$f29, $f29, $13
	move	$f28, $f21
	.loc	4 21 104
	add_s	$f28, $f28, $10
	lw	$8, 84($sp)
	lw	$12, 4($sp)
	lw	$25, 28($sp)
	move	$f6, $f22
	lw	$f11, 80($sp)
	lw	$f12, 72($sp)
	.loc	1 61 68
	j	.trax_main.122
	lw	$f19, 76($sp)
.trax_main.61:
	move	$f28, $f21
.trax_main.61.d:
	.loc	4 60 79
	LOAD	$10, $2, 4
	LOAD	$8, $2, 1
	.loc	4 60 95
	LOAD	$12, $2, 8
	LOAD	$13, $2, 2
	LOAD	$14, $2, 5
	.loc	4 60 79
	LOAD	$15, $2, 7
	.loc	4 60 63
	LOAD	$24, $2, 6
	LOAD	$25, $2, 0
	LOAD	$1, $2, 3
	.loc	4 22 93
	sub_s	$f16, $10, $8
	.loc	4 22 104
	sub_s	$10, $12, $13
	sub_s	$27, $14, $13
	.loc	4 22 93
	sub_s	$12, $15, $8
	.loc	4 22 82
	sub_s	$13, $24, $25
	sub_s	$14, $1, $25
	.loc	4 30 21
	mul_s	$8, $f16, $10
	.loc	4 30 33
	mul_s	$15, $27, $12
	.loc	4 30 44
	mul_s	$24, $27, $13
	.loc	4 30 56
	mul_s	$10, $14, $10
	.loc	4 30 33
	sub_s	$8, $8, $15
	.loc	4 30 56
	sub_s	$10, $24, $10
	.loc	4 30 67
	mul_s	$12, $14, $12
	.loc	4 30 79
	mul_s	$14, $f16, $13
	.loc	4 26 73
	mul_s	$13, $8, $8
	.loc	4 26 85
	mul_s	$15, $10, $10
	.loc	4 30 79
	sub_s	$12, $12, $14
	.loc	4 26 85
	add_s	$13, $13, $15
	.loc	4 26 97
	mul_s	$14, $12, $12
	add_s	$13, $13, $14
	FPINVSQRT	$13, $13
	.loc	4 24 78
	mul_s	$17, $8, $13
	.loc	4 24 87
	mul_s	$16, $10, $13
	.loc	4 26 73
	mul_s	$8, $17, $9
	.loc	4 26 85
	mul_s	$10, $16, $18
	.loc	4 24 96
	mul_s	$f12, $12, $13
	.loc	4 26 85
	add_s	$8, $8, $10
	.loc	4 26 97
	mul_s	$10, $f12, $f14
	add_s	$8, $8, $10
	.loc	3 25 98
	c_olt_s	$zero, $8
	bc1f	.trax_main.64.d
	.loc	4 36 27
	mul_s	$8, $9, $20
.trax_main.63:
	.loc	4 25 62
	neg_s	$17, $17
	.loc	4 25 68
	neg_s	$16, $16
	.loc	4 25 74
	neg_s	$f12, $f12
.trax_main.64:
	.loc	4 36 27
	mul_s	$8, $9, $20
.trax_main.64.d:
	.loc	4 36 42
	mul_s	$9, $18, $20
	.loc	4 36 27
	add_s	$26, $26, $8
	.loc	4 36 42
	add_s	$f8, $f8, $9
	.loc	4 36 57
	mul_s	$9, $f14, $20
	lw	$24, 112($sp)
	.loc	4 22 82
	sub_s	$8, $24, $26
	lw	$25, 108($sp)
	.loc	4 22 93
	sub_s	$10, $25, $f8
	.loc	4 36 57
	add_s	$f13, $f13, $9
	.loc	4 26 73
	mul_s	$9, $8, $8
	.loc	4 26 85
	mul_s	$13, $10, $10
	lw	$14, 104($sp)
	.loc	4 22 104
	sub_s	$12, $14, $f13
	.loc	4 26 85
	add_s	$9, $9, $13
	.loc	4 26 97
	mul_s	$13, $12, $12
	add_s	$9, $9, $13
	FPINVSQRT	$13, $9
	.loc	4 24 78
	mul_s	$18, $8, $13
	.loc	4 24 87
	mul_s	$f31, $10, $13
	.loc	4 26 73
	mul_s	$8, $17, $18
	.loc	4 26 85
	mul_s	$10, $16, $f31
	.loc	4 24 96
	mul_s	$22, $12, $13
	.loc	4 26 85
	add_s	$8, $8, $10
	.loc	4 26 97
	mul_s	$10, $f12, $22
	add_s	$f14, $8, $10
	.loc	10 60 16
	c_ole_s	$f14, $zero
	bc1f	.trax_main.66
	.loc	4 51 71
	FPSQRT	$9, $9
.trax_main.65:
	move	$f6, $f22
	.loc	10 60 16
	j	.trax_main.117
	move	$f14, $f9
.trax_main.66:
	.loc	6 54 22
	and_m	$8, $18, $4
	.loc	6 54 43
	and_m	$10, $f31, $4
	.loc	6 55 17
	c_olt_s	$10, $8
	bc1f	.trax_main.68
	nop
.trax_main.67:
	and_m	$10, $22, $4
	c_olt_s	$10, $8
	lw	$f17, 100($sp)
	move	$f11, $f17
	.loc	6 55 28
	j	.trax_main.69
	movt	$f11, $f9, $fcc0
.trax_main.68:
	.loc	6 54 64
	and_m	$8, $22, $4
	c_olt_s	$8, $10
	lw	$f0, 88($sp)
	lw	$f17, 100($sp)
	move	$f11, $f17
	movt	$f11, $f0, $fcc0
.trax_main.69:
	FPINV	$19, $22
	FPINV	$20, $f31
	FPINV	$21, $18
	.loc	3 34 29
	and_m	$8, $26, $4
	.loc	3 34 41
	and_m	$10, $f8, $4
	FPMAX	$8, $8, $10
	.loc	3 34 54
	and_m	$10, $f13, $4
	FPMAX	$8, $8, $10
	move	$f6, $f22
	mul_s	$8, $8, $f6
	c_olt_s	$19, $zero
	lw	$f7, 96($sp)
	lw	$f17, 100($sp)
	move	$f20, $f17
	movt	$f20, $f7, $fcc0
	c_olt_s	$20, $zero
	lw	$f0, 88($sp)
	lw	$f15, 92($sp)
	move	$23, $f0
	movt	$23, $f15, $fcc0
	c_olt_s	$21, $zero
	move	$f21, $f9
	movt	$f21, $3, $fcc0
	c_olt_s	$19, $zero
	move	$12, $f9
	movt	$12, $3, $fcc0
	c_olt_s	$20, $zero
	add_s	$10, $8, $f6
	move	$8, $f9
	movt	$8, $3, $fcc0
	subu	$f19, $3, $f21
	subu	$fp, $f15, $8
	.loc	8 35 75
	addu	$8, $11, $f19
	.loc	4 36 27
	mul_s	$13, $17, $10
	subu	$f22, $f7, $12
	.loc	8 36 79
	addu	$12, $11, $fp
	.loc	8 35 75
	LOAD	$8, $8, 0
	.loc	4 36 42
	mul_s	$5, $16, $10
	.loc	8 35 29
	addu	$27, $11, $f21
	.loc	8 37 79
	addu	$14, $11, $f22
	.loc	8 36 79
	LOAD	$12, $12, 0
	.loc	4 36 57
	mul_s	$f5, $f12, $10
	.loc	8 36 34
	addu	$f7, $11, $23
	.loc	8 35 29
	LOAD	$f0, $27, 0
	.loc	4 36 27
	add_s	$f30, $26, $13
	.loc	8 37 79
	LOAD	$14, $14, 0
	.loc	8 37 34
	addu	$f15, $11, $f20
	.loc	8 36 34
	LOAD	$f7, $f7, 0
	.loc	4 36 42
	add_s	$13, $f8, $5
	.loc	8 37 34
	LOAD	$f11, $f15, 0
	.loc	4 36 57
	add_s	$f25, $f13, $f5
	.loc	8 35 81
	sub_s	$10, $8, $f30
	.loc	8 36 85
	sub_s	$15, $12, $13
	.loc	8 35 35
	sub_s	$f5, $f0, $f30
	.loc	8 37 85
	sub_s	$5, $14, $f25
	.loc	8 35 92
	mul_s	$14, $10, $21
	.loc	8 36 39
	sub_s	$f15, $f7, $13
	.loc	8 36 96
	mul_s	$15, $15, $20
	.loc	8 37 39
	sub_s	$f17, $f11, $f25
	.loc	8 35 46
	mul_s	$f11, $f5, $21
	.loc	8 37 96
	mul_s	$24, $5, $19
	FPMIN	$27, $14, $f1
	.loc	8 36 50
	mul_s	$f15, $f15, $20
	.loc	5 8 16
	FPMIN	$27, $15, $27
	.loc	8 37 50
	mul_s	$f16, $f17, $19
	FPMAX	$f17, $f11, $f4
	.loc	5 8 16
	FPMIN	$27, $24, $27
	FPMAX	$f15, $f15, $f17
	mul_s	$27, $27, $f3
	FPMAX	$f11, $f16, $f15
	.loc	8 41 23
	c_ole_s	$f11, $27
	bc1t	.trax_main.71.d
	c_olt_s	$f11, $9
.trax_main.70:
	j	.trax_main.72
	move	$f11, $f1
.trax_main.71:
	c_olt_s	$f11, $9
.trax_main.71.d:
	movf	$f11, $f1, $fcc0
	c_ole_s	$zero, $27
	movf	$f11, $f1, $fcc0
.trax_main.72:
	.loc	5 8 16
	c_ole_s	$f1, $f11
	bc1f	.trax_main.74
	.loc	9 88 39
	addiu	$8, $sp, 708
.trax_main.73:
	.loc	5 8 16
	j	.trax_main.115
	move	$8, $f9
.trax_main.74:
	move	$14, $f9
	move	$f23, $f9
.trax_main.75:
	sll	$f5, $14, 3
	.loc	9 81 30
	addu	$10, $11, $f5
	.loc	9 82 27
	LOAD	$12, $10, 6
	.loc	9 84 21
	bgez	$12, .trax_main.93
	nop
.trax_main.76:
	LOAD	$12, $10, 7
	sll	$f7, $12, 3
	.loc	9 85 51
	addu	$14, $11, $f7
	.loc	8 35 75
	addu	$15, $14, $f19
	.loc	8 36 79
	addu	$27, $14, $fp
	.loc	8 35 75
	LOAD	$15, $15, 0
	.loc	8 35 29
	addu	$f5, $14, $f21
	.loc	8 37 79
	addu	$f0, $14, $f22
	.loc	8 36 79
	LOAD	$5, $27, 0
	.loc	8 36 34
	addu	$f11, $14, $23
	.loc	8 35 29
	LOAD	$f7, $f5, 0
	.loc	8 37 79
	LOAD	$f0, $f0, 0
	.loc	8 37 34
	addu	$f16, $14, $f20
	.loc	8 36 34
	LOAD	$f15, $f11, 0
	.loc	8 37 34
	LOAD	$f17, $f16, 0
	.loc	8 35 81
	sub_s	$f11, $15, $f30
	.loc	8 36 85
	sub_s	$f5, $5, $13
	.loc	8 35 35
	sub_s	$f16, $f7, $f30
	.loc	8 37 85
	sub_s	$f7, $f0, $f25
	.loc	8 35 92
	mul_s	$f0, $f11, $21
	.loc	8 36 39
	sub_s	$14, $f15, $13
	.loc	8 36 96
	mul_s	$f5, $f5, $20
	.loc	8 37 39
	sub_s	$10, $f17, $f25
	.loc	8 35 46
	mul_s	$15, $f16, $21
	.loc	8 37 96
	mul_s	$f7, $f7, $19
	FPMIN	$f10, $f0, $f1
	.loc	8 36 50
	mul_s	$14, $14, $20
	.loc	5 8 16
	FPMIN	$f5, $f5, $f10
	.loc	8 37 50
	mul_s	$10, $10, $19
	FPMAX	$15, $15, $f4
	.loc	5 8 16
	FPMIN	$f5, $f7, $f5
	FPMAX	$14, $14, $15
	mul_s	$f5, $f5, $f3
	FPMAX	$f11, $10, $14
	.loc	8 41 23
	c_ole_s	$f11, $f5
	bc1t	.trax_main.78.d
	c_olt_s	$f11, $9
.trax_main.77:
	j	.trax_main.79
	move	$f11, $f1
.trax_main.78:
	c_olt_s	$f11, $9
.trax_main.78.d:
	movf	$f11, $f1, $fcc0
	c_ole_s	$zero, $f5
	movf	$f11, $f1, $fcc0
.trax_main.79:
	addiu	$14, $12, 1
	sll	$f15, $14, 3
	.loc	9 86 60
	addu	$10, $11, $f15
	.loc	8 35 75
	addu	$15, $10, $f19
	.loc	8 36 79
	addu	$24, $10, $fp
	.loc	8 35 75
	LOAD	$15, $15, 0
	.loc	8 35 29
	addu	$f7, $10, $f21
	.loc	8 37 79
	addu	$5, $10, $f22
	.loc	8 36 79
	LOAD	$27, $24, 0
	.loc	8 36 34
	addu	$f16, $10, $23
	.loc	8 35 29
	LOAD	$f15, $f7, 0
	.loc	8 37 79
	LOAD	$f0, $5, 0
	.loc	8 37 34
	addu	$10, $10, $f20
	.loc	8 36 34
	LOAD	$f16, $f16, 0
	.loc	8 37 34
	LOAD	$10, $10, 0
	.loc	8 35 81
	sub_s	$1, $15, $f30
	.loc	8 36 85
	sub_s	$f7, $27, $13
	.loc	8 35 35
	sub_s	$f15, $f15, $f30
	.loc	8 37 85
	sub_s	$f5, $f0, $f25
	.loc	8 35 92
	mul_s	$5, $1, $21
	.loc	8 36 39
	sub_s	$15, $f16, $13
	.loc	8 36 96
	mul_s	$f0, $f7, $20
	.loc	8 37 39
	sub_s	$10, $10, $f25
	.loc	8 35 46
	mul_s	$24, $f15, $21
	.loc	8 37 96
	mul_s	$f5, $f5, $19
	FPMIN	$f7, $5, $f1
	.loc	8 36 50
	mul_s	$15, $15, $20
	.loc	5 8 16
	FPMIN	$f0, $f0, $f7
	.loc	8 37 50
	mul_s	$10, $10, $19
	FPMAX	$24, $24, $f4
	.loc	5 8 16
	FPMIN	$f0, $f5, $f0
	FPMAX	$15, $15, $24
	mul_s	$f0, $f0, $f3
	FPMAX	$10, $10, $15
	.loc	8 41 23
	c_ole_s	$10, $f0
	bc1t	.trax_main.81.d
	c_olt_s	$10, $9
.trax_main.80:
	j	.trax_main.82
	move	$10, $f1
.trax_main.81:
	c_olt_s	$10, $9
.trax_main.81.d:
	movf	$10, $f1, $fcc0
	c_ole_s	$zero, $f0
	movf	$10, $f1, $fcc0
.trax_main.82:
	.loc	9 87 17
	c_olt_s	$f11, $f1
	bc1f	.trax_main.87
	.loc	9 87 23
	c_olt_s	$10, $f1
.trax_main.84:
	bc1f	.trax_main.87
	sll	$f10, $f23, 2
.trax_main.86:
	.loc	9 88 23
	addu	$f10, $8, $f10
	sw	$14, 0($f10)
	addiu	$f23, $f23, 1
	.loc	9 89 24
	j	.trax_main.75
	move	$14, $12
.trax_main.87:
	.loc	9 92 17
	c_olt_s	$f11, $f1
	bc1t	.trax_main.92
	.loc	9 92 23
	c_olt_s	$10, $f1
.trax_main.89:
	bc1f	.trax_main.112
	nop
.trax_main.92:
	c_olt_s	$f11, $f1
	.loc	9 93 24
	j	.trax_main.75
	movt	$14, $12, $fcc0
.trax_main.93:
	.loc	9 97 33
	blez	$12, .trax_main.112
	.loc	9 83 27
	LOAD	$f11, $10, 7
.trax_main.94:
	move	$f16, $f9
.trax_main.96:
	.loc	4 60 63
	LOAD	$25, $f11, 0
	.loc	4 60 95
	LOAD	$14, $f11, 8
	LOAD	$15, $f11, 2
	.loc	4 60 79
	LOAD	$24, $f11, 7
	LOAD	$5, $f11, 1
	.loc	4 60 63
	LOAD	$f17, $f11, 6
	LOAD	$10, $f11, 3
	.loc	4 22 104
	sub_s	$14, $14, $15
	.loc	4 22 93
	sub_s	$27, $24, $5
	.loc	4 60 79
	LOAD	$f0, $f11, 4
	.loc	4 22 82
	sub_s	$1, $f17, $25
	.loc	4 30 21
	mul_s	$f7, $f31, $14
	.loc	4 30 33
	mul_s	$f17, $22, $27
	.loc	4 30 44
	mul_s	$f15, $22, $1
	.loc	4 30 56
	mul_s	$f24, $18, $14
	.loc	4 60 95
	LOAD	$f5, $f11, 5
	.loc	4 22 82
	sub_s	$24, $10, $25
	.loc	4 30 33
	sub_s	$f7, $f7, $f17
	.loc	4 22 93
	sub_s	$10, $f0, $5
	.loc	4 30 56
	sub_s	$f15, $f15, $f24
	.loc	4 30 67
	mul_s	$f17, $18, $27
	.loc	4 30 79
	mul_s	$f27, $f31, $1
	.loc	4 26 73
	mul_s	$f24, $24, $f7
	.loc	4 26 85
	mul_s	$f10, $10, $f15
	.loc	4 22 104
	sub_s	$f0, $f5, $15
	.loc	4 30 79
	sub_s	$f17, $f17, $f27
	.loc	4 26 85
	add_s	$f5, $f24, $f10
	.loc	4 26 97
	mul_s	$f10, $f0, $f17
	add_s	$f5, $f5, $f10
	.loc	6 97 15
	and_m	$f10, $f5, $4
	.loc	6 18 26
	c_olt_s	$f10, $f2
	bc1f	.trax_main.98.d
	FPINV	$f5, $f5
.trax_main.97:
	j	.trax_main.107
	move	$10, $f1
.trax_main.98:
	FPINV	$f5, $f5
.trax_main.98.d:
	.loc	4 22 82
	sub_s	$25, $f30, $25
	.loc	4 22 93
	sub_s	$5, $13, $5
	.loc	4 26 73
	mul_s	$f10, $25, $f7
	.loc	4 26 85
	mul_s	$f15, $5, $f15
	.loc	4 22 104
	sub_s	$f7, $f25, $15
	.loc	4 26 85
	add_s	$15, $f10, $f15
	.loc	4 26 97
	mul_s	$f10, $f7, $f17
	add_s	$15, $15, $f10
	.loc	6 101 32
	mul_s	$15, $15, $f5
	.loc	6 102 13
	c_olt_s	$15, $zero
	bc1f	.trax_main.100.d
	.loc	6 102 25
	c_olt_s	$f18, $15
.trax_main.99:
	.loc	6 102 13
	j	.trax_main.107
	move	$10, $f1
.trax_main.100:
	.loc	6 102 25
	c_olt_s	$f18, $15
.trax_main.100.d:
	bc1f	.trax_main.102.d
	.loc	4 30 21
	mul_s	$f15, $5, $f0
.trax_main.101:
	.loc	6 102 25
	j	.trax_main.107
	move	$10, $f1
.trax_main.102:
	.loc	4 30 21
	mul_s	$f15, $5, $f0
.trax_main.102.d:
	.loc	4 30 33
	mul_s	$f10, $f7, $10
	.loc	4 30 44
	mul_s	$f7, $f7, $24
	.loc	4 30 56
	mul_s	$f0, $25, $f0
	.loc	4 30 33
	sub_s	$f15, $f15, $f10
	.loc	4 30 56
	sub_s	$f0, $f7, $f0
	.loc	4 30 67
	mul_s	$10, $25, $10
	.loc	4 30 79
	mul_s	$25, $5, $24
	.loc	4 26 73
	mul_s	$24, $18, $f15
	.loc	4 26 85
	mul_s	$5, $f31, $f0
	.loc	4 30 79
	sub_s	$f17, $10, $25
	.loc	4 26 85
	add_s	$10, $24, $5
	.loc	4 26 97
	mul_s	$24, $22, $f17
	add_s	$10, $10, $24
	.loc	6 105 35
	mul_s	$10, $10, $f5
	.loc	6 106 13
	c_olt_s	$10, $zero
	bc1f	.trax_main.104.d
	.loc	6 106 25
	add_s	$10, $15, $10
.trax_main.103:
	.loc	6 106 13
	j	.trax_main.107
	move	$10, $f1
.trax_main.104:
	.loc	6 106 25
	add_s	$10, $15, $10
.trax_main.104.d:
	.loc	6 106 29
	c_olt_s	$f18, $10
	bc1f	.trax_main.106
	move	$10, $f1
.trax_main.105:
	j	.trax_main.107.d
	.loc	5 8 16
	c_olt_s	$10, $f1
.trax_main.106:
	.loc	4 26 73
	mul_s	$10, $1, $f15
	.loc	4 26 85
	mul_s	$15, $27, $f0
	.loc	4 26 97
	mul_s	$14, $14, $f17
	.loc	4 26 85
	add_s	$10, $10, $15
	.loc	4 26 97
	add_s	$10, $10, $14
	.loc	6 108 32
	mul_s	$14, $10, $f5
	c_olt_s	$14, $9
	move	$10, $f1
	movt	$10, $14, $fcc0
	c_olt_s	$zero, $14
	movf	$10, $f1, $fcc0
.trax_main.107:
	.loc	5 8 16
	c_olt_s	$10, $f1
.trax_main.107.d:
	bc1f	.trax_main.109.d
	addiu	$f16, $f16, 1
.trax_main.108:
	j	.trax_main.115
	lw	$8, 88($sp)
.trax_main.109:
	addiu	$f16, $f16, 1
.trax_main.109.d:
	.loc	9 97 33
	bne	$f16, $12, .trax_main.96
	addiu	$f11, $f11, 11
.trax_main.112:
	.loc	9 102 19
	bnez	$f23, .trax_main.114.d
	.loc	9 104 22
	addiu	$f23, $f23, -1
.trax_main.113:
	.loc	9 102 19
	j	.trax_main.115
	move	$8, $f9
.trax_main.114:
	.loc	9 104 22
	addiu	$f23, $f23, -1
.trax_main.114.d:
	sll	$10, $f23, 2
	addu	$10, $8, $10
	j	.trax_main.75
	lw	$14, 0($10)
.trax_main.115:
	movn	$f14, $f9, $8
.trax_main.117:
	sll	$8, $f26, 13
	.loc	7 36 15
	xor_m	$8, $f26, $8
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
	sll	$10, $9, 5
	.loc	7 38 15
	xor_m	$f26, $9, $10
	srl_m	$8, $8, 8
	srl_m	$9, $f26, 8
	.loc	7 40 30
	cvt_s_w	$8, $8
	cvt_s_w	$9, $9
	mul_s	$8, $8, $7
	mul_s	$9, $9, $7
	mul_s	$8, $6, $8
	mul_s	$10, $6, $9
	sub_s	$9, $8, $f18
	sub_s	$12, $10, $f18
	.loc	1 32 17
	mul_s	$8, $9, $9
	.loc	1 32 25
	mul_s	$10, $12, $12
	add_s	$5, $8, $10
	.loc	1 33 19
	c_ole_s	$f18, $5
	bc1t	.trax_main.117
	.loc	1 36 27
	and_m	$f19, $17, $4
.trax_main.119:
	lw	$8, 84($sp)
	c_olt_s	$8, $f19
	move	$f15, $f9
	movt	$f15, $f18, $fcc0
	move	$f16, $f18
	movt	$f16, $f9, $fcc0
	.loc	4 30 21
	mul_s	$10, $f15, $f12
	mul_s	$13, $zero, $16
	mul_s	$14, $zero, $17
	.loc	4 30 56
	mul_s	$24, $f16, $f12
	.loc	4 30 33
	sub_s	$15, $10, $13
	.loc	4 30 56
	sub_s	$10, $14, $24
	.loc	4 30 67
	mul_s	$13, $f16, $16
	.loc	4 30 79
	mul_s	$24, $f15, $17
	.loc	4 26 73
	mul_s	$14, $15, $15
	.loc	4 26 85
	mul_s	$25, $10, $10
	.loc	4 30 79
	sub_s	$24, $13, $24
	.loc	4 26 85
	add_s	$13, $14, $25
	.loc	4 26 97
	mul_s	$14, $24, $24
	sub_s	$f15, $f18, $5
	add_s	$13, $13, $14
	.loc	1 34 28
	FPSQRT	$1, $f15
	FPINVSQRT	$27, $13
	.loc	6 33 54
	LOAD	$13, $2, 10
	and_m	$5, $26, $4
	and_m	$f0, $f8, $4
	FPMAX	$5, $5, $f0
	lw	$f11, 80($sp)
	mul	$14, $13, $f11
	lw	$f19, 76($sp)
	.loc	3 18 90
	addu	$13, $f19, $14
	and_m	$f0, $f13, $4
	.loc	4 60 63
	LOAD	$25, $13, 4
	.loc	4 60 79
	LOAD	$14, $13, 5
	.loc	4 60 95
	LOAD	$13, $13, 6
	FPMAX	$f5, $5, $f0
	mul_s	$f0, $f5, $f6
	lw	$f5, 12($sp)
	.loc	4 23 82
	mul_s	$f5, $f5, $25
	add_s	$f16, $f0, $f6
	.loc	4 24 78
	mul_s	$25, $17, $1
	mul_s	$f17, $15, $27
	.loc	4 24 96
	mul_s	$15, $24, $27
	.loc	4 24 87
	mul_s	$10, $10, $27
	.loc	4 30 21
	mul_s	$24, $16, $15
	.loc	4 30 33
	mul_s	$27, $f12, $10
	.loc	4 30 44
	mul_s	$5, $f12, $f17
	.loc	4 30 56
	mul_s	$f0, $17, $15
	.loc	4 30 33
	sub_s	$2, $24, $27
	.loc	4 30 56
	sub_s	$24, $5, $f0
	.loc	4 30 67
	mul_s	$27, $17, $10
	.loc	4 30 79
	mul_s	$f0, $16, $f17
	.loc	4 24 78
	mul_s	$5, $f17, $9
	mul_s	$2, $2, $12
	.loc	4 24 87
	mul_s	$f7, $10, $9
	mul_s	$24, $24, $12
	.loc	4 30 79
	sub_s	$27, $27, $f0
	.loc	4 21 82
	add_s	$10, $5, $2
	.loc	4 21 93
	add_s	$24, $f7, $24
	.loc	4 24 87
	mul_s	$2, $16, $1
	.loc	4 24 96
	mul_s	$15, $15, $9
	mul_s	$12, $27, $12
	.loc	4 21 82
	add_s	$9, $10, $25
	.loc	4 21 93
	add_s	$10, $24, $2
	.loc	4 21 104
	add_s	$12, $15, $12
	.loc	4 24 96
	mul_s	$24, $f12, $1
	.loc	4 26 73
	mul_s	$15, $9, $9
	.loc	4 26 85
	mul_s	$25, $10, $10
	.loc	4 21 104
	add_s	$12, $12, $24
	.loc	4 26 85
	add_s	$15, $15, $25
	.loc	4 26 97
	mul_s	$24, $12, $12
	lw	$f0, 16($sp)
	.loc	4 23 93
	mul_s	$f0, $f0, $14
	.loc	4 26 97
	add_s	$15, $15, $24
	lw	$14, 20($sp)
	.loc	4 23 104
	mul_s	$14, $14, $13
	FPINVSQRT	$13, $15
	mul_s	$15, $17, $f16
	mul_s	$24, $16, $f16
	mul_s	$25, $f12, $f16
	.loc	4 24 78
	mul_s	$27, $f5, $f14
	.loc	4 24 87
	mul_s	$1, $f0, $f14
	.loc	4 24 96
	mul_s	$2, $14, $f14
	lw	$5, 24($sp)
	addiu	$5, $5, 1
	add_s	$26, $26, $15
	add_s	$f8, $f8, $24
	add_s	$f13, $f13, $25
	lw	$25, 28($sp)
	.loc	4 21 82
	add_s	$25, $25, $27
	.loc	4 21 93
	add_s	$f29, $f29, $1
	.loc	4 21 104
	add_s	$f28, $f28, $2
	lw	$f12, 72($sp)
	.loc	1 58 43
	slt	$15, $5, $f12
	.loc	4 24 78
	mul_s	$9, $9, $13
	.loc	4 24 87
	mul_s	$18, $10, $13
	.loc	1 58 43
	beqz	$15, .trax_main.121
	.loc	4 24 96
	mul_s	$f14, $12, $13
.trax_main.120:
	move	$f21, $f28
	move	$f22, $f6
	sw	$f5, 12($sp)
	sw	$f0, 16($sp)
	sw	$14, 20($sp)
	sw	$5, 24($sp)
	sw	$25, 28($sp)
	sw	$f12, 72($sp)
	sw	$f19, 76($sp)
	sw	$f11, 80($sp)
	.loc	1 58 43
	j	.trax_main.9
	sw	$8, 84($sp)
.trax_main.121:
	lw	$12, 4($sp)
.trax_main.122:
	addiu	$12, $12, 1
	lw	$13, 32($sp)
	.loc	4 21 82
	add_s	$13, $13, $25
	lw	$f30, 36($sp)
	.loc	4 21 93
	add_s	$f30, $f30, $f29
	lw	$f22, 40($sp)
	.loc	4 21 104
	add_s	$f22, $f22, $f28
	lw	$5, 8($sp)
	lw	$9, 56($sp)
	.loc	1 52 29
	slt	$f17, $12, $9
	beqz	$f17, .trax_main.124
	addiu	$5, $5, 6271
.trax_main.123:
	sw	$8, 84($sp)
	sw	$f11, 80($sp)
	sw	$f19, 76($sp)
	sw	$f12, 72($sp)
	sw	$f22, 40($sp)
	sw	$f30, 36($sp)
	sw	$13, 32($sp)
	sw	$12, 4($sp)
	move	$f22, $f6
	j	.trax_main.6
	move	$12, $5
.trax_main.124:
	lw	$24, 52($sp)
.trax_main.125:
	FPINV	$f7, $24
	lw	$26, 0($sp)
	mul	$f13, $26, $3
	lw	$16, 48($sp)
	.loc	4 65 22
	addu	$f5, $16, $f13
	.loc	4 24 78
	mul_s	$f17, $13, $f7
	.loc	4 24 87
	mul_s	$f13, $f30, $f7
	FPMIN	$9, $f17, $f18
	.loc	4 24 96
	mul_s	$f10, $f22, $f7
	FPMAX	$f16, $9, $zero
	FPMIN	$f15, $f13, $f18
	.loc	4 66 20
	STORE	$f5, $f16, 0
	FPMAX	$f16, $f15, $zero
	FPMIN	$f13, $f10, $f18
	.loc	4 67 20
	STORE	$f5, $f16, 1
	FPMAX	$f14, $f13, $zero
	.loc	4 68 20
	STORE	$f5, $f14, 2
	.loc	1 50 69
	ATOMIC_INC	$f7, $zero
	lw	$26, 44($sp)
	move	$f8, $f7
	.loc	1 50 47
	slt	$f14, $f8, $26
	beqz	$f14, .trax_main.128
	sw	$f7, 0($sp)
.trax_main.126:
	move	$f22, $f6
	lw	$f23, 188($sp)
	sw	$26, 44($sp)
	sw	$16, 48($sp)
	sw	$24, 52($sp)
	sw	$f12, 72($sp)
	sw	$f19, 76($sp)
	sw	$f11, 80($sp)
	j	.trax_main.3
	sw	$8, 84($sp)
.trax_main.128:
	jr	$ra
	addiu	$sp, $sp, 968
.TRaX_INIT:
