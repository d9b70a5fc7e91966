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
	ATOMIC_INC	$27, $zero
	sw	$27, 0($sp)
	.loc	2 91 50
	LOAD	$f4, $zero, 10
	.loc	2 92 49
	LOAD	$7, $zero, 12
	.loc	3 22 67
	LOAD	$6, $zero, 11
	.loc	2 84 48
	LOAD	$f14, $zero, 1
	sw	$f14, 184($sp)
	.loc	2 85 48
	LOAD	$f2, $zero, 4
	.loc	2 95 54
	LOAD	$11, $zero, 17
	sw	$11, 56($sp)
	.loc	2 96 52
	LOAD	$f0, $zero, 16
	sw	$f0, 72($sp)
	.loc	4 60 63
	LOAD	$13, $f4, 0
	sw	$13, 120($sp)
	.loc	4 60 79
	LOAD	$14, $f4, 1
	sw	$14, 124($sp)
	.loc	4 60 95
	LOAD	$f18, $f4, 2
	sw	$f18, 128($sp)
	sw	$f4, 188($sp)
	.loc	2 86 53
	LOAD	$9, $zero, 2
	sw	$9, 172($sp)
	.loc	2 87 53
	LOAD	$8, $zero, 5
	sw	$8, 160($sp)
	.loc	2 89 47
	LOAD	$26, $zero, 8
	.loc	4 60 63
	LOAD	$f16, $7, 0
	sw	$f16, 112($sp)
	.loc	4 60 79
	LOAD	$f8, $7, 1
	sw	$f8, 108($sp)
	.loc	4 60 95
	LOAD	$f7, $7, 2
	sw	$f7, 104($sp)
	.loc	2 90 53
	LOAD	$f11, $zero, 9
	sw	$f11, 76($sp)
	.loc	4 60 63
	LOAD	$24, $6, 0
	sw	$24, 68($sp)
	.loc	4 60 79
	LOAD	$25, $6, 1
	sw	$25, 64($sp)
	.loc	4 60 95
	LOAD	$f3, $6, 2
	sw	$f3, 60($sp)
	.loc	2 88 55
	LOAD	$16, $zero, 7
	sw	$16, 48($sp)
	.loc	1 50 47
	mul	$8, $f14, $f2
	sw	$8, 44($sp)
	LOADIMM	$f15, 1065353216
	LOADIMM	$2, 3
	LOADIMM	$3, 1900671690
	LOADIMM	$15, 25
	sw	$15, 80($sp)
	LOADIMM	$f10, 0
	LOADIMM	$12, 1056964608
	sw	$12, 84($sp)
	.loc	1 36 27
	LOADIMM	$f17, 2147483647
	LOADIMM	$f13, 897988541
	move	$f23, $f13
	LOADIMM	$5, 1073741824
	LOADIMM	$6, 864026624
	LOADIMM	$f5, 1065353219
	LOADIMM	$7, -246811958
	.loc	5 8 16
	LOADIMM	$4, 1
	sw	$4, 88($sp)
	.loc	6 18 26
	LOADIMM	$f12, 730643660
	LOADIMM	$f1, 4
	sw	$f1, 92($sp)
	LOADIMM	$f19, 5
	sw	$f19, 96($sp)
	LOADIMM	$f11, 2
	sw	$f11, 100($sp)
	LOADIMM	$f6, -2073254261
	sw	$f6, 176($sp)
	LOADIMM	$1, 2146121005
	sw	$1, 180($sp)
	LOADIMM	$f9, 9781
	sw	$f9, 192($sp)
	.loc	1 74 69
	cvt_s_w	$f25, $11
	.loc	1 50 47
	slt	$9, $27, $8
	beqz	$9, .trax_main.137
	sw	$f25, 52($sp)
.trax_main.1:
	lw	$f21, 188($sp)
.trax_main.3:
	.loc	4 60 63
	LOAD	$18, $f21, 12
	sw	$18, 164($sp)
	LOAD	$19, $f21, 15
	sw	$19, 168($sp)
	LOAD	$21, $f21, 18
	sw	$21, 156($sp)
	.loc	4 60 79
	LOAD	$19, $f21, 13
	sw	$19, 148($sp)
	LOAD	$f14, $f21, 16
	sw	$f14, 152($sp)
	LOAD	$21, $f21, 19
	sw	$21, 144($sp)
	.loc	4 60 95
	LOAD	$19, $f21, 14
	sw	$19, 136($sp)
	LOAD	$19, $f21, 17
	sw	$19, 140($sp)
	LOAD	$21, $f21, 20
	lw	$27, 0($sp)
	lw	$f9, 192($sp)
	sw	$21, 132($sp)
	sw	$f21, 188($sp)
	mul	$f4, $27, $f9
	lw	$4, 88($sp)
	sw	$f4, 8($sp)
	.loc	5 25 14
	negu	$f18, $4
	lw	$11, 56($sp)
	.loc	1 52 29
	blez	$11, .trax_main.5
	sw	$f18, 116($sp)
.trax_main.4:
	lw	$f4, 8($sp)
	sw	$f10, 4($sp)
	sw	$f10, 32($sp)
	sw	$f10, 36($sp)
	j	.trax_main.6
	sw	$f10, 40($sp)
.trax_main.5:
	move	$11, $f10
	lw	$15, 84($sp)
	lw	$f0, 72($sp)
	lw	$f4, 80($sp)
	move	$f13, $f23
	lw	$f14, 76($sp)
	lw	$f25, 52($sp)
	move	$f27, $f10
	j	.trax_main.134
	move	$f28, $f10
.trax_main.6:
	addiu	$12, $f4, 1
	sw	$f4, 8($sp)
	srl_m	$14, $12, 16
	.loc	7 17 15
	xor_m	$12, $12, $14
	lw	$1, 180($sp)
	mul	$11, $12, $1
	srl_m	$13, $11, 15
	.loc	7 19 15
	xor_m	$11, $11, $13
	lw	$27, 0($sp)
	lw	$17, 184($sp)
	.loc	1 55 59
	div	$zero, $27, $17
	lw	$f6, 176($sp)
	mul	$11, $11, $f6
	srl_m	$13, $11, 16
	.loc	7 21 15
	xor_m	$12, $11, $13
	ori	$11, $12, 1
	sll	$13, $11, 13
	.loc	7 36 15
	xor_m	$11, $11, $13
	srl_m	$13, $11, 17
	.loc	7 37 15
	xor_m	$11, $11, $13
	sll	$13, $11, 5
	.loc	7 38 15
	xor_m	$8, $11, $13
	sll	$9, $8, 13
	.loc	7 36 15
	xor_m	$9, $8, $9
	srl_m	$10, $9, 17
	.loc	7 37 15
	xor_m	$9, $9, $10
	srl_m	$25, $8, 8
	sll	$8, $9, 5
	.loc	7 40 30
	cvt_s_w	$27, $25
	.loc	7 38 15
	xor_m	$f24, $9, $8
	.loc	1 55 59
	mfhi	$f13
	mul_s	$1, $27, $6
	srl_m	$8, $f24, 8
	.loc	5 62 24
	cvt_s_w	$4, $f13
	.loc	7 40 30
	cvt_s_w	$8, $8
	.loc	1 55 71
	mflo	$15
	.loc	5 62 28
	add_s	$4, $4, $1
	mul_s	$8, $8, $6
	.loc	5 63 24
	cvt_s_w	$9, $15
	mul_s	$f0, $4, $5
	.loc	5 63 28
	add_s	$9, $9, $8
	lw	$15, 172($sp)
	.loc	5 62 41
	mul_s	$f0, $f0, $15
	mul_s	$9, $9, $5
	sub_s	$8, $f0, $f15
	lw	$f2, 160($sp)
	.loc	5 63 41
	mul_s	$10, $9, $f2
	lw	$19, 168($sp)
	.loc	4 24 78
	mul_s	$f0, $19, $8
	sub_s	$9, $10, $f15
	lw	$f14, 152($sp)
	.loc	4 24 87
	mul_s	$10, $f14, $8
	lw	$18, 164($sp)
	.loc	4 21 82
	add_s	$11, $18, $f0
	lw	$21, 156($sp)
	.loc	4 24 78
	mul_s	$13, $21, $9
	lw	$19, 148($sp)
	.loc	4 21 93
	add_s	$10, $19, $10
	lw	$21, 144($sp)
	.loc	4 24 87
	mul_s	$12, $21, $9
	lw	$19, 140($sp)
	.loc	4 24 96
	mul_s	$14, $19, $8
	.loc	4 21 82
	add_s	$8, $11, $13
	.loc	4 21 93
	add_s	$10, $10, $12
	lw	$19, 136($sp)
	.loc	4 21 104
	add_s	$11, $19, $14
	lw	$21, 132($sp)
	.loc	4 24 96
	mul_s	$9, $21, $9
	.loc	4 26 73
	mul_s	$12, $8, $8
	.loc	4 26 85
	mul_s	$14, $10, $10
	.loc	4 21 104
	add_s	$11, $11, $9
	.loc	4 26 85
	add_s	$9, $12, $14
	.loc	4 26 97
	mul_s	$12, $11, $11
	add_s	$9, $9, $12
	FPINVSQRT	$12, $9
	.loc	4 24 78
	mul_s	$9, $8, $12
	.loc	4 24 87
	mul_s	$17, $10, $12
	lw	$f0, 72($sp)
	.loc	1 58 43
	blez	$f0, .trax_main.8
	.loc	4 24 96
	mul_s	$1, $11, $12
.trax_main.7:
	sw	$f0, 72($sp)
	lw	$8, 120($sp)
	lw	$f2, 128($sp)
	lw	$f6, 124($sp)
	move	$f21, $f10
	move	$f31, $f10
	sw	$f15, 12($sp)
	sw	$f15, 16($sp)
	sw	$f15, 20($sp)
	sw	$f10, 24($sp)
	.loc	1 58 43
	j	.trax_main.9
	sw	$f10, 28($sp)
.trax_main.8:
	sw	$f0, 72($sp)
	lw	$11, 32($sp)
	lw	$15, 84($sp)
	move	$24, $f10
	lw	$f4, 80($sp)
	move	$f13, $f23
	lw	$f14, 76($sp)
	move	$f30, $f10
	j	.trax_main.131
	move	$f31, $f10
.trax_main.9:
	.loc	6 54 22
	and_m	$10, $9, $f17
	.loc	6 54 43
	and_m	$11, $17, $f17
	.loc	6 55 17
	c_olt_s	$11, $10
	bc1f	.trax_main.11
	nop
.trax_main.10:
	and_m	$11, $1, $f17
	c_olt_s	$11, $10
	lw	$10, 100($sp)
	move	$f8, $10
	.loc	6 55 28
	j	.trax_main.12
	movt	$f8, $f10, $fcc0
.trax_main.11:
	.loc	6 54 64
	and_m	$10, $1, $f17
	c_olt_s	$10, $11
	lw	$10, 100($sp)
	lw	$f1, 88($sp)
	move	$f8, $10
	movt	$f8, $f1, $fcc0
.trax_main.12:
	FPINV	$f9, $1
	FPINV	$16, $17
	FPINV	$19, $9
	c_olt_s	$f9, $zero
	move	$20, $f10
	movt	$20, $2, $fcc0
	c_olt_s	$16, $zero
	move	$23, $f10
	movt	$23, $2, $fcc0
	c_olt_s	$19, $zero
	move	$fp, $f10
	movt	$fp, $2, $fcc0
	subu	$f25, $2, $fp
	lw	$f19, 92($sp)
	subu	$f20, $f19, $23
	.loc	8 35 75
	addu	$10, $26, $f25
	lw	$14, 96($sp)
	subu	$22, $14, $20
	.loc	8 36 79
	addu	$11, $26, $f20
	.loc	8 35 75
	LOAD	$10, $10, 0
	.loc	8 35 29
	addu	$24, $26, $fp
	.loc	8 37 79
	addu	$12, $26, $22
	.loc	8 36 79
	LOAD	$11, $11, 0
	addu	$4, $26, $23
	.loc	8 35 29
	LOAD	$27, $24, 0
	.loc	8 37 79
	LOAD	$12, $12, 0
	addu	$f1, $26, $20
	.loc	8 36 34
	LOAD	$f0, $4, 1
	.loc	8 37 34
	LOAD	$f3, $f1, 2
	.loc	8 35 81
	sub_s	$10, $10, $8
	.loc	8 36 85
	sub_s	$13, $11, $f6
	.loc	8 35 35
	sub_s	$f1, $27, $8
	.loc	8 37 85
	sub_s	$27, $12, $f2
	.loc	8 35 92
	mul_s	$12, $10, $19
	.loc	8 36 39
	sub_s	$f4, $f0, $f6
	.loc	8 36 96
	mul_s	$13, $13, $16
	.loc	8 37 39
	sub_s	$f11, $f3, $f2
	.loc	8 35 46
	mul_s	$f3, $f1, $19
	.loc	8 37 96
	mul_s	$14, $27, $f9
	FPMIN	$25, $12, $3
	.loc	8 36 50
	mul_s	$f4, $f4, $16
	.loc	5 8 16
	FPMIN	$25, $13, $25
	.loc	8 37 50
	mul_s	$f7, $f11, $f9
	FPMAX	$f8, $f3, $7
	.loc	5 8 16
	FPMIN	$27, $14, $25
	FPMAX	$f8, $f4, $f8
	mul_s	$4, $27, $f5
	FPMAX	$27, $f7, $f8
	.loc	8 41 23
	c_ole_s	$27, $4
	bc1t	.trax_main.14.d
	.loc	8 41 41
	c_ole_s	$zero, $4
.trax_main.13:
	lw	$f18, 116($sp)
	.loc	8 41 23
	j	.trax_main.61
	move	$18, $3
.trax_main.14:
	.loc	8 41 41
	c_ole_s	$zero, $4
.trax_main.14.d:
	bc1t	.trax_main.16.d
	.loc	8 41 58
	c_olt_s	$27, $3
.trax_main.15:
	lw	$f18, 116($sp)
	.loc	8 41 41
	j	.trax_main.61
	move	$18, $3
.trax_main.16:
	.loc	8 41 58
	c_olt_s	$27, $3
.trax_main.16.d:
	bc1t	.trax_main.18.d
	.loc	5 8 16
	c_ole_s	$3, $27
.trax_main.17:
	lw	$f18, 116($sp)
	.loc	8 41 58
	j	.trax_main.61
	move	$18, $3
.trax_main.18:
	.loc	5 8 16
	c_ole_s	$3, $27
.trax_main.18.d:
	bc1f	.trax_main.20.d
	.loc	9 41 57
	addiu	$11, $sp, 196
.trax_main.19:
	lw	$f18, 116($sp)
	.loc	5 8 16
	j	.trax_main.61
	move	$18, $3
.trax_main.20:
	.loc	9 41 57
	addiu	$11, $sp, 196
.trax_main.20.d:
	.loc	9 42 47
	addiu	$f14, $sp, 452
	move	$f7, $f10
	lw	$f18, 116($sp)
	move	$18, $3
	move	$21, $f10
.trax_main.21:
	sll	$f3, $f7, 3
	.loc	9 32 30
	addu	$4, $26, $f3
	.loc	9 33 27
	LOAD	$27, $4, 6
	.loc	9 35 21
	bgez	$27, .trax_main.38
	nop
.trax_main.22:
	LOAD	$27, $4, 7
	sll	$f0, $27, 3
	.loc	9 36 52
	addu	$10, $26, $f0
	.loc	8 35 75
	addu	$f7, $10, $f25
	.loc	8 36 79
	addu	$f11, $10, $f20
	.loc	8 35 75
	LOAD	$12, $f7, 0
	.loc	8 35 29
	addu	$15, $10, $fp
	.loc	8 37 79
	addu	$24, $10, $22
	.loc	8 36 79
	LOAD	$13, $f11, 0
	addu	$25, $10, $23
	.loc	8 35 29
	LOAD	$f0, $15, 0
	.loc	8 37 79
	LOAD	$4, $24, 0
	addu	$f3, $10, $20
	.loc	8 36 34
	LOAD	$f8, $25, 1
	.loc	8 37 34
	LOAD	$f13, $f3, 2
	.loc	8 35 81
	sub_s	$f4, $12, $8
	.loc	8 36 85
	sub_s	$f1, $13, $f6
	.loc	8 35 35
	sub_s	$10, $f0, $8
	.loc	8 37 85
	sub_s	$f0, $4, $f2
	.loc	8 35 92
	mul_s	$4, $f4, $19
	.loc	8 36 39
	sub_s	$f19, $f8, $f6
	.loc	8 36 96
	mul_s	$f1, $f1, $16
	.loc	8 37 39
	sub_s	$f16, $f13, $f2
	.loc	8 35 46
	mul_s	$f13, $10, $19
	.loc	8 37 96
	mul_s	$f0, $f0, $f9
	FPMIN	$4, $4, $3
	.loc	8 36 50
	mul_s	$f19, $f19, $16
	.loc	5 8 16
	FPMIN	$4, $f1, $4
	.loc	8 37 50
	mul_s	$f16, $f16, $f9
	FPMAX	$10, $f13, $7
	.loc	5 8 16
	FPMIN	$f0, $f0, $4
	FPMAX	$f19, $f19, $10
	mul_s	$f0, $f0, $f5
	FPMAX	$12, $f16, $f19
	.loc	8 41 23
	c_ole_s	$12, $f0
	bc1t	.trax_main.24.d
	c_olt_s	$12, $18
.trax_main.23:
	j	.trax_main.25
	move	$12, $3
.trax_main.24:
	c_olt_s	$12, $18
.trax_main.24.d:
	movf	$12, $3, $fcc0
	c_ole_s	$zero, $f0
	movf	$12, $3, $fcc0
.trax_main.25:
	.loc	8 35 75
	LOAD	$10, $f7, 8
	.loc	8 36 79
	LOAD	$13, $f11, 8
	.loc	8 35 29
	LOAD	$f0, $15, 8
	.loc	8 37 79
	LOAD	$4, $24, 8
	.loc	8 36 34
	LOAD	$f4, $25, 9
	.loc	8 37 34
	LOAD	$f7, $f3, 10
	.loc	8 35 81
	sub_s	$14, $10, $8
	.loc	8 36 85
	sub_s	$24, $13, $f6
	.loc	8 35 35
	sub_s	$f3, $f0, $8
	.loc	8 37 85
	sub_s	$4, $4, $f2
	.loc	8 35 92
	mul_s	$14, $14, $19
	.loc	8 36 39
	sub_s	$f11, $f4, $f6
	.loc	8 36 96
	mul_s	$15, $24, $16
	.loc	8 37 39
	sub_s	$f16, $f7, $f2
	.loc	8 35 46
	mul_s	$f8, $f3, $19
	.loc	8 37 96
	mul_s	$24, $4, $f9
	FPMIN	$4, $14, $3
	.loc	8 36 50
	mul_s	$f13, $f11, $16
	.loc	5 8 16
	FPMIN	$4, $15, $4
	.loc	8 37 50
	mul_s	$f11, $f16, $f9
	FPMAX	$f16, $f8, $7
	.loc	5 8 16
	FPMIN	$4, $24, $4
	FPMAX	$f13, $f13, $f16
	mul_s	$4, $4, $f5
	FPMAX	$f19, $f11, $f13
	.loc	8 41 23
	c_ole_s	$f19, $4
	bc1t	.trax_main.27
	addiu	$f7, $27, 1
.trax_main.26:
	j	.trax_main.28
	move	$f19, $3
.trax_main.27:
	c_olt_s	$f19, $18
	movf	$f19, $3, $fcc0
	c_ole_s	$zero, $4
	movf	$f19, $3, $fcc0
.trax_main.28:
	.loc	5 8 16
	c_olt_s	$12, $3
	bc1f	.trax_main.33
	c_olt_s	$f19, $3
.trax_main.30:
	bc1f	.trax_main.33
	c_ole_s	$12, $f19
.trax_main.32:
	sll	$f3, $21, 2
	move	$f8, $27
	movt	$f8, $f7, $fcc0
	.loc	9 41 28
	addu	$f11, $11, $f3
	sw	$f8, 0($f11)
	movt	$12, $f19, $fcc0
	.loc	9 42 25
	addu	$f8, $f14, $f3
	sw	$12, 0($f8)
	movt	$f7, $27, $fcc0
	.loc	9 44 24
	j	.trax_main.21
	addiu	$21, $21, 1
.trax_main.33:
	.loc	5 8 16
	c_olt_s	$12, $3
	bc1f	.trax_main.35.d
	c_olt_s	$f19, $3
.trax_main.34:
	j	.trax_main.21
	move	$f7, $27
.trax_main.35:
	c_olt_s	$f19, $3
.trax_main.35.d:
	bc1t	.trax_main.21
	nop
	j	.trax_main.56
	nop
.trax_main.38:
	.loc	6 116 25
	blez	$27, .trax_main.56
	.loc	9 34 27
	LOAD	$f4, $4, 7
.trax_main.39:
	move	$15, $f10
.trax_main.41:
	.loc	4 60 63
	LOAD	$f8, $f4, 0
	.loc	4 60 95
	LOAD	$13, $f4, 8
	LOAD	$12, $f4, 2
	.loc	4 60 79
	LOAD	$14, $f4, 7
	LOAD	$f0, $f4, 1
	.loc	4 60 63
	LOAD	$24, $f4, 6
	LOAD	$10, $f4, 3
	.loc	4 22 104
	sub_s	$25, $13, $12
	.loc	4 22 93
	sub_s	$f3, $14, $f0
	.loc	4 60 79
	LOAD	$13, $f4, 4
	.loc	4 22 82
	sub_s	$f7, $24, $f8
	.loc	4 30 21
	mul_s	$14, $17, $25
	.loc	4 30 33
	mul_s	$f11, $1, $f3
	.loc	4 30 44
	mul_s	$f1, $1, $f7
	.loc	4 30 56
	mul_s	$f13, $9, $25
	.loc	4 60 95
	LOAD	$4, $f4, 5
	.loc	4 22 82
	sub_s	$24, $10, $f8
	.loc	4 30 33
	sub_s	$f19, $14, $f11
	.loc	4 22 93
	sub_s	$f11, $13, $f0
	.loc	4 30 56
	sub_s	$14, $f1, $f13
	.loc	4 30 67
	mul_s	$10, $9, $f3
	.loc	4 30 79
	mul_s	$13, $17, $f7
	.loc	4 26 73
	mul_s	$f13, $24, $f19
	.loc	4 26 85
	mul_s	$f16, $f11, $14
	.loc	4 22 104
	sub_s	$f1, $4, $12
	.loc	4 30 79
	sub_s	$10, $10, $13
	.loc	4 26 85
	add_s	$4, $f13, $f16
	.loc	4 26 97
	mul_s	$f13, $f1, $10
	add_s	$13, $4, $f13
	.loc	6 97 15
	and_m	$4, $13, $f17
	.loc	6 18 26
	c_olt_s	$4, $f12
	bc1f	.trax_main.43.d
	FPINV	$f16, $13
.trax_main.42:
	j	.trax_main.52
	move	$f3, $3
.trax_main.43:
	FPINV	$f16, $13
.trax_main.43.d:
	.loc	4 22 82
	sub_s	$f8, $8, $f8
	.loc	4 22 93
	sub_s	$f0, $f6, $f0
	.loc	4 26 73
	mul_s	$4, $f8, $f19
	.loc	4 26 85
	mul_s	$f13, $f0, $14
	.loc	4 22 104
	sub_s	$13, $f2, $12
	.loc	4 26 85
	add_s	$4, $4, $f13
	.loc	4 26 97
	mul_s	$f13, $13, $10
	add_s	$4, $4, $f13
	.loc	6 101 32
	mul_s	$12, $4, $f16
	.loc	6 102 13
	c_olt_s	$12, $zero
	bc1f	.trax_main.45.d
	.loc	6 102 25
	c_olt_s	$f15, $12
.trax_main.44:
	.loc	6 102 13
	j	.trax_main.52
	move	$f3, $3
.trax_main.45:
	.loc	6 102 25
	c_olt_s	$f15, $12
.trax_main.45.d:
	bc1f	.trax_main.47.d
	.loc	4 30 21
	mul_s	$4, $f0, $f1
.trax_main.46:
	.loc	6 102 25
	j	.trax_main.52
	move	$f3, $3
.trax_main.47:
	.loc	4 30 21
	mul_s	$4, $f0, $f1
.trax_main.47.d:
	.loc	4 30 33
	mul_s	$f13, $13, $f11
	.loc	4 30 44
	mul_s	$f19, $13, $24
	.loc	4 30 56
	mul_s	$f1, $f8, $f1
	.loc	4 30 33
	sub_s	$10, $4, $f13
	.loc	4 30 56
	sub_s	$13, $f19, $f1
	.loc	4 30 67
	mul_s	$14, $f8, $f11
	.loc	4 30 79
	mul_s	$24, $f0, $24
	.loc	4 26 73
	mul_s	$4, $9, $10
	.loc	4 26 85
	mul_s	$f0, $17, $13
	.loc	4 30 79
	sub_s	$14, $14, $24
	.loc	4 26 85
	add_s	$24, $4, $f0
	.loc	4 26 97
	mul_s	$4, $1, $14
	add_s	$4, $24, $4
	.loc	6 105 35
	mul_s	$4, $4, $f16
	.loc	6 106 13
	c_olt_s	$4, $zero
	bc1f	.trax_main.49.d
	.loc	6 106 25
	add_s	$4, $12, $4
.trax_main.48:
	.loc	6 106 13
	j	.trax_main.52
	move	$f3, $3
.trax_main.49:
	.loc	6 106 25
	add_s	$4, $12, $4
.trax_main.49.d:
	.loc	6 106 29
	c_olt_s	$f15, $4
	bc1f	.trax_main.51.d
	.loc	4 26 73
	mul_s	$24, $f7, $10
.trax_main.50:
	.loc	6 106 29
	j	.trax_main.52
	move	$f3, $3
.trax_main.51:
	.loc	4 26 73
	mul_s	$24, $f7, $10
.trax_main.51.d:
	.loc	4 26 85
	mul_s	$4, $f3, $13
	.loc	4 26 97
	mul_s	$14, $25, $14
	.loc	4 26 85
	add_s	$24, $24, $4
	.loc	4 26 97
	add_s	$13, $24, $14
	.loc	6 108 32
	mul_s	$13, $13, $f16
	c_olt_s	$13, $18
	move	$f3, $3
	movt	$f3, $13, $fcc0
	c_olt_s	$zero, $13
	movf	$f3, $3, $fcc0
.trax_main.52:
	c_olt_s	$f3, $18
	addiu	$15, $15, 1
	FPMIN	$18, $f3, $18
	movt	$f18, $f4, $fcc0
	.loc	6 116 25
	bne	$15, $27, .trax_main.41
	addiu	$f4, $f4, 11
.trax_main.56:
	.loc	9 60 23
	beqz	$21, .trax_main.61
	sll	$10, $21, 2
.trax_main.58:
	addu	$14, $f14, $10
	.loc	9 63 25
	lw	$14, -4($14)
	.loc	9 63 31
	c_olt_s	$14, $18
	bc1f	.trax_main.60
	addu	$12, $11, $10
.trax_main.59:
	.loc	9 66 27
	lw	$f7, -4($12)
	j	.trax_main.21
	addiu	$21, $21, -1
.trax_main.60:
	.loc	9 63 31
	j	.trax_main.56
	addiu	$21, $21, -1
.trax_main.61:
	.loc	1 60 29
	bgez	$f18, .trax_main.63.d
	move	$f30, $f21
.trax_main.62:
	lw	$13, 12($sp)
	lw	$25, 68($sp)
	.loc	4 23 82
	mul_s	$8, $13, $25
	lw	$f3, 64($sp)
	lw	$f29, 16($sp)
	.loc	4 23 93
	mul_s	$9, $f29, $f3
	lw	$f8, 60($sp)
	lw	$f22, 20($sp)
	.loc	4 23 104
	mul_s	$10, $f22, $f8
	lw	$f30, 28($sp)
	.loc	4 21 82
	add_s	$f30, $f30, $8
	sw	$f30, 28($sp)
	.loc	4 21 93
	add_s	$f31, $f31, $9
	move	$f30, $f21
	.loc	4 21 104
	add_s	$f30, $f30, $10
	lw	$11, 32($sp)
	lw	$15, 84($sp)
	lw	$24, 28($sp)
	lw	$f0, 72($sp)
	lw	$f4, 80($sp)
	move	$f13, $f23
	.loc	1 61 68
	j	.trax_main.131
	lw	$f14, 76($sp)
.trax_main.63:
	move	$f30, $f21
.trax_main.63.d:
	.loc	4 60 79
	LOAD	$4, $f18, 4
	LOAD	$27, $f18, 1
	.loc	4 60 95
	LOAD	$f0, $f18, 8
	LOAD	$f1, $f18, 2
	LOAD	$f3, $f18, 5
	.loc	4 60 79
	LOAD	$f4, $f18, 7
	.loc	4 60 63
	LOAD	$f7, $f18, 6
	LOAD	$f8, $f18, 0
	LOAD	$f9, $f18, 3
	.loc	4 22 93
	sub_s	$11, $4, $27
	.loc	4 22 104
	sub_s	$4, $f0, $f1
	sub_s	$f1, $f3, $f1
	.loc	4 22 93
	sub_s	$25, $f4, $27
	.loc	4 22 82
	sub_s	$27, $f7, $f8
	sub_s	$f0, $f9, $f8
	.loc	4 30 21
	mul_s	$f3, $11, $4
	.loc	4 30 33
	mul_s	$f7, $f1, $25
	.loc	4 30 44
	mul_s	$f1, $f1, $27
	.loc	4 30 56
	mul_s	$f4, $f0, $4
	.loc	4 30 33
	sub_s	$15, $f3, $f7
	.loc	4 30 56
	sub_s	$24, $f1, $f4
	.loc	4 30 67
	mul_s	$4, $f0, $25
	.loc	4 30 79
	mul_s	$f0, $11, $27
	.loc	4 26 73
	mul_s	$f3, $15, $15
	.loc	4 26 85
	mul_s	$f4, $24, $24
	.loc	4 30 79
	sub_s	$25, $4, $f0
	.loc	4 26 85
	add_s	$f0, $f3, $f4
	.loc	4 26 97
	mul_s	$f1, $25, $25
	add_s	$f0, $f0, $f1
	FPINVSQRT	$4, $f0
	.loc	4 24 78
	mul_s	$f25, $15, $4
	.loc	4 24 87
	mul_s	$16, $24, $4
	.loc	4 26 73
	mul_s	$f0, $f25, $9
	.loc	4 26 85
	mul_s	$f1, $16, $17
	.loc	4 24 96
	mul_s	$f9, $25, $4
	.loc	4 26 85
	add_s	$f0, $f0, $f1
	.loc	4 26 97
	mul_s	$f1, $f9, $1
	add_s	$f0, $f0, $f1
	.loc	3 25 98
	c_olt_s	$zero, $f0
	bc1f	.trax_main.66.d
	.loc	4 36 27
	mul_s	$f0, $9, $18
.trax_main.65:
	.loc	4 25 62
	neg_s	$f25, $f25
	.loc	4 25 68
	neg_s	$16, $16
	.loc	4 25 74
	neg_s	$f9, $f9
.trax_main.66:
	.loc	4 36 27
	mul_s	$f0, $9, $18
.trax_main.66.d:
	.loc	4 36 42
	mul_s	$f1, $17, $18
	.loc	4 36 27
	add_s	$8, $8, $f0
	.loc	4 36 42
	add_s	$9, $f6, $f1
	.loc	4 36 57
	mul_s	$f0, $1, $18
	lw	$f7, 112($sp)
	.loc	4 22 82
	sub_s	$27, $f7, $8
	lw	$f16, 108($sp)
	.loc	4 22 93
	sub_s	$4, $f16, $9
	.loc	4 36 57
	add_s	$f2, $f2, $f0
	.loc	4 26 73
	mul_s	$f1, $27, $27
	.loc	4 26 85
	mul_s	$f3, $4, $4
	lw	$10, 104($sp)
	.loc	4 22 104
	sub_s	$f0, $10, $f2
	.loc	4 26 85
	add_s	$f1, $f1, $f3
	.loc	4 26 97
	mul_s	$f3, $f0, $f0
	add_s	$f3, $f1, $f3
	FPINVSQRT	$f1, $f3
	.loc	4 51 71
	FPSQRT	$1, $f3
	.loc	4 24 78
	mul_s	$17, $27, $f1
	.loc	4 24 87
	mul_s	$18, $4, $f1
	.loc	4 26 73
	mul_s	$f3, $f25, $17
	.loc	4 26 85
	mul_s	$f4, $16, $18
	.loc	4 24 96
	mul_s	$23, $f0, $f1
	.loc	4 26 85
	add_s	$f1, $f3, $f4
	.loc	4 26 97
	mul_s	$f3, $f9, $23
	add_s	$f6, $f1, $f3
	.loc	10 60 16
	c_ole_s	$f6, $zero
	bc1f	.trax_main.68.d
	.loc	6 54 22
	and_m	$f1, $17, $f17
.trax_main.67:
	move	$f6, $f10
	.loc	10 60 16
	j	.trax_main.126
	move	$f13, $f23
.trax_main.68:
	.loc	6 54 22
	and_m	$f1, $17, $f17
.trax_main.68.d:
	.loc	6 54 43
	and_m	$f7, $18, $f17
	.loc	6 55 17
	c_olt_s	$f7, $f1
	bc1f	.trax_main.70.d
	.loc	6 54 64
	and_m	$f13, $23, $f17
.trax_main.69:
	and_m	$f7, $23, $f17
	c_olt_s	$f7, $f1
	lw	$10, 100($sp)
	move	$4, $10
	.loc	6 55 28
	j	.trax_main.71
	movt	$4, $f10, $fcc0
.trax_main.70:
	.loc	6 54 64
	and_m	$f13, $23, $f17
.trax_main.70.d:
	c_olt_s	$f13, $f7
	lw	$10, 100($sp)
	lw	$f1, 88($sp)
	move	$4, $10
	movt	$4, $f1, $fcc0
.trax_main.71:
	FPINV	$fp, $23
	FPINV	$20, $18
	FPINV	$19, $17
	.loc	3 34 29
	and_m	$f11, $8, $f17
	.loc	3 34 41
	and_m	$f13, $9, $f17
	FPMAX	$f11, $f11, $f13
	.loc	3 34 54
	and_m	$f13, $f2, $f17
	FPMAX	$f11, $f11, $f13
	move	$f13, $f23
	mul_s	$f11, $f11, $f13
	c_olt_s	$fp, $zero
	move	$f20, $f10
	movt	$f20, $2, $fcc0
	c_olt_s	$20, $zero
	move	$22, $f10
	movt	$22, $2, $fcc0
	c_olt_s	$19, $zero
	move	$21, $f10
	movt	$21, $2, $fcc0
	add_s	$f11, $f11, $f13
	subu	$f14, $2, $21
	lw	$f19, 92($sp)
	subu	$f26, $f19, $22
	.loc	8 35 75
	addu	$4, $26, $f14
	.loc	4 36 27
	mul_s	$f16, $f25, $f11
	lw	$14, 96($sp)
	subu	$f27, $14, $f20
	.loc	8 36 79
	addu	$f1, $26, $f26
	.loc	8 35 75
	LOAD	$f0, $4, 0
	.loc	4 36 42
	mul_s	$10, $16, $f11
	.loc	8 35 29
	addu	$12, $26, $21
	.loc	8 37 79
	addu	$f19, $26, $f27
	.loc	8 36 79
	LOAD	$f7, $f1, 0
	.loc	4 36 57
	mul_s	$14, $f9, $f11
	addu	$11, $26, $22
	.loc	8 35 29
	LOAD	$12, $12, 0
	.loc	4 36 27
	add_s	$f28, $8, $f16
	.loc	8 37 79
	LOAD	$f16, $f19, 0
	addu	$24, $26, $f20
	.loc	8 36 34
	LOAD	$15, $11, 1
	.loc	4 36 42
	add_s	$11, $9, $10
	.loc	8 37 34
	LOAD	$10, $24, 2
	.loc	4 36 57
	add_s	$f23, $f2, $14
	.loc	8 35 81
	sub_s	$25, $f0, $f28
	.loc	8 36 85
	sub_s	$f19, $f7, $11
	.loc	8 35 35
	sub_s	$14, $12, $f28
	.loc	8 37 85
	sub_s	$24, $f16, $f23
	.loc	8 35 92
	mul_s	$f16, $25, $19
	.loc	8 36 39
	sub_s	$12, $15, $11
	.loc	8 36 96
	mul_s	$f19, $f19, $20
	.loc	8 37 39
	sub_s	$10, $10, $f23
	.loc	8 35 46
	mul_s	$14, $14, $19
	.loc	8 37 96
	mul_s	$15, $24, $fp
	FPMIN	$13, $f16, $3
	.loc	8 36 50
	mul_s	$12, $12, $20
	.loc	5 8 16
	FPMIN	$24, $f19, $13
	.loc	8 37 50
	mul_s	$10, $10, $fp
	FPMAX	$13, $14, $7
	.loc	5 8 16
	FPMIN	$14, $15, $24
	FPMAX	$13, $12, $13
	mul_s	$12, $14, $f5
	FPMAX	$10, $10, $13
	.loc	8 41 23
	c_ole_s	$10, $12
	bc1f	.trax_main.124
	move	$f11, $f10
.trax_main.73:
	.loc	8 41 41
	c_ole_s	$zero, $12
	bc1f	.trax_main.124
	move	$f11, $f10
.trax_main.75:
	.loc	8 41 58
	c_olt_s	$10, $1
	bc1f	.trax_main.124
	move	$f11, $f10
.trax_main.77:
	.loc	9 88 39
	addiu	$27, $sp, 708
	.loc	5 8 16
	c_ole_s	$3, $10
	bc1t	.trax_main.124
	move	$f11, $f10
.trax_main.79:
	move	$f3, $f10
	move	$f21, $f10
.trax_main.80:
	sll	$10, $f3, 3
	.loc	9 81 30
	addu	$10, $26, $10
	.loc	9 82 27
	LOAD	$f4, $10, 6
	.loc	9 84 21
	bgez	$f4, .trax_main.98
	nop
.trax_main.81:
	LOAD	$f4, $10, 7
	sll	$10, $f4, 3
	.loc	9 85 51
	addu	$f7, $26, $10
	.loc	8 35 75
	addu	$24, $f7, $f14
	.loc	8 36 79
	addu	$15, $f7, $f26
	.loc	8 35 75
	LOAD	$f16, $24, 0
	.loc	8 35 29
	addu	$25, $f7, $21
	.loc	8 37 79
	addu	$f11, $f7, $f27
	.loc	8 36 79
	LOAD	$f19, $15, 0
	addu	$f3, $f7, $22
	.loc	8 35 29
	LOAD	$14, $25, 0
	.loc	8 37 79
	LOAD	$4, $f11, 0
	addu	$f8, $f7, $f20
	.loc	8 36 34
	LOAD	$12, $f3, 1
	.loc	8 37 34
	LOAD	$10, $f8, 2
	.loc	8 35 81
	sub_s	$f16, $f16, $f28
	.loc	8 36 85
	sub_s	$f0, $f19, $11
	.loc	8 35 35
	sub_s	$14, $14, $f28
	.loc	8 37 85
	sub_s	$4, $4, $f23
	.loc	8 35 92
	mul_s	$f19, $f16, $19
	.loc	8 36 39
	sub_s	$12, $12, $11
	.loc	8 36 96
	mul_s	$f0, $f0, $20
	.loc	8 37 39
	sub_s	$10, $10, $f23
	.loc	8 35 46
	mul_s	$14, $14, $19
	.loc	8 37 96
	mul_s	$4, $4, $fp
	FPMIN	$13, $f19, $3
	.loc	8 36 50
	mul_s	$12, $12, $20
	.loc	5 8 16
	FPMIN	$13, $f0, $13
	.loc	8 37 50
	mul_s	$10, $10, $fp
	FPMAX	$14, $14, $7
	.loc	5 8 16
	FPMIN	$13, $4, $13
	FPMAX	$12, $12, $14
	mul_s	$14, $13, $f5
	FPMAX	$12, $10, $12
	.loc	8 41 23
	c_ole_s	$12, $14
	bc1t	.trax_main.83.d
	c_olt_s	$12, $1
.trax_main.82:
	j	.trax_main.84
	move	$12, $3
.trax_main.83:
	c_olt_s	$12, $1
.trax_main.83.d:
	movf	$12, $3, $fcc0
	c_ole_s	$zero, $14
	movf	$12, $3, $fcc0
.trax_main.84:
	.loc	8 35 75
	LOAD	$f7, $24, 8
	.loc	8 36 79
	LOAD	$f16, $15, 8
	.loc	8 35 29
	LOAD	$15, $25, 8
	.loc	8 37 79
	LOAD	$f19, $f11, 8
	.loc	8 36 34
	LOAD	$14, $f3, 9
	.loc	8 37 34
	LOAD	$10, $f8, 10
	.loc	8 35 81
	sub_s	$f8, $f7, $f28
	.loc	8 36 85
	sub_s	$f16, $f16, $11
	.loc	8 35 35
	sub_s	$15, $15, $f28
	.loc	8 37 85
	sub_s	$24, $f19, $f23
	.loc	8 35 92
	mul_s	$f11, $f8, $19
	.loc	8 36 39
	sub_s	$14, $14, $11
	.loc	8 36 96
	mul_s	$f16, $f16, $20
	.loc	8 37 39
	sub_s	$10, $10, $f23
	.loc	8 35 46
	mul_s	$15, $15, $19
	.loc	8 37 96
	mul_s	$f19, $24, $fp
	FPMIN	$13, $f11, $3
	.loc	8 36 50
	mul_s	$14, $14, $20
	.loc	5 8 16
	FPMIN	$f16, $f16, $13
	.loc	8 37 50
	mul_s	$10, $10, $fp
	FPMAX	$13, $15, $7
	.loc	5 8 16
	FPMIN	$f16, $f19, $f16
	FPMAX	$13, $14, $13
	mul_s	$f19, $f16, $f5
	FPMAX	$f16, $10, $13
	.loc	8 41 23
	c_ole_s	$f16, $f19
	bc1t	.trax_main.86
	addiu	$f3, $f4, 1
.trax_main.85:
	j	.trax_main.87
	move	$f16, $3
.trax_main.86:
	c_olt_s	$f16, $1
	movf	$f16, $3, $fcc0
	c_ole_s	$zero, $f19
	movf	$f16, $3, $fcc0
.trax_main.87:
	.loc	9 87 17
	c_olt_s	$12, $3
	bc1f	.trax_main.92
	.loc	9 87 23
	c_olt_s	$f16, $3
.trax_main.89:
	bc1f	.trax_main.92
	sll	$10, $f21, 2
.trax_main.91:
	.loc	9 88 23
	addu	$10, $27, $10
	sw	$f3, 0($10)
	addiu	$f21, $f21, 1
	.loc	9 89 24
	j	.trax_main.80
	move	$f3, $f4
.trax_main.92:
	.loc	9 92 17
	c_olt_s	$12, $3
	bc1t	.trax_main.97
	.loc	9 92 23
	c_olt_s	$f16, $3
.trax_main.94:
	bc1f	.trax_main.121
	nop
.trax_main.97:
	c_olt_s	$12, $3
	.loc	9 93 24
	j	.trax_main.80
	movt	$f3, $f4, $fcc0
.trax_main.98:
	.loc	9 97 33
	blez	$f4, .trax_main.121
	.loc	9 83 27
	LOAD	$15, $10, 7
.trax_main.99:
	move	$f11, $f10
.trax_main.101:
	.loc	4 60 63
	LOAD	$f7, $15, 0
	.loc	4 60 95
	LOAD	$f3, $15, 8
	LOAD	$f8, $15, 2
	.loc	4 60 79
	LOAD	$f19, $15, 7
	LOAD	$f1, $15, 1
	.loc	4 60 63
	LOAD	$10, $15, 6
	LOAD	$f16, $15, 3
	.loc	4 22 104
	sub_s	$12, $f3, $f8
	.loc	4 22 93
	sub_s	$24, $f19, $f1
	.loc	4 60 79
	LOAD	$f19, $15, 4
	.loc	4 22 82
	sub_s	$25, $10, $f7
	.loc	4 30 21
	mul_s	$10, $18, $12
	.loc	4 30 33
	mul_s	$14, $23, $24
	.loc	4 30 44
	mul_s	$f3, $23, $25
	.loc	4 30 56
	mul_s	$f22, $17, $12
	.loc	4 60 95
	LOAD	$4, $15, 5
	.loc	4 22 82
	sub_s	$f16, $f16, $f7
	.loc	4 30 33
	sub_s	$14, $10, $14
	.loc	4 22 93
	sub_s	$f0, $f19, $f1
	.loc	4 30 56
	sub_s	$10, $f3, $f22
	.loc	4 30 67
	mul_s	$f3, $17, $24
	.loc	4 30 79
	mul_s	$f22, $18, $25
	.loc	4 26 73
	mul_s	$f29, $f16, $14
	.loc	4 26 85
	mul_s	$13, $f0, $10
	.loc	4 22 104
	sub_s	$f19, $4, $f8
	.loc	4 30 79
	sub_s	$f22, $f3, $f22
	.loc	4 26 85
	add_s	$13, $f29, $13
	.loc	4 26 97
	mul_s	$4, $f19, $f22
	add_s	$f3, $13, $4
	.loc	6 97 15
	and_m	$13, $f3, $f17
	.loc	6 18 26
	c_olt_s	$13, $f12
	bc1t	.trax_main.118
	FPINV	$f3, $f3
.trax_main.103:
	.loc	4 22 82
	sub_s	$f7, $f28, $f7
	.loc	4 22 93
	sub_s	$4, $11, $f1
	.loc	4 26 73
	mul_s	$13, $f7, $14
	.loc	4 26 85
	mul_s	$10, $4, $10
	.loc	4 22 104
	sub_s	$f8, $f23, $f8
	.loc	4 26 85
	add_s	$10, $13, $10
	.loc	4 26 97
	mul_s	$13, $f8, $f22
	add_s	$10, $10, $13
	.loc	6 101 32
	mul_s	$f1, $10, $f3
	.loc	6 102 13
	c_olt_s	$f1, $zero
	bc1t	.trax_main.118
	.loc	6 102 25
	c_olt_s	$f15, $f1
.trax_main.105:
	bc1t	.trax_main.118
	.loc	4 30 21
	mul_s	$10, $4, $f19
.trax_main.107:
	.loc	4 30 33
	mul_s	$13, $f8, $f0
	.loc	4 30 44
	mul_s	$14, $f8, $f16
	.loc	4 30 56
	mul_s	$f19, $f7, $f19
	.loc	4 30 33
	sub_s	$f8, $10, $13
	.loc	4 30 56
	sub_s	$f19, $14, $f19
	.loc	4 30 67
	mul_s	$10, $f7, $f0
	.loc	4 30 79
	mul_s	$f16, $4, $f16
	.loc	4 26 73
	mul_s	$13, $17, $f8
	.loc	4 26 85
	mul_s	$14, $18, $f19
	.loc	4 30 79
	sub_s	$f0, $10, $f16
	.loc	4 26 85
	add_s	$f16, $13, $14
	.loc	4 26 97
	mul_s	$10, $23, $f0
	add_s	$f16, $f16, $10
	.loc	6 105 35
	mul_s	$f16, $f16, $f3
	.loc	6 106 13
	c_olt_s	$f16, $zero
	bc1t	.trax_main.118
	.loc	6 106 25
	add_s	$f16, $f1, $f16
.trax_main.109:
	.loc	6 106 29
	c_olt_s	$f15, $f16
	bc1t	.trax_main.118
	.loc	4 26 73
	mul_s	$f16, $25, $f8
.trax_main.111:
	.loc	4 26 85
	mul_s	$f19, $24, $f19
	.loc	4 26 97
	mul_s	$10, $12, $f0
	.loc	4 26 85
	add_s	$f16, $f16, $f19
	.loc	4 26 97
	add_s	$f16, $f16, $10
	.loc	6 108 32
	mul_s	$f16, $f16, $f3
	.loc	6 109 17
	c_olt_s	$zero, $f16
	bc1f	.trax_main.118
	.loc	6 109 28
	c_olt_s	$f16, $1
.trax_main.113:
	bc1f	.trax_main.118
	.loc	5 8 16
	c_olt_s	$f16, $3
.trax_main.115:
	bc1f	.trax_main.118.d
	addiu	$f11, $f11, 1
.trax_main.116:
	j	.trax_main.124
	lw	$f11, 88($sp)
.trax_main.118:
	addiu	$f11, $f11, 1
.trax_main.118.d:
	.loc	9 97 33
	bne	$f11, $f4, .trax_main.101
	addiu	$15, $15, 11
.trax_main.121:
	.loc	9 102 19
	beqz	$f21, .trax_main.124
	move	$f11, $f10
.trax_main.123:
	sll	$f3, $f21, 2
	addu	$f1, $27, $f3
	.loc	9 104 22
	lw	$f3, -4($f1)
	j	.trax_main.80
	addiu	$f21, $f21, -1
.trax_main.124:
	movn	$f6, $f10, $f11
.trax_main.126:
	sll	$f7, $f24, 13
	.loc	7 36 15
	xor_m	$f7, $f24, $f7
	srl_m	$f8, $f7, 17
	.loc	7 37 15
	xor_m	$f7, $f7, $f8
	sll	$f8, $f7, 5
	.loc	7 38 15
	xor_m	$f1, $f7, $f8
	sll	$f3, $f1, 13
	.loc	7 36 15
	xor_m	$f3, $f1, $f3
	srl_m	$f4, $f3, 17
	.loc	7 37 15
	xor_m	$f3, $f3, $f4
	sll	$f4, $f3, 5
	.loc	7 38 15
	xor_m	$f24, $f3, $f4
	srl_m	$f14, $f1, 8
	srl_m	$f4, $f24, 8
	.loc	7 40 30
	cvt_s_w	$f14, $f14
	cvt_s_w	$f4, $f4
	mul_s	$f16, $f14, $6
	mul_s	$f7, $f4, $6
	mul_s	$f16, $5, $f16
	mul_s	$f7, $5, $f7
	sub_s	$11, $f16, $f15
	sub_s	$f11, $f7, $f15
	.loc	1 32 17
	mul_s	$f7, $11, $11
	.loc	1 32 25
	mul_s	$f8, $f11, $f11
	add_s	$12, $f7, $f8
	.loc	1 33 19
	c_ole_s	$f15, $12
	bc1t	.trax_main.126
	.loc	1 36 27
	and_m	$27, $f25, $f17
.trax_main.128:
	lw	$15, 84($sp)
	c_olt_s	$15, $27
	move	$14, $f10
	movt	$14, $f15, $fcc0
	move	$24, $f15
	movt	$24, $f10, $fcc0
	.loc	4 30 21
	mul_s	$f0, $14, $f9
	mul_s	$f1, $zero, $16
	mul_s	$4, $zero, $f25
	.loc	4 30 56
	mul_s	$f3, $24, $f9
	.loc	4 30 33
	sub_s	$f0, $f0, $f1
	.loc	4 30 56
	sub_s	$1, $4, $f3
	.loc	4 30 67
	mul_s	$4, $24, $16
	.loc	4 30 79
	mul_s	$f1, $14, $f25
	.loc	4 26 73
	mul_s	$f3, $f0, $f0
	.loc	4 26 85
	mul_s	$f4, $1, $1
	.loc	4 30 79
	sub_s	$f1, $4, $f1
	.loc	4 26 85
	add_s	$4, $f3, $f4
	.loc	4 26 97
	mul_s	$f3, $f1, $f1
	sub_s	$13, $f15, $12
	add_s	$f3, $4, $f3
	.loc	1 34 28
	FPSQRT	$12, $13
	FPINVSQRT	$f7, $f3
	.loc	6 33 54
	LOAD	$14, $f18, 10
	and_m	$10, $8, $f17
	and_m	$13, $9, $f17
	FPMAX	$10, $10, $13
	lw	$f4, 80($sp)
	mul	$13, $14, $f4
	lw	$f14, 76($sp)
	.loc	3 18 90
	addu	$f18, $f14, $13
	and_m	$24, $f2, $f17
	.loc	4 60 63
	LOAD	$14, $f18, 4
	.loc	4 60 79
	LOAD	$27, $f18, 5
	.loc	4 60 95
	LOAD	$25, $f18, 6
	FPMAX	$10, $10, $24
	mul_s	$10, $10, $f13
	lw	$18, 12($sp)
	.loc	4 23 82
	mul_s	$18, $18, $14
	add_s	$24, $10, $f13
	.loc	4 24 78
	mul_s	$f3, $f25, $12
	mul_s	$4, $f0, $f7
	.loc	4 24 96
	mul_s	$f0, $f1, $f7
	.loc	4 24 87
	mul_s	$1, $1, $f7
	.loc	4 30 21
	mul_s	$f16, $16, $f0
	.loc	4 30 33
	mul_s	$f18, $f9, $1
	.loc	4 30 44
	mul_s	$f7, $f9, $4
	.loc	4 30 56
	mul_s	$f8, $f25, $f0
	.loc	4 30 33
	sub_s	$f16, $f16, $f18
	.loc	4 30 56
	sub_s	$f8, $f7, $f8
	.loc	4 30 67
	mul_s	$f1, $f25, $1
	.loc	4 30 79
	mul_s	$f7, $16, $4
	.loc	4 24 78
	mul_s	$f18, $4, $11
	mul_s	$10, $f16, $f11
	.loc	4 24 87
	mul_s	$f16, $1, $11
	mul_s	$13, $f8, $f11
	.loc	4 30 79
	sub_s	$f1, $f1, $f7
	.loc	4 21 82
	add_s	$f19, $f18, $10
	.loc	4 21 93
	add_s	$f16, $f16, $13
	.loc	4 24 87
	mul_s	$f18, $16, $12
	.loc	4 24 96
	mul_s	$f7, $f0, $11
	mul_s	$f8, $f1, $f11
	.loc	4 21 82
	add_s	$f0, $f19, $f3
	.loc	4 21 93
	add_s	$f1, $f16, $f18
	.loc	4 21 104
	add_s	$f7, $f7, $f8
	.loc	4 24 96
	mul_s	$f8, $f9, $12
	.loc	4 26 73
	mul_s	$f19, $f0, $f0
	.loc	4 26 85
	mul_s	$10, $f1, $f1
	.loc	4 21 104
	add_s	$f3, $f7, $f8
	.loc	4 26 85
	add_s	$f7, $f19, $10
	.loc	4 26 97
	mul_s	$f11, $f3, $f3
	lw	$11, 16($sp)
	.loc	4 23 93
	mul_s	$11, $11, $27
	.loc	4 26 97
	add_s	$f11, $f7, $f11
	lw	$10, 20($sp)
	.loc	4 23 104
	mul_s	$10, $10, $25
	FPINVSQRT	$f8, $f11
	mul_s	$f11, $f25, $24
	mul_s	$f16, $16, $24
	mul_s	$f7, $f9, $24
	.loc	4 24 78
	mul_s	$f9, $18, $f6
	.loc	4 24 87
	mul_s	$f18, $11, $f6
	.loc	4 24 96
	mul_s	$f19, $10, $f6
	add_s	$8, $8, $f11
	add_s	$f6, $9, $f16
	add_s	$f2, $f2, $f7
	lw	$24, 28($sp)
	.loc	4 21 82
	add_s	$24, $24, $f9
	.loc	4 21 93
	add_s	$f31, $f31, $f18
	.loc	4 21 104
	add_s	$f30, $f30, $f19
	lw	$4, 24($sp)
	addiu	$4, $4, 1
	.loc	4 24 78
	mul_s	$9, $f0, $f8
	.loc	4 24 87
	mul_s	$17, $f1, $f8
	lw	$f0, 72($sp)
	.loc	1 58 43
	beq	$4, $f0, .trax_main.130
	.loc	4 24 96
	mul_s	$1, $f3, $f8
.trax_main.129:
	move	$f21, $f30
	move	$f23, $f13
	sw	$18, 12($sp)
	sw	$11, 16($sp)
	sw	$10, 20($sp)
	sw	$4, 24($sp)
	sw	$24, 28($sp)
	sw	$f0, 72($sp)
	sw	$f14, 76($sp)
	sw	$f4, 80($sp)
	.loc	1 58 43
	j	.trax_main.9
	sw	$15, 84($sp)
.trax_main.130:
	lw	$11, 32($sp)
.trax_main.131:
	.loc	4 21 82
	add_s	$11, $11, $24
	lw	$f27, 36($sp)
	.loc	4 21 93
	add_s	$f27, $f27, $f31
	lw	$f28, 40($sp)
	.loc	4 21 104
	add_s	$f28, $f28, $f30
	lw	$27, 4($sp)
	addiu	$27, $27, 1
	lw	$f1, 8($sp)
	lw	$8, 56($sp)
	.loc	1 52 29
	beq	$27, $8, .trax_main.133
	addiu	$f1, $f1, 6271
.trax_main.132:
	sw	$15, 84($sp)
	sw	$f4, 80($sp)
	sw	$f14, 76($sp)
	sw	$f0, 72($sp)
	sw	$f28, 40($sp)
	sw	$f27, 36($sp)
	sw	$11, 32($sp)
	sw	$27, 4($sp)
	move	$f23, $f13
	j	.trax_main.6
	move	$f4, $f1
.trax_main.133:
	lw	$f25, 52($sp)
.trax_main.134:
	FPINV	$9, $f25
	lw	$27, 0($sp)
	mul	$8, $27, $2
	lw	$16, 48($sp)
	.loc	4 65 22
	addu	$8, $16, $8
	.loc	4 24 78
	mul_s	$13, $11, $9
	.loc	4 24 87
	mul_s	$10, $f27, $9
	FPMIN	$14, $13, $f15
	.loc	4 24 96
	mul_s	$9, $f28, $9
	FPMAX	$12, $14, $zero
	FPMIN	$11, $10, $f15
	.loc	4 66 20
	STORE	$8, $12, 0
	FPMAX	$12, $11, $zero
	FPMIN	$9, $9, $f15
	.loc	4 67 20
	STORE	$8, $12, 1
	FPMAX	$10, $9, $zero
	.loc	4 68 20
	STORE	$8, $10, 2
	.loc	1 50 69
	ATOMIC_INC	$27, $zero
	lw	$8, 44($sp)
	.loc	1 50 47
	slt	$10, $27, $8
	beqz	$10, .trax_main.137
	sw	$27, 0($sp)
.trax_main.135:
	lw	$f21, 188($sp)
	move	$f23, $f13
	sw	$8, 44($sp)
	sw	$16, 48($sp)
	sw	$f25, 52($sp)
	sw	$f0, 72($sp)
	sw	$f14, 76($sp)
	sw	$f4, 80($sp)
	j	.trax_main.3
	sw	$15, 84($sp)
.trax_main.137:
	jr	$ra
	addiu	$sp, $sp, 968
.TRaX_INIT:
