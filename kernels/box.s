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
	.file	2 "runtime/vec3.h"
	.file	3 "kernels/box.c"
	.file	4 "runtime/box.h"
	.file	5 "runtime/ray.h"
main:
trax_main:
.trax_main.0:
	.loc	1 91 50
	LOAD	$15, $zero, 10
	LOAD	$8, $zero, 8
	LOADIMM	$2, 2139095040
	LOADIMM	$9, 1
	.loc	2 53 63
	LOAD	$f1, $15, 0
	.loc	2 53 79
	LOAD	$f6, $15, 1
	.loc	2 53 95
	LOAD	$f11, $15, 2
	.loc	2 53 63
	LOAD	$10, $15, 12
	.loc	2 53 79
	LOAD	$f15, $15, 13
	.loc	2 53 95
	LOAD	$f7, $15, 14
	.loc	2 53 63
	LOAD	$11, $15, 15
	.loc	2 53 79
	LOAD	$12, $15, 16
	.loc	2 53 95
	LOAD	$f12, $15, 17
	.loc	2 53 63
	LOAD	$13, $15, 18
	.loc	2 53 79
	LOAD	$14, $15, 19
	.loc	2 53 95
	LOAD	$f13, $15, 20
	.loc	2 53 63
	LOAD	$5, $8, 0
	.loc	2 53 79
	LOAD	$4, $8, 1
	.loc	2 53 95
	LOAD	$3, $8, 2
	.loc	2 53 63
	LOAD	$f0, $8, 3
	.loc	2 53 79
	LOAD	$7, $8, 4
	.loc	2 53 95
	LOAD	$6, $8, 5
	.loc	3 16 30
	ATOMIC_INC	$f4, $zero
	LOAD	$25, $zero, 1
	LOAD	$f5, $zero, 4
	.loc	4 31 26
	sub_s	$f3, $f1, $f1
	.loc	4 31 48
	sub_s	$f8, $f6, $f6
	LOAD	$1, $zero, 11
	LOAD	$26, $zero, 2
	LOAD	$15, $zero, 5
	add_s	$f8, $f3, $f8
	.loc	4 31 70
	sub_s	$f9, $f11, $f11
	LOAD	$24, $zero, 7
	.loc	3 16 47
	mul	$27, $25, $f5
	.loc	4 31 70
	add_s	$f5, $f8, $f9
	.loc	4 44 36
	c_ole_s	$zero, $2
	.loc	3 25 33
	sub_s	$f18, $5, $f1
	.loc	3 25 65
	sub_s	$f17, $f0, $f1
	.loc	3 26 33
	sub_s	$f19, $4, $f6
	.loc	3 26 65
	sub_s	$f16, $7, $f6
	.loc	3 27 33
	sub_s	$3, $3, $f11
	.loc	3 27 65
	sub_s	$4, $6, $f11
	LOADIMM	$5, 3
	.loc	3 38 41
	LOADIMM	$6, 0
	LOADIMM	$7, 1056964608
	LOADIMM	$f0, 1065353216
	LOADIMM	$f2, 1065353219
	LOADIMM	$f3, -8388608
	.loc	4 32 65
	LOADIMM	$f10, 2147483647
	LOADIMM	$f8, 5
	LOADIMM	$f9, 4
	LOADIMM	$f14, 1073741824
	move	$16, $9
	.loc	3 16 47
	slt	$18, $f4, $27
	beqz	$18, .trax_main.32
	.loc	4 44 36
	movf	$16, $zero, $fcc0
.trax_main.3:
	.loc	3 17 46
	div	$zero, $f4, $25
	.loc	2 53 63
	LOAD	$19, $1, 0
	.loc	2 53 79
	LOAD	$18, $1, 1
	.loc	2 53 95
	LOAD	$17, $1, 2
	.loc	3 17 46
	mfhi	$22
	.loc	5 53 24
	cvt_s_w	$22, $22
	.loc	3 17 58
	mflo	$20
	add_s	$23, $22, $7
	.loc	5 54 24
	cvt_s_w	$20, $20
	mul_s	$23, $23, $f14
	add_s	$20, $20, $7
	.loc	5 53 43
	mul_s	$fp, $23, $26
	mul_s	$21, $20, $f14
	sub_s	$20, $fp, $f0
	.loc	5 54 43
	mul_s	$21, $21, $15
	.loc	2 25 78
	mul_s	$f21, $11, $20
	sub_s	$22, $21, $f0
	.loc	2 25 87
	mul_s	$fp, $12, $20
	.loc	2 22 82
	add_s	$21, $10, $f21
	.loc	2 25 78
	mul_s	$23, $13, $22
	.loc	2 22 93
	add_s	$fp, $f15, $fp
	.loc	2 25 87
	mul_s	$f20, $14, $22
	.loc	2 25 96
	mul_s	$f21, $f12, $20
	.loc	2 22 82
	add_s	$20, $21, $23
	.loc	2 22 93
	add_s	$21, $fp, $f20
	.loc	2 22 104
	add_s	$23, $f7, $f21
	.loc	2 25 96
	mul_s	$fp, $f13, $22
	.loc	2 27 73
	mul_s	$22, $20, $20
	.loc	2 27 85
	mul_s	$f20, $21, $21
	.loc	2 22 104
	add_s	$fp, $23, $fp
	.loc	2 27 85
	add_s	$22, $22, $f20
	.loc	2 27 97
	mul_s	$23, $fp, $fp
	add_s	$22, $22, $23
	FPINVSQRT	$f21, $22
	.loc	2 25 78
	mul_s	$20, $20, $f21
	.loc	2 25 87
	mul_s	$f20, $21, $f21
	FPINV	$23, $20
	FPINV	$22, $f20
	.loc	2 25 96
	mul_s	$f26, $fp, $f21
	.loc	4 31 92
	sub_s	$fp, $20, $20
	FPINV	$21, $f26
	add_s	$f21, $f5, $fp
	.loc	4 31 114
	sub_s	$f22, $f20, $f20
	.loc	4 31 136
	sub_s	$fp, $f26, $f26
	.loc	4 31 114
	add_s	$f21, $f21, $f22
	c_olt_s	$23, $zero
	move	$f22, $6
	movt	$f22, $5, $fcc0
	c_olt_s	$22, $zero
	move	$f23, $6
	movt	$f23, $5, $fcc0
	c_olt_s	$21, $zero
	move	$f24, $6
	movt	$f24, $5, $fcc0
	subu	$f27, $5, $f22
	subu	$f30, $f9, $f23
	subu	$f25, $f8, $f24
	.loc	4 71 29
	addu	$f28, $8, $f22
	.loc	4 71 75
	addu	$f27, $8, $f27
	addu	$f29, $8, $f23
	.loc	4 72 79
	addu	$f22, $8, $f30
	addu	$f30, $8, $f24
	.loc	4 73 79
	addu	$f31, $8, $f25
	.loc	4 71 29
	LOAD	$f24, $f28, 0
	.loc	4 71 75
	LOAD	$f25, $f27, 0
	.loc	4 72 34
	LOAD	$f23, $f29, 1
	.loc	4 72 79
	LOAD	$f28, $f22, 0
	.loc	4 73 34
	LOAD	$f22, $f30, 2
	.loc	4 73 79
	LOAD	$f27, $f31, 0
	.loc	4 31 136
	add_s	$fp, $f21, $fp
	.loc	4 32 17
	c_eq_s	$fp, $zero
	bc1f	.trax_main.6
	move	$fp, $6
.trax_main.5:
	.loc	4 32 31
	and_m	$fp, $20, $f10
	.loc	4 32 48
	and_m	$f21, $f20, $f10
	add_s	$fp, $fp, $f21
	.loc	4 32 65
	and_m	$f21, $f26, $f10
	add_s	$fp, $fp, $f21
	c_olt_s	$zero, $fp
	move	$fp, $9
	movf	$fp, $zero, $fcc0
.trax_main.6:
	move	$f21, $16
	movz	$f21, $6, $fp
	.loc	5 10 25
	beqz	$f21, .trax_main.29
	.loc	4 71 81
	sub_s	$f21, $f25, $f1
.trax_main.8:
	.loc	4 72 85
	sub_s	$f25, $f28, $f6
	.loc	4 71 35
	sub_s	$fp, $f24, $f1
	.loc	4 73 85
	sub_s	$f24, $f27, $f11
	.loc	4 71 92
	mul_s	$f27, $f21, $23
	.loc	4 72 39
	sub_s	$f21, $f23, $f6
	.loc	4 72 96
	mul_s	$f23, $f25, $22
	.loc	4 73 39
	sub_s	$f25, $f22, $f11
	.loc	4 71 46
	mul_s	$f22, $fp, $23
	.loc	4 73 96
	mul_s	$fp, $f24, $21
	mul_s	$f24, $f27, $f2
	.loc	4 72 50
	mul_s	$f21, $f21, $22
	mul_s	$f27, $f23, $f2
	.loc	4 73 50
	mul_s	$f23, $f25, $21
	FPMAX	$f25, $f22, $f3
	mul_s	$fp, $fp, $f2
	FPMIN	$f22, $f24, $2
	.loc	4 75 36
	FPMAX	$f28, $f21, $f25
	.loc	4 76 36
	FPMIN	$f21, $f27, $f22
	.loc	4 75 36
	FPMAX	$f27, $f23, $f28
	.loc	4 76 36
	FPMIN	$fp, $fp, $f21
	.loc	3 22 49
	c_ole_s	$f27, $fp
	bc1f	.trax_main.29
	.loc	3 22 72
	c_ole_s	$zero, $fp
.trax_main.10:
	bc1f	.trax_main.29
	nop
.trax_main.12:
	mul_s	$17, $f18, $23
	mul_s	$18, $f17, $23
	mul_s	$19, $f19, $22
	.loc	3 32 18
	c_olt_s	$f27, $zero
	bc1t	.trax_main.21
	mul_s	$22, $f16, $22
.trax_main.13:
	.loc	3 28 33
	FPMIN	$18, $17, $18
	.loc	3 28 53
	FPMIN	$17, $19, $22
	.loc	3 33 27
	c_ole_s	$17, $18
	bc1f	.trax_main.18
	.loc	3 27 44
	mul_s	$19, $3, $21
.trax_main.15:
	.loc	3 27 76
	mul_s	$22, $4, $21
	.loc	3 28 73
	FPMIN	$19, $19, $22
	.loc	3 33 39
	c_ole_s	$19, $18
	bc1f	.trax_main.18
	c_olt_s	$f27, $zero
.trax_main.17:
	move	$17, $f0
	movt	$17, $7, $fcc0
	c_olt_s	$zero, $20
	move	$18, $f0
	movt	$18, $7, $fcc0
	.loc	3 35 32
	mul_s	$19, $17, $18
	move	$17, $6
	.loc	3 35 41
	j	.trax_main.29
	move	$18, $6
.trax_main.18:
	mul_s	$18, $3, $21
	mul_s	$19, $4, $21
	c_olt_s	$f27, $zero
	FPMIN	$19, $18, $19
	move	$18, $f0
	movt	$18, $7, $fcc0
	.loc	3 36 34
	c_ole_s	$19, $17
	bc1f	.trax_main.20
	c_olt_s	$zero, $f20
.trax_main.19:
	move	$17, $f0
	movt	$17, $7, $fcc0
	.loc	3 38 38
	mul_s	$18, $18, $17
	move	$17, $6
	.loc	3 38 41
	j	.trax_main.29
	move	$19, $6
.trax_main.20:
	c_olt_s	$zero, $f26
	move	$17, $f0
	movt	$17, $7, $fcc0
	.loc	3 41 44
	mul_s	$17, $18, $17
	move	$18, $6
	j	.trax_main.29
	move	$19, $6
.trax_main.21:
	.loc	3 29 33
	FPMAX	$17, $17, $18
	.loc	3 29 53
	FPMAX	$f28, $19, $22
	.loc	3 44 27
	c_ole_s	$17, $f28
	bc1f	.trax_main.26
	mul_s	$18, $3, $21
.trax_main.23:
	mul_s	$19, $4, $21
	.loc	3 29 73
	FPMAX	$18, $18, $19
	.loc	3 44 39
	c_ole_s	$17, $18
	bc1f	.trax_main.26
	c_olt_s	$f27, $zero
.trax_main.25:
	move	$17, $f0
	movt	$17, $7, $fcc0
	c_olt_s	$zero, $20
	move	$18, $7
	movt	$18, $f0, $fcc0
	.loc	3 46 32
	mul_s	$19, $17, $18
	move	$17, $6
	.loc	3 46 41
	j	.trax_main.29
	move	$18, $6
.trax_main.26:
	mul_s	$17, $3, $21
	mul_s	$18, $4, $21
	c_olt_s	$f27, $zero
	FPMAX	$18, $17, $18
	move	$17, $f0
	movt	$17, $7, $fcc0
	.loc	3 47 34
	c_ole_s	$f28, $18
	bc1f	.trax_main.28
	c_olt_s	$zero, $f20
.trax_main.27:
	move	$18, $7
	movt	$18, $f0, $fcc0
	.loc	3 49 38
	mul_s	$18, $17, $18
	move	$17, $6
	.loc	3 49 41
	j	.trax_main.29
	move	$19, $6
.trax_main.28:
	c_olt_s	$zero, $f26
	move	$18, $7
	movt	$18, $f0, $fcc0
	.loc	3 52 44
	mul_s	$17, $17, $18
	move	$18, $6
	move	$19, $6
.trax_main.29:
	mul	$f4, $f4, $5
	.loc	2 58 22
	addu	$f4, $24, $f4
	.loc	2 59 20
	STORE	$f4, $19, 0
	.loc	2 60 20
	STORE	$f4, $18, 1
	.loc	2 61 20
	STORE	$f4, $17, 2
	.loc	3 16 69
	ATOMIC_INC	$f4, $zero
	.loc	3 16 47
	slt	$f21, $f4, $27
	bnez	$f21, .trax_main.3
	nop
.trax_main.32:
	jr	$ra
	nop
.TRaX_INIT:
