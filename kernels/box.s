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
	LOAD	$f7, $zero, 8
	.loc	3 32 67
	LOAD	$4, $zero, 11
	.loc	2 84 48
	LOAD	$8, $zero, 1
	.loc	4 53 63
	LOAD	$f8, $2, 0
	.loc	4 53 79
	LOAD	$f17, $2, 1
	.loc	4 53 95
	LOAD	$10, $2, 2
	.loc	2 85 48
	LOAD	$7, $zero, 4
	.loc	5 31 26
	sub_s	$3, $f8, $f8
	.loc	5 31 48
	sub_s	$5, $f17, $f17
	.loc	4 53 63
	LOAD	$f1, $f7, 0
	LOAD	$f2, $f7, 3
	.loc	4 53 79
	LOAD	$f3, $f7, 1
	LOAD	$f4, $f7, 4
	.loc	4 53 95
	LOAD	$f9, $f7, 2
	LOAD	$f10, $f7, 5
	.loc	5 31 48
	add_s	$f0, $3, $5
	.loc	5 31 70
	sub_s	$f5, $10, $10
	.loc	4 53 63
	LOAD	$11, $2, 12
	LOAD	$12, $2, 15
	.loc	2 86 53
	LOAD	$24, $zero, 2
	.loc	4 53 63
	LOAD	$13, $2, 18
	.loc	2 87 53
	LOAD	$14, $zero, 5
	.loc	4 53 79
	LOAD	$15, $2, 13
	LOAD	$25, $2, 16
	LOAD	$26, $2, 19
	.loc	4 53 95
	LOAD	$27, $2, 14
	LOAD	$1, $2, 17
	LOAD	$2, $2, 20
	.loc	4 53 63
	LOAD	$f19, $4, 0
	.loc	4 53 79
	LOAD	$3, $4, 1
	.loc	4 53 95
	LOAD	$4, $4, 2
	.loc	2 88 55
	LOAD	$5, $zero, 7
	LOADIMM	$6, 2139095040
	LOADIMM	$f14, 1
	.loc	1 16 47
	mul	$7, $8, $7
	.loc	5 31 70
	add_s	$f0, $f0, $f5
	.loc	5 44 36
	c_ole_s	$zero, $6
	.loc	1 25 33
	sub_s	$f6, $f1, $f8
	.loc	1 25 65
	sub_s	$f5, $f2, $f8
	.loc	1 26 33
	sub_s	$f3, $f3, $f17
	.loc	1 26 65
	sub_s	$f2, $f4, $f17
	.loc	1 27 33
	sub_s	$f1, $f9, $10
	.loc	1 27 65
	sub_s	$f4, $f10, $10
	LOADIMM	$f9, 3
	.loc	1 38 41
	LOADIMM	$f10, 0
	LOADIMM	$f11, 1056964608
	LOADIMM	$f12, 1065353216
	LOADIMM	$f13, 1065353219
	LOADIMM	$f15, 4
	LOADIMM	$f16, 5
	LOADIMM	$f18, -8388608
	.loc	5 32 65
	LOADIMM	$f27, 2147483647
	LOADIMM	$16, 1073741824
	move	$f23, $f14
	.loc	1 16 47
	slt	$f21, $9, $7
	beqz	$f21, .trax_main.32
	.loc	5 44 36
	movf	$f23, $zero, $fcc0
.trax_main.3:
	.loc	1 17 46
	div	$zero, $9, $8
.trax_main.3.d:
	mfhi	$f24
	.loc	6 53 24
	cvt_s_w	$f24, $f24
	.loc	1 17 58
	mflo	$21
	add_s	$f24, $f24, $f11
	.loc	6 54 24
	cvt_s_w	$22, $21
	mul_s	$f24, $f24, $16
	add_s	$22, $22, $f11
	.loc	6 53 43
	mul_s	$f25, $f24, $24
	mul_s	$22, $22, $16
	sub_s	$17, $f25, $f12
	.loc	6 54 43
	mul_s	$23, $22, $14
	.loc	4 25 78
	mul_s	$f28, $12, $17
	sub_s	$19, $23, $f12
	.loc	4 25 87
	mul_s	$21, $25, $17
	.loc	4 22 82
	add_s	$fp, $11, $f28
	.loc	4 25 78
	mul_s	$f21, $13, $19
	.loc	4 22 93
	add_s	$20, $15, $21
	.loc	4 25 87
	mul_s	$22, $26, $19
	.loc	4 25 96
	mul_s	$21, $1, $17
	.loc	4 22 82
	add_s	$17, $fp, $f21
	.loc	4 22 93
	add_s	$18, $20, $22
	.loc	4 22 104
	add_s	$20, $27, $21
	.loc	4 25 96
	mul_s	$19, $2, $19
	.loc	4 27 73
	mul_s	$f20, $17, $17
	.loc	4 27 85
	mul_s	$f22, $18, $18
	.loc	4 22 104
	add_s	$19, $20, $19
	.loc	4 27 85
	add_s	$20, $f20, $f22
	.loc	4 27 97
	mul_s	$21, $19, $19
	add_s	$20, $20, $21
	FPINVSQRT	$20, $20
	.loc	4 25 78
	mul_s	$17, $17, $20
	.loc	4 25 87
	mul_s	$f20, $18, $20
	.loc	5 31 92
	sub_s	$22, $17, $17
	.loc	5 31 114
	sub_s	$21, $f20, $f20
	.loc	5 31 92
	add_s	$22, $f0, $22
	.loc	4 25 96
	mul_s	$f29, $19, $20
	.loc	5 31 114
	add_s	$18, $22, $21
	.loc	5 31 136
	sub_s	$19, $f29, $f29
	add_s	$18, $18, $19
	.loc	5 32 17
	c_eq_s	$18, $zero
	bc1f	.trax_main.6
	move	$fp, $f10
.trax_main.5:
	.loc	5 32 31
	and_m	$19, $17, $f27
	.loc	5 32 48
	and_m	$21, $f20, $f27
	add_s	$18, $19, $21
	.loc	5 32 65
	and_m	$20, $f29, $f27
	add_s	$19, $18, $20
	c_olt_s	$zero, $19
	move	$fp, $f14
	movf	$fp, $zero, $fcc0
.trax_main.6:
	move	$19, $f23
	movz	$19, $f10, $fp
	.loc	6 10 25
	bnez	$19, .trax_main.8.d
	FPINV	$18, $f29
.trax_main.7:
	move	$17, $4
	move	$18, $3
	j	.trax_main.29
	move	$f29, $f19
.trax_main.8:
	FPINV	$18, $f29
.trax_main.8.d:
	FPINV	$19, $f20
	FPINV	$20, $17
	c_olt_s	$18, $zero
	move	$21, $f10
	movt	$21, $f9, $fcc0
	c_olt_s	$19, $zero
	move	$22, $f10
	movt	$22, $f9, $fcc0
	c_olt_s	$20, $zero
	move	$fp, $f10
	movt	$fp, $f9, $fcc0
	subu	$f21, $f9, $fp
	subu	$23, $f15, $22
	.loc	5 71 75
	addu	$f24, $f7, $f21
	subu	$f21, $f16, $21
	.loc	5 72 79
	addu	$f22, $f7, $23
	.loc	5 71 75
	LOAD	$23, $f24, 0
	.loc	5 71 29
	addu	$f25, $f7, $fp
	.loc	5 73 79
	addu	$f21, $f7, $f21
	.loc	5 72 79
	LOAD	$fp, $f22, 0
	addu	$f31, $f7, $22
	.loc	5 71 29
	LOAD	$f28, $f25, 0
	.loc	5 73 79
	LOAD	$f21, $f21, 0
	addu	$21, $f7, $21
	.loc	5 72 34
	LOAD	$22, $f31, 1
	.loc	5 73 34
	LOAD	$21, $21, 2
	.loc	5 71 81
	sub_s	$f24, $23, $f8
	.loc	5 72 85
	sub_s	$fp, $fp, $f17
	.loc	5 71 35
	sub_s	$23, $f28, $f8
	.loc	5 73 85
	sub_s	$f22, $f21, $10
	.loc	5 71 92
	mul_s	$f21, $f24, $20
	.loc	5 72 39
	sub_s	$22, $22, $f17
	.loc	5 72 96
	mul_s	$fp, $fp, $19
	.loc	5 73 39
	sub_s	$21, $21, $10
	.loc	5 71 46
	mul_s	$23, $23, $20
	.loc	5 73 96
	mul_s	$f28, $f22, $18
	mul_s	$f21, $f21, $f13
	.loc	5 72 50
	mul_s	$22, $22, $19
	mul_s	$fp, $fp, $f13
	.loc	5 73 50
	mul_s	$21, $21, $18
	FPMAX	$f22, $23, $f18
	mul_s	$23, $f28, $f13
	FPMIN	$f21, $f21, $6
	.loc	5 75 36
	FPMAX	$22, $22, $f22
	.loc	5 76 36
	FPMIN	$fp, $fp, $f21
	.loc	5 75 36
	FPMAX	$f22, $21, $22
	.loc	5 76 36
	FPMIN	$21, $23, $fp
	.loc	1 22 49
	c_ole_s	$f22, $21
	bc1t	.trax_main.10.d
	.loc	1 22 72
	c_ole_s	$zero, $21
.trax_main.9:
	move	$17, $4
	move	$18, $3
	.loc	1 22 49
	j	.trax_main.29
	move	$f29, $f19
.trax_main.10:
	.loc	1 22 72
	c_ole_s	$zero, $21
.trax_main.10.d:
	bc1t	.trax_main.12.d
	.loc	1 32 18
	c_olt_s	$f22, $zero
.trax_main.11:
	move	$17, $4
	move	$18, $3
	.loc	1 22 72
	j	.trax_main.29
	move	$f29, $f19
.trax_main.12:
	.loc	1 32 18
	c_olt_s	$f22, $zero
.trax_main.12.d:
	bc1t	.trax_main.21
	.loc	1 25 44
	mul_s	$21, $f6, $20
.trax_main.13:
	.loc	1 25 76
	mul_s	$20, $f5, $20
	.loc	1 26 44
	mul_s	$22, $f3, $19
	.loc	1 26 76
	mul_s	$19, $f2, $19
	.loc	1 28 33
	FPMIN	$20, $21, $20
	.loc	1 28 53
	FPMIN	$19, $22, $19
	.loc	1 33 27
	c_ole_s	$19, $20
	bc1f	.trax_main.18
	.loc	1 27 44
	mul_s	$21, $f1, $18
.trax_main.15:
	.loc	1 27 76
	mul_s	$22, $f4, $18
	.loc	1 28 73
	FPMIN	$21, $21, $22
	.loc	1 33 39
	c_ole_s	$21, $20
	bc1f	.trax_main.18
	c_olt_s	$f22, $zero
.trax_main.17:
	move	$18, $f12
	movt	$18, $f11, $fcc0
	c_olt_s	$zero, $17
	move	$17, $f12
	movt	$17, $f11, $fcc0
	.loc	1 35 32
	mul_s	$f29, $18, $17
	move	$17, $f10
	.loc	1 35 41
	j	.trax_main.29
	move	$18, $f10
.trax_main.18:
	mul_s	$17, $f1, $18
	mul_s	$18, $f4, $18
	FPMIN	$17, $17, $18
	.loc	1 36 34
	c_ole_s	$17, $19
	bc1f	.trax_main.20
	c_olt_s	$f22, $zero
.trax_main.19:
	move	$17, $f12
	movt	$17, $f11, $fcc0
	c_olt_s	$zero, $f20
	move	$18, $f12
	movt	$18, $f11, $fcc0
	.loc	1 38 38
	mul_s	$18, $17, $18
	move	$17, $f10
	.loc	1 38 41
	j	.trax_main.29
	move	$f29, $f10
.trax_main.20:
	c_olt_s	$f22, $zero
	move	$17, $f12
	movt	$17, $f11, $fcc0
	c_olt_s	$zero, $f29
	move	$18, $f12
	movt	$18, $f11, $fcc0
	.loc	1 41 44
	mul_s	$17, $17, $18
	move	$18, $f10
	j	.trax_main.29
	move	$f29, $f10
.trax_main.21:
	mul_s	$21, $f6, $20
	mul_s	$20, $f5, $20
	mul_s	$22, $f3, $19
	mul_s	$19, $f2, $19
	.loc	1 29 33
	FPMAX	$20, $21, $20
	.loc	1 29 53
	FPMAX	$19, $22, $19
	.loc	1 44 27
	c_ole_s	$20, $19
	bc1f	.trax_main.26
	mul_s	$21, $f1, $18
.trax_main.23:
	mul_s	$22, $f4, $18
	.loc	1 29 73
	FPMAX	$21, $21, $22
	.loc	1 44 39
	c_ole_s	$20, $21
	bc1f	.trax_main.26
	c_olt_s	$f22, $zero
.trax_main.25:
	move	$18, $f12
	movt	$18, $f11, $fcc0
	c_olt_s	$zero, $17
	move	$17, $f11
	movt	$17, $f12, $fcc0
	.loc	1 46 32
	mul_s	$f29, $18, $17
	move	$17, $f10
	.loc	1 46 41
	j	.trax_main.29
	move	$18, $f10
.trax_main.26:
	mul_s	$17, $f1, $18
	mul_s	$18, $f4, $18
	FPMAX	$17, $17, $18
	.loc	1 47 34
	c_ole_s	$19, $17
	bc1f	.trax_main.28
	c_olt_s	$f22, $zero
.trax_main.27:
	move	$17, $f12
	movt	$17, $f11, $fcc0
	c_olt_s	$zero, $f20
	move	$18, $f11
	movt	$18, $f12, $fcc0
	.loc	1 49 38
	mul_s	$18, $17, $18
	move	$17, $f10
	.loc	1 49 41
	j	.trax_main.29
	move	$f29, $f10
.trax_main.28:
	c_olt_s	$f22, $zero
	move	$17, $f12
	movt	$17, $f11, $fcc0
	c_olt_s	$zero, $f29
	move	$18, $f11
	movt	$18, $f12, $fcc0
	.loc	1 52 44
	mul_s	$17, $17, $18
	move	$18, $f10
	move	$f29, $f10
.trax_main.29:
	mul	$9, $9, $f9
	.loc	4 58 22
	addu	$9, $5, $9
	.loc	4 59 20
	STORE	$9, $f29, 0
	.loc	4 60 20
	STORE	$9, $18, 1
	.loc	4 61 20
	STORE	$9, $17, 2
	.loc	1 16 69
	ATOMIC_INC	$9, $zero
	.loc	1 16 47
	slt	$f29, $9, $7
	bnez	$f29, .trax_main.3.d
	.loc	1 17 46
	div	$zero, $9, $8
.trax_main.32:
	.loc	1 16 47
	jr	$ra
	nop
.TRaX_INIT:
