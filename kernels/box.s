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
	.file	1 "kernels/box.c"
	.file	2 "runtime/trax.h"
	.file	3 "runtime/shade.h"
	.file	4 "runtime/vec3.h"
	.file	5 "runtime/ray.h"
	.file	6 "runtime/box.h"
main:
trax_main:
.trax_main.0:
	.loc	1 16 30
	ATOMIC_INC	$9, $zero
	.loc	2 89 47
	LOAD	$f8, $zero, 8
	.loc	2 91 50
	LOAD	$25, $zero, 10
	.loc	3 22 67
	LOAD	$26, $zero, 11
	.loc	2 84 48
	LOAD	$8, $zero, 1
	.loc	2 85 48
	LOAD	$1, $zero, 4
	.loc	4 60 95
	LOAD	$10, $25, 2
	.loc	4 60 79
	LOAD	$f19, $25, 1
	.loc	4 60 63
	LOAD	$f13, $25, 0
	LOAD	$2, $f8, 0
	LOAD	$3, $f8, 3
	.loc	4 60 79
	LOAD	$6, $f8, 1
	LOAD	$7, $f8, 4
	.loc	4 60 95
	LOAD	$f0, $f8, 2
	LOAD	$f1, $f8, 5
	LOAD	$11, $25, 14
	LOAD	$12, $25, 17
	.loc	2 86 53
	LOAD	$13, $zero, 2
	.loc	4 60 95
	LOAD	$14, $25, 20
	.loc	2 87 53
	LOAD	$15, $zero, 5
	.loc	4 60 63
	LOAD	$f16, $25, 12
	LOAD	$24, $25, 15
	LOAD	$f17, $25, 18
	.loc	4 60 79
	LOAD	$f12, $25, 13
	LOAD	$f15, $25, 16
	LOAD	$f14, $25, 19
	.loc	4 60 63
	LOAD	$f18, $26, 0
	.loc	4 60 79
	LOAD	$25, $26, 1
	.loc	4 60 95
	LOAD	$26, $26, 2
	.loc	2 88 55
	LOAD	$27, $zero, 7
	.loc	1 16 47
	mul	$1, $8, $1
	.loc	1 24 33
	sub_s	$5, $2, $f13
	.loc	1 24 65
	sub_s	$4, $3, $f13
	.loc	1 25 33
	sub_s	$2, $6, $f19
	.loc	1 25 65
	sub_s	$3, $7, $f19
	.loc	1 26 33
	sub_s	$6, $f0, $10
	.loc	1 26 65
	sub_s	$7, $f1, $10
	LOADIMM	$f0, 3
	.loc	1 37 41
	LOADIMM	$f1, 0
	LOADIMM	$f2, 1056964608
	LOADIMM	$f3, 1065353216
	.loc	5 8 16
	LOADIMM	$f4, 1900671690
	LOADIMM	$f5, 1065353219
	LOADIMM	$f6, 4
	LOADIMM	$f7, 5
	LOADIMM	$f11, -246811958
	.loc	1 16 47
	slt	$f10, $9, $1
	beqz	$f10, .trax_main.28
	LOADIMM	$f9, 1073741824
.trax_main.3:
	.loc	1 17 46
	div	$zero, $9, $8
.trax_main.3.d:
	mfhi	$f10
	.loc	5 51 24
	cvt_s_w	$f10, $f10
	.loc	1 17 58
	mflo	$16
	add_s	$f10, $f10, $f2
	.loc	5 52 24
	cvt_s_w	$16, $16
	mul_s	$f10, $f10, $f9
	add_s	$16, $16, $f2
	.loc	5 51 43
	mul_s	$f10, $f10, $13
	mul_s	$17, $16, $f9
	sub_s	$16, $f10, $f3
	.loc	5 52 43
	mul_s	$f10, $17, $15
	.loc	4 24 78
	mul_s	$18, $24, $16
	sub_s	$f10, $f10, $f3
	.loc	4 24 87
	mul_s	$19, $f15, $16
	.loc	4 24 96
	mul_s	$17, $12, $16
	.loc	4 21 82
	add_s	$16, $f16, $18
	.loc	4 24 78
	mul_s	$18, $f17, $f10
	.loc	4 21 93
	add_s	$19, $f12, $19
	.loc	4 24 87
	mul_s	$20, $f14, $f10
	.loc	4 21 104
	add_s	$17, $11, $17
	.loc	4 24 96
	mul_s	$f10, $14, $f10
	.loc	4 21 82
	add_s	$18, $16, $18
	.loc	4 21 93
	add_s	$16, $19, $20
	.loc	4 21 104
	add_s	$f10, $17, $f10
	.loc	4 26 73
	mul_s	$17, $18, $18
	.loc	4 26 85
	mul_s	$19, $16, $16
	.loc	4 26 97
	mul_s	$20, $f10, $f10
	.loc	4 26 85
	add_s	$17, $17, $19
	.loc	4 26 97
	add_s	$17, $17, $20
	FPINVSQRT	$19, $17
	.loc	4 24 96
	mul_s	$f10, $f10, $19
	.loc	4 24 87
	mul_s	$16, $16, $19
	FPINV	$f22, $f10
	FPINV	$17, $16
	.loc	4 24 78
	mul_s	$f29, $18, $19
	FPINV	$18, $f29
	c_olt_s	$f22, $zero
	move	$19, $f1
	movt	$19, $f0, $fcc0
	c_olt_s	$17, $zero
	move	$20, $f1
	movt	$20, $f0, $fcc0
	c_olt_s	$18, $zero
	move	$f30, $f1
	movt	$f30, $f0, $fcc0
	subu	$f31, $f0, $f30
	subu	$22, $f6, $20
	.loc	6 35 75
	addu	$f31, $f8, $f31
	subu	$21, $f7, $19
	.loc	6 36 79
	addu	$fp, $f8, $22
	.loc	6 35 75
	LOAD	$f31, $f31, 0
	.loc	6 35 29
	addu	$22, $f8, $f30
	.loc	6 37 79
	addu	$23, $f8, $21
	.loc	6 36 79
	LOAD	$21, $fp, 0
	addu	$20, $f8, $20
	.loc	6 35 29
	LOAD	$22, $22, 0
	.loc	6 37 79
	LOAD	$23, $23, 0
	addu	$19, $f8, $19
	.loc	6 36 34
	LOAD	$20, $20, 1
	.loc	6 37 34
	LOAD	$19, $19, 2
	.loc	6 35 81
	sub_s	$f20, $f31, $f13
	.loc	6 36 85
	sub_s	$fp, $21, $f19
	.loc	6 35 35
	sub_s	$21, $22, $f13
	.loc	6 37 85
	sub_s	$22, $23, $10
	.loc	6 35 92
	mul_s	$23, $f20, $18
	.loc	6 36 39
	sub_s	$20, $20, $f19
	.loc	6 36 96
	mul_s	$fp, $fp, $17
	.loc	6 37 39
	sub_s	$f20, $19, $10
	.loc	6 35 46
	mul_s	$19, $21, $18
	.loc	6 37 96
	mul_s	$21, $22, $f22
	FPMIN	$22, $23, $f4
	.loc	6 36 50
	mul_s	$20, $20, $17
	.loc	5 8 16
	FPMIN	$23, $fp, $22
	.loc	6 37 50
	mul_s	$22, $f20, $f22
	FPMAX	$fp, $19, $f11
	.loc	5 8 16
	FPMIN	$19, $21, $23
	FPMAX	$21, $20, $fp
	mul_s	$20, $19, $f5
	FPMAX	$19, $22, $21
	.loc	6 41 23
	c_ole_s	$19, $20
	bc1t	.trax_main.5.d
	FPMIN	$19, $19, $f4
.trax_main.4:
	j	.trax_main.6
	move	$19, $f4
.trax_main.5:
	FPMIN	$19, $19, $f4
.trax_main.5.d:
	c_ole_s	$zero, $20
	movf	$19, $f4, $fcc0
.trax_main.6:
	.loc	5 8 16
	c_olt_s	$19, $f4
	bc1t	.trax_main.8.d
	.loc	1 31 18
	c_olt_s	$19, $zero
.trax_main.7:
	move	$f10, $26
	move	$16, $f18
	.loc	5 8 16
	j	.trax_main.25
	move	$19, $25
.trax_main.8:
	.loc	1 31 18
	c_olt_s	$19, $zero
.trax_main.8.d:
	bc1t	.trax_main.17
	.loc	1 24 44
	mul_s	$f27, $5, $18
.trax_main.9:
	.loc	1 24 76
	mul_s	$f30, $4, $18
	.loc	1 25 44
	mul_s	$f24, $2, $17
	.loc	1 25 76
	mul_s	$f26, $3, $17
	.loc	1 27 33
	FPMIN	$f23, $f27, $f30
	.loc	1 27 53
	FPMIN	$17, $f24, $f26
	.loc	1 32 27
	c_ole_s	$17, $f23
	bc1f	.trax_main.14
	.loc	1 26 44
	mul_s	$f28, $6, $f22
.trax_main.11:
	.loc	1 26 76
	mul_s	$f30, $7, $f22
	.loc	1 27 73
	FPMIN	$f30, $f28, $f30
	.loc	1 32 39
	c_ole_s	$f30, $f23
	bc1f	.trax_main.14
	c_olt_s	$19, $zero
.trax_main.13:
	move	$f10, $f3
	movt	$f10, $f2, $fcc0
	c_olt_s	$zero, $f29
	move	$16, $f3
	movt	$16, $f2, $fcc0
	.loc	1 34 32
	mul_s	$16, $f10, $16
	move	$f10, $f1
	.loc	1 34 41
	j	.trax_main.25
	move	$19, $f1
.trax_main.14:
	mul_s	$f28, $6, $f22
	mul_s	$f30, $7, $f22
	FPMIN	$f29, $f28, $f30
	.loc	1 35 34
	c_ole_s	$f29, $17
	bc1f	.trax_main.16
	c_olt_s	$19, $zero
.trax_main.15:
	move	$f10, $f3
	movt	$f10, $f2, $fcc0
	c_olt_s	$zero, $16
	move	$f25, $f3
	movt	$f25, $f2, $fcc0
	.loc	1 37 38
	mul_s	$19, $f10, $f25
	move	$f10, $f1
	.loc	1 37 41
	j	.trax_main.25
	move	$16, $f1
.trax_main.16:
	c_olt_s	$19, $zero
	move	$16, $f3
	movt	$16, $f2, $fcc0
	c_olt_s	$zero, $f10
	move	$f10, $f3
	movt	$f10, $f2, $fcc0
	.loc	1 40 44
	mul_s	$f10, $16, $f10
	move	$16, $f1
	j	.trax_main.25
	move	$19, $f1
.trax_main.17:
	mul_s	$f23, $5, $18
	mul_s	$f25, $4, $18
	mul_s	$f24, $2, $17
	mul_s	$f26, $3, $17
	.loc	1 28 33
	FPMAX	$f21, $f23, $f25
	.loc	1 28 53
	FPMAX	$20, $f24, $f26
	.loc	1 43 27
	c_ole_s	$f21, $20
	bc1f	.trax_main.22
	mul_s	$f27, $6, $f22
.trax_main.19:
	mul_s	$f30, $7, $f22
	.loc	1 28 73
	FPMAX	$f28, $f27, $f30
	.loc	1 43 39
	c_ole_s	$f21, $f28
	bc1f	.trax_main.22
	c_olt_s	$19, $zero
.trax_main.21:
	move	$f10, $f3
	movt	$f10, $f2, $fcc0
	c_olt_s	$zero, $f29
	move	$16, $f2
	movt	$16, $f3, $fcc0
	.loc	1 45 32
	mul_s	$16, $f10, $16
	move	$f10, $f1
	.loc	1 45 41
	j	.trax_main.25
	move	$19, $f1
.trax_main.22:
	mul_s	$f31, $6, $f22
	mul_s	$17, $7, $f22
	FPMAX	$17, $f31, $17
	.loc	1 46 34
	c_ole_s	$20, $17
	bc1f	.trax_main.24
	c_olt_s	$19, $zero
.trax_main.23:
	move	$f10, $f3
	movt	$f10, $f2, $fcc0
	c_olt_s	$zero, $16
	move	$16, $f2
	movt	$16, $f3, $fcc0
	.loc	1 48 38
	mul_s	$19, $f10, $16
	move	$f10, $f1
	.loc	1 48 41
	j	.trax_main.25
	move	$16, $f1
.trax_main.24:
	c_olt_s	$19, $zero
	move	$16, $f3
	movt	$16, $f2, $fcc0
	c_olt_s	$zero, $f10
	move	$f10, $f2
	movt	$f10, $f3, $fcc0
	.loc	1 51 44
	mul_s	$f10, $16, $f10
	move	$16, $f1
	move	$19, $f1
.trax_main.25:
	mul	$9, $9, $f0
	.loc	4 65 22
	addu	$9, $27, $9
	.loc	4 66 20
	STORE	$9, $16, 0
	.loc	4 67 20
	STORE	$9, $19, 1
	.loc	4 68 20
	STORE	$9, $f10, 2
	.loc	1 16 69
	ATOMIC_INC	$9, $zero
	.loc	1 16 47
	slt	$f10, $9, $1
	bnez	$f10, .trax_main.3.d
	.loc	1 17 46
	div	$zero, $9, $8
.trax_main.28:
	.loc	1 16 47
	jr	$ra
	nop
.TRaX_INIT:
