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
	LOAD	$2, $zero, 10
	.loc	3 22 67
	LOAD	$1, $zero, 11
	.loc	2 84 48
	LOAD	$8, $zero, 1
	.loc	2 85 48
	LOAD	$3, $zero, 4
	.loc	4 60 95
	LOAD	$10, $2, 2
	.loc	4 60 79
	LOAD	$f19, $2, 1
	.loc	4 60 63
	LOAD	$f13, $2, 0
	LOAD	$4, $f8, 0
	LOAD	$6, $f8, 3
	.loc	4 60 79
	LOAD	$7, $f8, 1
	LOAD	$f0, $f8, 4
	.loc	4 60 95
	LOAD	$f1, $f8, 2
	LOAD	$f2, $f8, 5
	LOAD	$11, $2, 14
	LOAD	$12, $2, 17
	.loc	2 86 53
	LOAD	$13, $zero, 2
	.loc	4 60 95
	LOAD	$14, $2, 20
	.loc	2 87 53
	LOAD	$15, $zero, 5
	.loc	4 60 63
	LOAD	$24, $2, 12
	LOAD	$25, $2, 15
	LOAD	$26, $2, 18
	.loc	4 60 79
	LOAD	$f16, $2, 13
	LOAD	$27, $2, 16
	LOAD	$f17, $2, 19
	.loc	4 60 63
	LOAD	$f14, $1, 0
	.loc	4 60 79
	LOAD	$f18, $1, 1
	.loc	4 60 95
	LOAD	$1, $1, 2
	.loc	2 88 55
	LOAD	$2, $zero, 7
	.loc	1 16 47
	mul	$3, $8, $3
	.loc	1 24 33
	sub_s	$5, $4, $f13
	.loc	1 24 65
	sub_s	$4, $6, $f13
	.loc	1 25 33
	sub_s	$6, $7, $f19
	.loc	1 25 65
	sub_s	$7, $f0, $f19
	.loc	1 26 33
	sub_s	$f0, $f1, $10
	.loc	1 26 65
	sub_s	$f1, $f2, $10
	LOADIMM	$f2, 3
	.loc	1 37 41
	LOADIMM	$f3, 0
	LOADIMM	$f4, 1056964608
	LOADIMM	$f5, 1065353216
	.loc	5 8 16
	LOADIMM	$f6, 1900671690
	LOADIMM	$f7, 1065353219
	LOADIMM	$f9, 4
	LOADIMM	$f10, 5
	LOADIMM	$f11, -246811958
	LOADIMM	$f12, 1
	LOADIMM	$f15, 2
	.loc	1 16 47
	slt	$17, $9, $3
	beqz	$17, .trax_main.28
	LOADIMM	$16, 1073741824
.trax_main.3:
	.loc	1 17 46
	div	$zero, $9, $8
.trax_main.3.d:
	mfhi	$17
	.loc	5 51 24
	cvt_s_w	$17, $17
	.loc	1 17 58
	mflo	$18
	add_s	$17, $17, $f4
	.loc	5 52 24
	cvt_s_w	$18, $18
	mul_s	$17, $17, $16
	add_s	$18, $18, $f4
	.loc	5 51 43
	mul_s	$17, $17, $13
	mul_s	$19, $18, $16
	sub_s	$18, $17, $f5
	.loc	5 52 43
	mul_s	$17, $19, $15
	.loc	4 24 78
	mul_s	$20, $25, $18
	sub_s	$17, $17, $f5
	.loc	4 24 87
	mul_s	$21, $27, $18
	.loc	4 24 96
	mul_s	$19, $12, $18
	.loc	4 21 82
	add_s	$18, $24, $20
	.loc	4 24 78
	mul_s	$20, $26, $17
	.loc	4 21 93
	add_s	$21, $f16, $21
	.loc	4 24 87
	mul_s	$23, $f17, $17
	.loc	4 21 104
	add_s	$22, $11, $19
	.loc	4 24 96
	mul_s	$fp, $14, $17
	.loc	4 21 82
	add_s	$19, $18, $20
	.loc	4 21 93
	add_s	$17, $21, $23
	.loc	4 21 104
	add_s	$18, $22, $fp
	.loc	4 26 73
	mul_s	$20, $19, $19
	.loc	4 26 85
	mul_s	$21, $17, $17
	.loc	4 26 97
	mul_s	$22, $18, $18
	.loc	4 26 85
	add_s	$20, $20, $21
	.loc	4 26 97
	add_s	$20, $20, $22
	FPINVSQRT	$20, $20
	.loc	4 24 96
	mul_s	$21, $18, $20
	.loc	4 24 87
	mul_s	$18, $17, $20
	FPINV	$f24, $21
	FPINV	$17, $18
	.loc	4 24 78
	mul_s	$f31, $19, $20
	FPINV	$19, $f31
	c_olt_s	$f24, $zero
	move	$20, $f15
	movt	$20, $f10, $fcc0
	c_olt_s	$17, $zero
	move	$22, $f12
	movt	$22, $f9, $fcc0
	c_olt_s	$19, $zero
	move	$23, $f3
	movt	$23, $f2, $fcc0
	c_olt_s	$f24, $zero
	move	$fp, $f3
	movt	$fp, $f2, $fcc0
	c_olt_s	$17, $zero
	move	$f20, $f3
	movt	$f20, $f2, $fcc0
	subu	$f21, $f2, $23
	subu	$f20, $f9, $f20
	.loc	6 35 75
	addu	$f22, $f8, $f21
	subu	$f21, $f10, $fp
	.loc	6 36 79
	addu	$f23, $f8, $f20
	.loc	6 35 75
	LOAD	$fp, $f22, 0
	.loc	6 35 29
	addu	$f20, $f8, $23
	.loc	6 37 79
	addu	$f22, $f8, $f21
	.loc	6 36 79
	LOAD	$23, $f23, 0
	.loc	6 36 34
	addu	$f21, $f8, $22
	.loc	6 35 29
	LOAD	$22, $f20, 0
	.loc	6 37 79
	LOAD	$f20, $f22, 0
	.loc	6 37 34
	addu	$f22, $f8, $20
	.loc	6 36 34
	LOAD	$20, $f21, 0
	.loc	6 37 34
	LOAD	$f21, $f22, 0
	.loc	6 35 81
	sub_s	$fp, $fp, $f13
	.loc	6 36 85
	sub_s	$f22, $23, $f19
	.loc	6 35 35
	sub_s	$22, $22, $f13
	.loc	6 37 85
	sub_s	$23, $f20, $10
	.loc	6 35 92
	mul_s	$fp, $fp, $19
	.loc	6 36 39
	sub_s	$f20, $20, $f19
	.loc	6 36 96
	mul_s	$20, $f22, $17
	.loc	6 37 39
	sub_s	$f28, $f21, $10
	.loc	6 35 46
	mul_s	$22, $22, $19
	.loc	6 37 96
	mul_s	$23, $23, $f24
	FPMIN	$f21, $fp, $f6
	.loc	6 36 50
	mul_s	$fp, $f20, $17
	.loc	5 8 16
	FPMIN	$20, $20, $f21
	.loc	6 37 50
	mul_s	$f20, $f28, $f24
	FPMAX	$f21, $22, $f11
	.loc	5 8 16
	FPMIN	$20, $23, $20
	FPMAX	$f21, $fp, $f21
	mul_s	$22, $20, $f7
	FPMAX	$20, $f20, $f21
	.loc	6 41 23
	c_ole_s	$20, $22
	bc1t	.trax_main.5.d
	FPMIN	$20, $20, $f6
.trax_main.4:
	j	.trax_main.6
	move	$20, $f6
.trax_main.5:
	FPMIN	$20, $20, $f6
.trax_main.5.d:
	c_ole_s	$zero, $22
	movf	$20, $f6, $fcc0
.trax_main.6:
	.loc	5 8 16
	c_olt_s	$20, $f6
	bc1t	.trax_main.8.d
	.loc	1 31 18
	c_olt_s	$20, $zero
.trax_main.7:
	move	$17, $f14
	move	$f20, $f18
	.loc	5 8 16
	j	.trax_main.25
	move	$f27, $1
.trax_main.8:
	.loc	1 31 18
	c_olt_s	$20, $zero
.trax_main.8.d:
	bc1t	.trax_main.17
	.loc	1 24 44
	mul_s	$22, $5, $19
.trax_main.9:
	.loc	1 24 76
	mul_s	$19, $4, $19
	.loc	1 25 44
	mul_s	$f30, $6, $17
	.loc	1 25 76
	mul_s	$17, $7, $17
	.loc	1 27 33
	FPMIN	$f28, $22, $19
	.loc	1 27 53
	FPMIN	$23, $f30, $17
	.loc	1 32 27
	c_ole_s	$23, $f28
	bc1f	.trax_main.14
	.loc	1 26 44
	mul_s	$17, $f0, $f24
.trax_main.11:
	.loc	1 26 76
	mul_s	$19, $f1, $f24
	.loc	1 27 73
	FPMIN	$17, $17, $19
	.loc	1 32 39
	c_ole_s	$17, $f28
	bc1f	.trax_main.14
	c_olt_s	$20, $zero
.trax_main.13:
	move	$17, $f5
	movt	$17, $f4, $fcc0
	c_olt_s	$zero, $f31
	move	$18, $f5
	movt	$18, $f4, $fcc0
	.loc	1 34 32
	mul_s	$17, $17, $18
	move	$f20, $f3
	.loc	1 34 41
	j	.trax_main.25
	move	$f27, $f3
.trax_main.14:
	mul_s	$17, $f0, $f24
	mul_s	$19, $f1, $f24
	FPMIN	$17, $17, $19
	.loc	1 35 34
	c_ole_s	$17, $23
	bc1f	.trax_main.16
	c_olt_s	$20, $zero
.trax_main.15:
	move	$f28, $f5
	movt	$f28, $f4, $fcc0
	c_olt_s	$zero, $18
	move	$f31, $f5
	movt	$f31, $f4, $fcc0
	.loc	1 37 38
	mul_s	$f20, $f28, $f31
	move	$17, $f3
	.loc	1 37 41
	j	.trax_main.25
	move	$f27, $f3
.trax_main.16:
	c_olt_s	$20, $zero
	move	$17, $f5
	movt	$17, $f4, $fcc0
	c_olt_s	$zero, $21
	move	$18, $f5
	movt	$18, $f4, $fcc0
	.loc	1 40 44
	mul_s	$f27, $17, $18
	move	$17, $f3
	j	.trax_main.25
	move	$f20, $f3
.trax_main.17:
	mul_s	$f29, $5, $19
	mul_s	$19, $4, $19
	mul_s	$f30, $6, $17
	mul_s	$17, $7, $17
	.loc	1 28 33
	FPMAX	$f27, $f29, $19
	.loc	1 28 53
	FPMAX	$f21, $f30, $17
	.loc	1 43 27
	c_ole_s	$f27, $f21
	bc1f	.trax_main.22
	mul_s	$17, $f0, $f24
.trax_main.19:
	mul_s	$19, $f1, $f24
	.loc	1 28 73
	FPMAX	$17, $17, $19
	.loc	1 43 39
	c_ole_s	$f27, $17
	bc1f	.trax_main.22
	c_olt_s	$20, $zero
.trax_main.21:
	move	$17, $f5
	movt	$17, $f4, $fcc0
	c_olt_s	$zero, $f31
	move	$18, $f4
	movt	$18, $f5, $fcc0
	.loc	1 45 32
	mul_s	$17, $17, $18
	move	$f20, $f3
	.loc	1 45 41
	j	.trax_main.25
	move	$f27, $f3
.trax_main.22:
	mul_s	$17, $f0, $f24
	mul_s	$19, $f1, $f24
	FPMAX	$17, $17, $19
	.loc	1 46 34
	c_ole_s	$f21, $17
	bc1f	.trax_main.24
	c_olt_s	$20, $zero
.trax_main.23:
	move	$17, $f5
	movt	$17, $f4, $fcc0
	c_olt_s	$zero, $18
	move	$18, $f4
	movt	$18, $f5, $fcc0
	.loc	1 48 38
	mul_s	$f20, $17, $18
	move	$17, $f3
	.loc	1 48 41
	j	.trax_main.25
	move	$f27, $f3
.trax_main.24:
	c_olt_s	$20, $zero
	move	$17, $f5
	movt	$17, $f4, $fcc0
	c_olt_s	$zero, $21
	move	$18, $f4
	movt	$18, $f5, $fcc0
	.loc	1 51 44
	mul_s	$f27, $17, $18
	move	$17, $f3
	move	$f20, $f3
.trax_main.25:
	mul	$9, $9, $f2
	.loc	4 65 22
	addu	$9, $2, $9
	.loc	4 66 20
	STORE	$9, $17, 0
	.loc	4 67 20
	STORE	$9, $f20, 1
	.loc	4 68 20
	STORE	$9, $f27, 2
	.loc	1 16 69
	ATOMIC_INC	$9, $zero
	.loc	1 16 47
	slt	$17, $9, $3
	bnez	$17, .trax_main.3.d
	.loc	1 17 46
	div	$zero, $9, $8
.trax_main.28:
	.loc	1 16 47
	jr	$ra
	nop
.TRaX_INIT:
