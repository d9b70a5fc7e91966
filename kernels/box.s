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
	.file	5 "runtime/box.h"
	.file	6 "runtime/ray.h"
main:
trax_main:
.trax_main.0:
	.loc	1 16 30
	ATOMIC_INC	$9, $zero
	.loc	2 91 50
	LOAD	$2, $zero, 10
	.loc	2 89 47
	LOAD	$f1, $zero, 8
	.loc	3 32 67
	LOAD	$3, $zero, 11
	.loc	2 84 48
	LOAD	$8, $zero, 1
	.loc	4 53 63
	LOAD	$f2, $2, 0
	.loc	4 53 79
	LOAD	$f11, $2, 1
	.loc	4 53 95
	LOAD	$10, $2, 2
	.loc	2 85 48
	LOAD	$5, $zero, 4
	.loc	5 31 26
	sub_s	$15, $f2, $f2
	.loc	5 31 48
	sub_s	$25, $f11, $f11
	.loc	4 53 63
	LOAD	$7, $f1, 0
	LOAD	$f0, $f1, 3
	.loc	4 53 79
	LOAD	$f3, $f1, 1
	LOAD	$f4, $f1, 4
	.loc	4 53 95
	LOAD	$f5, $f1, 2
	LOAD	$f6, $f1, 5
	.loc	5 31 48
	add_s	$6, $15, $25
	.loc	5 31 70
	sub_s	$f7, $10, $10
	.loc	4 53 63
	LOAD	$11, $2, 12
	LOAD	$12, $2, 15
	.loc	2 86 53
	LOAD	$13, $zero, 2
	.loc	4 53 63
	LOAD	$14, $2, 18
	.loc	2 87 53
	LOAD	$15, $zero, 5
	.loc	4 53 79
	LOAD	$24, $2, 13
	LOAD	$25, $2, 16
	LOAD	$26, $2, 19
	.loc	4 53 95
	LOAD	$27, $2, 14
	LOAD	$1, $2, 17
	LOAD	$2, $2, 20
	.loc	4 53 63
	LOAD	$f13, $3, 0
	.loc	4 53 79
	LOAD	$f15, $3, 1
	.loc	4 53 95
	LOAD	$f17, $3, 2
	.loc	2 88 55
	LOAD	$3, $zero, 7
	LOADIMM	$4, 2139095040
	LOADIMM	$f8, 1
	.loc	1 16 47
	mul	$5, $8, $5
	.loc	5 31 70
	add_s	$6, $6, $f7
	.loc	5 44 36
	c_ole_s	$zero, $4
	.loc	1 25 33
	sub_s	$7, $7, $f2
	.loc	1 25 65
	sub_s	$f0, $f0, $f2
	.loc	1 26 33
	sub_s	$f3, $f3, $f11
	.loc	1 26 65
	sub_s	$f19, $f4, $f11
	.loc	1 27 33
	sub_s	$f4, $f5, $10
	.loc	1 27 65
	sub_s	$f5, $f6, $10
	LOADIMM	$f6, 3
	.loc	1 38 41
	LOADIMM	$f7, 0
	LOADIMM	$f9, 1056964608
	LOADIMM	$f10, 1065353216
	LOADIMM	$f12, 1065353219
	LOADIMM	$f14, 4
	LOADIMM	$f16, 5
	LOADIMM	$f18, -8388608
	.loc	5 32 65
	LOADIMM	$f21, 2147483647
	LOADIMM	$16, 1073741824
	move	$22, $f8
	.loc	1 16 47
	slt	$20, $9, $5
	beqz	$20, .trax_main.32
	.loc	5 44 36
	movf	$22, $zero, $fcc0
.trax_main.3:
	.loc	1 17 46
	div	$zero, $9, $8
.trax_main.3.d:
	mfhi	$23
	.loc	6 53 24
	cvt_s_w	$23, $23
	.loc	1 17 58
	mflo	$17
	add_s	$23, $23, $f9
	.loc	6 54 24
	cvt_s_w	$17, $17
	mul_s	$23, $23, $16
	add_s	$17, $17, $f9
	.loc	6 53 43
	mul_s	$fp, $23, $13
	mul_s	$18, $17, $16
	sub_s	$17, $fp, $f10
	.loc	6 54 43
	mul_s	$18, $18, $15
	.loc	4 25 78
	mul_s	$f22, $12, $17
	sub_s	$19, $18, $f10
	.loc	4 25 87
	mul_s	$21, $25, $17
	.loc	4 22 82
	add_s	$18, $11, $f22
	.loc	4 25 78
	mul_s	$20, $14, $19
	.loc	4 22 93
	add_s	$21, $24, $21
	.loc	4 25 87
	mul_s	$23, $26, $19
	.loc	4 25 96
	mul_s	$fp, $1, $17
	.loc	4 22 82
	add_s	$17, $18, $20
	.loc	4 22 93
	add_s	$18, $21, $23
	.loc	4 22 104
	add_s	$20, $27, $fp
	.loc	4 25 96
	mul_s	$19, $2, $19
	.loc	4 27 73
	mul_s	$21, $17, $17
	.loc	4 27 85
	mul_s	$23, $18, $18
	.loc	4 22 104
	add_s	$19, $20, $19
	.loc	4 27 85
	add_s	$20, $21, $23
	.loc	4 27 97
	mul_s	$21, $19, $19
	add_s	$20, $20, $21
	FPINVSQRT	$20, $20
	.loc	4 25 78
	mul_s	$17, $17, $20
	.loc	4 25 87
	mul_s	$f20, $18, $20
	.loc	5 31 92
	sub_s	$21, $17, $17
	.loc	5 31 114
	sub_s	$18, $f20, $f20
	.loc	5 31 92
	add_s	$21, $6, $21
	.loc	4 25 96
	mul_s	$f27, $19, $20
	.loc	5 31 114
	add_s	$18, $21, $18
	.loc	5 31 136
	sub_s	$19, $f27, $f27
	add_s	$18, $18, $19
	.loc	5 32 17
	c_eq_s	$18, $zero
	bc1f	.trax_main.6
	move	$fp, $f7
.trax_main.5:
	.loc	5 32 31
	and_m	$18, $17, $f21
	.loc	5 32 48
	and_m	$19, $f20, $f21
	add_s	$18, $18, $19
	.loc	5 32 65
	and_m	$19, $f27, $f21
	add_s	$18, $18, $19
	c_olt_s	$zero, $18
	move	$fp, $f8
	movf	$fp, $zero, $fcc0
.trax_main.6:
	move	$18, $22
	movz	$18, $f7, $fp
	.loc	6 10 25
	bnez	$18, .trax_main.8
	move	$18, $f15
.trax_main.7:
	move	$17, $f17
	j	.trax_main.29
	move	$f29, $f13
.trax_main.8:
	FPINV	$18, $f27
	FPINV	$f22, $f20
	FPINV	$f24, $17
	c_olt_s	$18, $zero
	move	$19, $f7
	movt	$19, $f6, $fcc0
	c_olt_s	$f22, $zero
	move	$20, $f7
	movt	$20, $f6, $fcc0
	c_olt_s	$f24, $zero
	move	$23, $f7
	movt	$23, $f6, $fcc0
	subu	$fp, $f6, $23
	subu	$21, $f14, $20
	.loc	5 71 75
	addu	$fp, $f1, $fp
	subu	$f23, $f16, $19
	.loc	5 72 79
	addu	$f25, $f1, $21
	.loc	5 71 75
	LOAD	$21, $fp, 0
	.loc	5 71 29
	addu	$fp, $f1, $23
	.loc	5 73 79
	addu	$f26, $f1, $f23
	.loc	5 72 79
	LOAD	$23, $f25, 0
	addu	$f25, $f1, $20
	.loc	5 71 29
	LOAD	$f23, $fp, 0
	.loc	5 73 79
	LOAD	$20, $f26, 0
	addu	$f31, $f1, $19
	.loc	5 72 34
	LOAD	$f28, $f25, 1
	.loc	5 73 34
	LOAD	$19, $f31, 2
	.loc	5 71 81
	sub_s	$fp, $21, $f2
	.loc	5 72 85
	sub_s	$21, $23, $f11
	.loc	5 71 35
	sub_s	$f29, $f23, $f2
	.loc	5 73 85
	sub_s	$23, $20, $10
	.loc	5 71 92
	mul_s	$f25, $fp, $f24
	.loc	5 72 39
	sub_s	$20, $f28, $f11
	.loc	5 72 96
	mul_s	$fp, $21, $f22
	.loc	5 73 39
	sub_s	$19, $19, $10
	.loc	5 71 46
	mul_s	$21, $f29, $f24
	.loc	5 73 96
	mul_s	$f23, $23, $18
	mul_s	$23, $f25, $f12
	.loc	5 72 50
	mul_s	$20, $20, $f22
	mul_s	$fp, $fp, $f12
	.loc	5 73 50
	mul_s	$19, $19, $18
	FPMAX	$f25, $21, $f18
	mul_s	$21, $f23, $f12
	FPMIN	$23, $23, $4
	.loc	5 75 36
	FPMAX	$20, $20, $f25
	.loc	5 76 36
	FPMIN	$23, $fp, $23
	.loc	5 75 36
	FPMAX	$f28, $19, $20
	.loc	5 76 36
	FPMIN	$19, $21, $23
	.loc	1 22 49
	c_ole_s	$f28, $19
	bc1t	.trax_main.10.d
	.loc	1 22 72
	c_ole_s	$zero, $19
.trax_main.9:
	move	$17, $f17
	move	$18, $f15
	.loc	1 22 49
	j	.trax_main.29
	move	$f29, $f13
.trax_main.10:
	.loc	1 22 72
	c_ole_s	$zero, $19
.trax_main.10.d:
	bc1t	.trax_main.12.d
	mul_s	$19, $7, $f24
.trax_main.11:
	move	$17, $f17
	move	$18, $f15
	j	.trax_main.29
	move	$f29, $f13
.trax_main.12:
	mul_s	$19, $7, $f24
.trax_main.12.d:
	mul_s	$20, $f0, $f24
	mul_s	$21, $f3, $f22
	.loc	1 32 18
	c_olt_s	$f28, $zero
	bc1t	.trax_main.21
	mul_s	$23, $f19, $f22
.trax_main.13:
	.loc	1 28 33
	FPMIN	$20, $19, $20
	.loc	1 28 53
	FPMIN	$19, $21, $23
	.loc	1 33 27
	c_ole_s	$19, $20
	bc1f	.trax_main.18
	.loc	1 27 44
	mul_s	$21, $f4, $18
.trax_main.15:
	.loc	1 27 76
	mul_s	$23, $f5, $18
	.loc	1 28 73
	FPMIN	$21, $21, $23
	.loc	1 33 39
	c_ole_s	$21, $20
	bc1f	.trax_main.18
	c_olt_s	$f28, $zero
.trax_main.17:
	move	$18, $f10
	movt	$18, $f9, $fcc0
	c_olt_s	$zero, $17
	move	$17, $f10
	movt	$17, $f9, $fcc0
	.loc	1 35 32
	mul_s	$f29, $18, $17
	move	$17, $f7
	.loc	1 35 41
	j	.trax_main.29
	move	$18, $f7
.trax_main.18:
	mul_s	$17, $f4, $18
	mul_s	$18, $f5, $18
	c_olt_s	$f28, $zero
	FPMIN	$18, $17, $18
	move	$17, $f10
	movt	$17, $f9, $fcc0
	.loc	1 36 34
	c_ole_s	$18, $19
	bc1f	.trax_main.20
	c_olt_s	$zero, $f20
.trax_main.19:
	move	$18, $f10
	movt	$18, $f9, $fcc0
	.loc	1 38 38
	mul_s	$18, $17, $18
	move	$17, $f7
	.loc	1 38 41
	j	.trax_main.29
	move	$f29, $f7
.trax_main.20:
	c_olt_s	$zero, $f27
	move	$18, $f10
	movt	$18, $f9, $fcc0
	.loc	1 41 44
	mul_s	$17, $17, $18
	move	$18, $f7
	j	.trax_main.29
	move	$f29, $f7
.trax_main.21:
	.loc	1 29 33
	FPMAX	$19, $19, $20
	.loc	1 29 53
	FPMAX	$f29, $21, $23
	.loc	1 44 27
	c_ole_s	$19, $f29
	bc1f	.trax_main.26
	mul_s	$20, $f4, $18
.trax_main.23:
	mul_s	$21, $f5, $18
	.loc	1 29 73
	FPMAX	$20, $20, $21
	.loc	1 44 39
	c_ole_s	$19, $20
	bc1f	.trax_main.26
	c_olt_s	$f28, $zero
.trax_main.25:
	move	$18, $f10
	movt	$18, $f9, $fcc0
	c_olt_s	$zero, $17
	move	$17, $f9
	movt	$17, $f10, $fcc0
	.loc	1 46 32
	mul_s	$f29, $18, $17
	move	$17, $f7
	.loc	1 46 41
	j	.trax_main.29
	move	$18, $f7
.trax_main.26:
	mul_s	$17, $f4, $18
	mul_s	$18, $f5, $18
	c_olt_s	$f28, $zero
	FPMAX	$18, $17, $18
	move	$17, $f10
	movt	$17, $f9, $fcc0
	.loc	1 47 34
	c_ole_s	$f29, $18
	bc1f	.trax_main.28
	c_olt_s	$zero, $f20
.trax_main.27:
	move	$18, $f9
	movt	$18, $f10, $fcc0
	.loc	1 49 38
	mul_s	$18, $17, $18
	move	$17, $f7
	.loc	1 49 41
	j	.trax_main.29
	move	$f29, $f7
.trax_main.28:
	c_olt_s	$zero, $f27
	move	$18, $f9
	movt	$18, $f10, $fcc0
	.loc	1 52 44
	mul_s	$17, $17, $18
	move	$18, $f7
	move	$f29, $f7
.trax_main.29:
	mul	$9, $9, $f6
	.loc	4 58 22
	addu	$9, $3, $9
	.loc	4 59 20
	STORE	$9, $f29, 0
	.loc	4 60 20
	STORE	$9, $18, 1
	.loc	4 61 20
	STORE	$9, $17, 2
	.loc	1 16 69
	ATOMIC_INC	$9, $zero
	.loc	1 16 47
	slt	$f22, $9, $5
	bnez	$f22, .trax_main.3.d
	.loc	1 17 46
	div	$zero, $9, $8
.trax_main.32:
	.loc	1 16 47
	jr	$ra
	nop
.TRaX_INIT:
