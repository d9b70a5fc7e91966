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
	.file	1 "kernels/textbook/raycast.c"
main:
trax_main:
.trax_main.0:
	.loc	1 250 26
	ATOMIC_INC	$11, $zero
	LOAD	$f12, $zero, 10
	LOAD	$15, $zero, 11
	LOAD	$25, $zero, 12
	.loc	1 91 21
	LOAD	$12, $zero, 1
	.loc	1 92 21
	LOAD	$27, $zero, 4
	.loc	1 97 30
	LOAD	$8, $zero, 29
	.loc	1 96 26
	LOAD	$14, $zero, 28
	.loc	1 93 25
	LOAD	$13, $zero, 2
	.loc	1 94 25
	LOAD	$9, $zero, 5
	.loc	1 42 18
	LOAD	$10, $f12, 0
	.loc	1 43 18
	LOAD	$f17, $f12, 1
	.loc	1 44 18
	LOAD	$f13, $f12, 2
	.loc	1 42 18
	LOAD	$f5, $15, 0
	.loc	1 43 18
	LOAD	$f7, $15, 1
	.loc	1 44 18
	LOAD	$f9, $15, 2
	.loc	1 42 18
	LOAD	$15, $25, 0
	.loc	1 43 18
	LOAD	$24, $25, 1
	.loc	1 44 18
	LOAD	$f18, $25, 2
	.loc	1 98 26
	LOAD	$25, $zero, 9
	.loc	1 95 28
	LOAD	$26, $zero, 7
	.loc	1 156 15
	LOADIMM	$f8, 1
	.loc	1 250 49
	mul	$27, $12, $27
	LOADIMM	$1, 1065353216
	.loc	1 81 13
	LOADIMM	$2, 0
	LOADIMM	$3, 3
	LOADIMM	$4, 25
	LOADIMM	$5, 1045220557
	LOADIMM	$6, 1061997773
	.loc	1 11 15
	LOADIMM	$f2, 953267991
	.loc	1 10 21
	LOADIMM	$7, 841731191
	LOADIMM	$f0, 2147483647
	.loc	1 221 46
	LOADIMM	$f15, 1008981770
	LOADIMM	$f1, -1082130432
	.loc	1 158 21
	LOADIMM	$f3, 1900671690
	.loc	1 111 36
	LOADIMM	$f4, 1073741824
	.loc	1 111 28
	LOADIMM	$f6, 1056964608
	.loc	1 250 49
	slt	$f10, $11, $27
	beqz	$f10, .trax_main.66
	.loc	1 156 15
	negu	$f8, $f8
.trax_main.3:
	.loc	1 251 23
	div	$zero, $11, $12
.trax_main.3.d:
	.loc	1 43 18
	LOAD	$19, $f12, 16
	.loc	1 42 18
	LOAD	$f16, $f12, 15
	.loc	1 43 18
	LOAD	$f19, $f12, 13
	LOAD	$f14, $f12, 19
	.loc	1 42 18
	LOAD	$16, $f12, 12
	LOAD	$17, $f12, 18
	.loc	1 44 18
	LOAD	$18, $f12, 17
	LOAD	$f10, $f12, 14
	LOAD	$f11, $f12, 20
	.loc	1 251 23
	mfhi	$f23
	.loc	1 110 24
	cvt_s_w	$f23, $f23
	.loc	1 252 23
	mflo	$21
	.loc	1 110 28
	add_s	$f24, $f23, $f6
	.loc	1 111 24
	cvt_s_w	$21, $21
	.loc	1 110 36
	mul_s	$f24, $f24, $f4
	.loc	1 111 28
	add_s	$21, $21, $f6
	.loc	1 110 43
	mul_s	$f25, $f24, $13
	.loc	1 111 36
	mul_s	$21, $21, $f4
	.loc	1 110 57
	sub_s	$20, $f25, $1
	.loc	1 111 43
	mul_s	$22, $21, $9
	.loc	1 114 33
	mul_s	$f27, $20, $19
	.loc	1 111 57
	sub_s	$19, $22, $1
	.loc	1 113 33
	mul_s	$21, $20, $f16
	.loc	1 114 33
	add_s	$f16, $f19, $f27
	.loc	1 114 51
	mul_s	$f14, $19, $f14
	.loc	1 113 33
	add_s	$f19, $16, $21
	.loc	1 113 51
	mul_s	$21, $19, $17
	.loc	1 115 33
	mul_s	$16, $20, $18
	.loc	1 114 51
	add_s	$f16, $f16, $f14
	.loc	1 113 51
	add_s	$f14, $f19, $21
	.loc	1 115 33
	add_s	$f19, $f10, $16
	.loc	1 115 51
	mul_s	$f11, $19, $f11
	.loc	1 63 19
	mul_s	$f10, $f14, $f14
	.loc	1 63 33
	mul_s	$f21, $f16, $f16
	.loc	1 115 51
	add_s	$f19, $f19, $f11
	.loc	1 63 33
	add_s	$f10, $f10, $f21
	.loc	1 63 47
	mul_s	$f11, $f19, $f19
	add_s	$f10, $f10, $f11
	FPINVSQRT	$16, $f10
	.loc	1 69 13
	mul_s	$f11, $f16, $16
	.loc	1 70 13
	mul_s	$f10, $f19, $16
	.loc	1 158 21
	blez	$8, .trax_main.5
	.loc	1 68 13
	mul_s	$f14, $f14, $16
.trax_main.4:
	move	$f16, $f8
	move	$f19, $f3
	move	$16, $2
	.loc	1 158 21
	j	.trax_main.6
	move	$17, $14
.trax_main.5:
	move	$f16, $f8
	j	.trax_main.24
	move	$f19, $f3
.trax_main.6:
	.loc	1 42 18
	LOAD	$23, $17, 0
	.loc	1 44 18
	LOAD	$18, $17, 8
	LOAD	$21, $17, 2
	.loc	1 43 18
	LOAD	$19, $17, 7
	LOAD	$f20, $17, 1
	.loc	1 42 18
	LOAD	$20, $17, 6
	LOAD	$fp, $17, 3
	.loc	1 51 21
	sub_s	$f27, $18, $21
	.loc	1 50 21
	sub_s	$18, $19, $f20
	.loc	1 43 18
	LOAD	$f21, $17, 4
	.loc	1 49 21
	sub_s	$19, $20, $23
	.loc	1 56 21
	mul_s	$f22, $f11, $f27
	.loc	1 56 35
	mul_s	$f25, $f10, $18
	.loc	1 57 21
	mul_s	$f23, $f10, $19
	.loc	1 57 35
	mul_s	$f26, $f14, $f27
	.loc	1 44 18
	LOAD	$f24, $17, 5
	.loc	1 49 21
	sub_s	$22, $fp, $23
	.loc	1 56 35
	sub_s	$f22, $f22, $f25
	.loc	1 50 21
	sub_s	$fp, $f21, $f20
	.loc	1 57 35
	sub_s	$f23, $f23, $f26
	.loc	1 58 21
	mul_s	$f25, $f14, $18
	.loc	1 58 35
	mul_s	$f28, $f11, $19
	.loc	1 63 19
	mul_s	$f26, $22, $f22
	.loc	1 63 33
	mul_s	$f29, $fp, $f23
	.loc	1 51 21
	sub_s	$f21, $f24, $21
	.loc	1 58 35
	sub_s	$f24, $f25, $f28
	.loc	1 63 33
	add_s	$f25, $f26, $f29
	.loc	1 63 47
	mul_s	$f26, $f21, $f24
	add_s	$20, $f25, $f26
	and_m	$f26, $20, $f0
	.loc	1 10 21
	c_olt_s	$f26, $7
	bc1t	.trax_main.21
	.loc	1 49 21
	sub_s	$23, $10, $23
.trax_main.8:
	FPINV	$20, $20
	.loc	1 50 21
	sub_s	$f20, $f17, $f20
	.loc	1 63 19
	mul_s	$f26, $23, $f22
	.loc	1 63 33
	mul_s	$f28, $f20, $f23
	.loc	1 51 21
	sub_s	$f22, $f13, $21
	.loc	1 63 33
	add_s	$f25, $f26, $f28
	.loc	1 63 47
	mul_s	$f28, $f22, $f24
	add_s	$f25, $f25, $f28
	.loc	1 136 33
	mul_s	$21, $f25, $20
	.loc	1 137 13
	c_olt_s	$21, $zero
	bc1t	.trax_main.21
	.loc	1 137 25
	c_olt_s	$1, $21
.trax_main.10:
	bc1t	.trax_main.21
	nop
.trax_main.12:
	.loc	1 56 21
	mul_s	$f29, $f20, $f21
	.loc	1 56 35
	mul_s	$f31, $f22, $fp
	.loc	1 57 21
	mul_s	$f28, $f22, $22
	.loc	1 57 35
	mul_s	$f30, $23, $f21
	.loc	1 56 35
	sub_s	$f21, $f29, $f31
	.loc	1 57 35
	sub_s	$f22, $f28, $f30
	.loc	1 58 21
	mul_s	$f23, $23, $fp
	.loc	1 58 35
	mul_s	$f25, $f20, $22
	.loc	1 63 19
	mul_s	$f31, $f14, $f21
	.loc	1 63 33
	mul_s	$23, $f11, $f22
	.loc	1 58 35
	sub_s	$22, $f23, $f25
	.loc	1 63 33
	add_s	$f26, $f31, $23
	.loc	1 63 47
	mul_s	$f28, $f10, $22
	add_s	$f28, $f26, $f28
	.loc	1 140 35
	mul_s	$f28, $f28, $20
	.loc	1 141 13
	c_olt_s	$f28, $zero
	bc1t	.trax_main.21
	.loc	1 141 25
	add_s	$f28, $21, $f28
.trax_main.14:
	.loc	1 141 29
	c_olt_s	$1, $f28
	bc1t	.trax_main.21
	nop
.trax_main.16:
	.loc	1 63 19
	mul_s	$f25, $19, $f21
	.loc	1 63 33
	mul_s	$f28, $18, $f22
	.loc	1 63 47
	mul_s	$f24, $f27, $22
	.loc	1 63 33
	add_s	$f25, $f25, $f28
	.loc	1 63 47
	add_s	$f23, $f25, $f24
	.loc	1 143 31
	mul_s	$f23, $f23, $20
	c_ole_s	$f23, $f2
	bc1t	.trax_main.21
	.loc	1 144 28
	c_ole_s	$f19, $f23
.trax_main.18:
	bc1t	.trax_main.21
	c_olt_s	$f23, $f19
.trax_main.20:
	FPMIN	$f19, $f23, $f19
	movt	$f16, $17, $fcc0
.trax_main.21:
	addiu	$16, $16, 1
	.loc	1 158 21
	bne	$16, $8, .trax_main.6
	addiu	$17, $17, 11
.trax_main.24:
	.loc	1 202 18
	bgez	$f16, .trax_main.26
	nop
.trax_main.25:
	move	$f10, $f9
	move	$f11, $f7
	j	.trax_main.54
	move	$f14, $f5
.trax_main.26:
	.loc	1 43 18
	LOAD	$f31, $f16, 4
	LOAD	$f28, $f16, 1
	.loc	1 44 18
	LOAD	$16, $f16, 8
	LOAD	$17, $f16, 2
	LOAD	$18, $f16, 5
	.loc	1 43 18
	LOAD	$19, $f16, 7
	.loc	1 42 18
	LOAD	$f30, $f16, 6
	LOAD	$20, $f16, 0
	LOAD	$21, $f16, 3
	.loc	1 50 21
	sub_s	$f20, $f31, $f28
	.loc	1 51 21
	sub_s	$f29, $16, $17
	sub_s	$16, $18, $17
	.loc	1 50 21
	sub_s	$f26, $19, $f28
	.loc	1 49 21
	sub_s	$f27, $f30, $20
	sub_s	$f28, $21, $20
	.loc	1 56 21
	mul_s	$17, $f20, $f29
	.loc	1 56 35
	mul_s	$18, $16, $f26
	.loc	1 57 21
	mul_s	$16, $16, $f27
	.loc	1 57 35
	mul_s	$19, $f28, $f29
	.loc	1 56 35
	sub_s	$f24, $17, $18
	.loc	1 57 35
	sub_s	$f25, $16, $19
	.loc	1 58 21
	mul_s	$f30, $f28, $f26
	.loc	1 58 35
	mul_s	$17, $f20, $f27
	.loc	1 63 19
	mul_s	$16, $f24, $f24
	.loc	1 63 33
	mul_s	$18, $f25, $f25
	.loc	1 58 35
	sub_s	$f26, $f30, $17
	.loc	1 63 33
	add_s	$16, $16, $18
	.loc	1 63 47
	mul_s	$17, $f26, $f26
	add_s	$16, $16, $17
	FPINVSQRT	$f30, $16
	.loc	1 68 13
	mul_s	$18, $f24, $f30
	.loc	1 69 13
	mul_s	$17, $f25, $f30
	.loc	1 63 19
	mul_s	$16, $18, $f14
	.loc	1 63 33
	mul_s	$20, $17, $f11
	.loc	1 70 13
	mul_s	$19, $f26, $f30
	.loc	1 63 33
	add_s	$16, $16, $20
	.loc	1 63 47
	mul_s	$20, $19, $f10
	add_s	$16, $16, $20
	.loc	1 207 32
	c_olt_s	$zero, $16
	bc1f	.trax_main.29
	nop
.trax_main.28:
	mul_s	$18, $18, $f1
	mul_s	$17, $17, $f1
	mul_s	$19, $19, $f1
.trax_main.29:
	.loc	1 209 29
	mul_s	$f14, $f19, $f14
	.loc	1 210 29
	mul_s	$f11, $f19, $f11
	.loc	1 209 29
	add_s	$20, $10, $f14
	.loc	1 210 29
	add_s	$21, $f17, $f11
	.loc	1 211 29
	mul_s	$f14, $f19, $f10
	.loc	1 49 21
	sub_s	$f10, $15, $20
	.loc	1 50 21
	sub_s	$f11, $24, $21
	.loc	1 211 29
	add_s	$22, $f13, $f14
	.loc	1 63 19
	mul_s	$f19, $f10, $f10
	.loc	1 63 33
	mul_s	$16, $f11, $f11
	.loc	1 51 21
	sub_s	$f14, $f18, $22
	.loc	1 63 33
	add_s	$f19, $f19, $16
	.loc	1 63 47
	mul_s	$f31, $f14, $f14
	add_s	$f19, $f19, $f31
	FPINVSQRT	$f26, $f19
	.loc	1 68 13
	mul_s	$f10, $f10, $f26
	.loc	1 69 13
	mul_s	$f11, $f11, $f26
	.loc	1 63 19
	mul_s	$f31, $18, $f10
	.loc	1 63 33
	mul_s	$16, $17, $f11
	.loc	1 70 13
	mul_s	$f14, $f14, $f26
	.loc	1 63 33
	add_s	$f30, $f31, $16
	.loc	1 63 47
	mul_s	$16, $19, $f14
	add_s	$16, $f30, $16
	.loc	1 218 15
	c_olt_s	$zero, $16
	bc1t	.trax_main.31
	.loc	1 213 30
	FPSQRT	$f19, $f19
.trax_main.30:
	.loc	1 218 15
	j	.trax_main.53
	move	$f19, $5
.trax_main.31:
	.loc	1 219 46
	mul_s	$18, $f15, $18
	.loc	1 220 46
	mul_s	$23, $f15, $17
	.loc	1 221 46
	mul_s	$f31, $f15, $19
	.loc	1 219 46
	add_s	$17, $20, $18
	.loc	1 220 46
	add_s	$18, $21, $23
	.loc	1 175 21
	blez	$8, .trax_main.52
	.loc	1 221 46
	add_s	$19, $22, $f31
.trax_main.32:
	move	$20, $2
	move	$21, $14
.trax_main.34:
	.loc	1 42 18
	LOAD	$f23, $21, 0
	.loc	1 44 18
	LOAD	$22, $21, 8
	LOAD	$f21, $21, 2
	.loc	1 43 18
	LOAD	$23, $21, 7
	LOAD	$f25, $21, 1
	.loc	1 42 18
	LOAD	$fp, $21, 6
	LOAD	$f20, $21, 3
	.loc	1 51 21
	sub_s	$22, $22, $f21
	.loc	1 50 21
	sub_s	$23, $23, $f25
	.loc	1 43 18
	LOAD	$f24, $21, 4
	.loc	1 49 21
	sub_s	$fp, $fp, $f23
	.loc	1 56 21
	mul_s	$f27, $f11, $22
	.loc	1 56 35
	mul_s	$f29, $f14, $23
	.loc	1 57 21
	mul_s	$f28, $f14, $fp
	.loc	1 57 35
	mul_s	$f30, $f10, $22
	.loc	1 44 18
	LOAD	$f26, $21, 5
	.loc	1 49 21
	sub_s	$f22, $f20, $f23
	.loc	1 56 35
	sub_s	$f31, $f27, $f29
	.loc	1 50 21
	sub_s	$f24, $f24, $f25
	.loc	1 57 35
	sub_s	$f30, $f28, $f30
	.loc	1 58 21
	mul_s	$f20, $f10, $23
	.loc	1 58 35
	mul_s	$f27, $f11, $fp
	.loc	1 63 19
	mul_s	$f28, $f22, $f31
	.loc	1 63 33
	mul_s	$f29, $f24, $f30
	.loc	1 51 21
	sub_s	$f26, $f26, $f21
	.loc	1 58 35
	sub_s	$f27, $f20, $f27
	.loc	1 63 33
	add_s	$f20, $f28, $f29
	.loc	1 63 47
	mul_s	$f28, $f26, $f27
	add_s	$f20, $f20, $f28
	and_m	$f28, $f20, $f0
	.loc	1 10 21
	c_olt_s	$f28, $7
	bc1t	.trax_main.49
	.loc	1 49 21
	sub_s	$f23, $17, $f23
.trax_main.36:
	FPINV	$f20, $f20
	.loc	1 50 21
	sub_s	$f25, $18, $f25
	.loc	1 63 19
	mul_s	$f29, $f23, $f31
	.loc	1 63 33
	mul_s	$f30, $f25, $f30
	.loc	1 51 21
	sub_s	$f28, $19, $f21
	.loc	1 63 33
	add_s	$f21, $f29, $f30
	.loc	1 63 47
	mul_s	$f27, $f28, $f27
	add_s	$f21, $f21, $f27
	.loc	1 136 33
	mul_s	$f21, $f21, $f20
	.loc	1 137 13
	c_olt_s	$f21, $zero
	bc1t	.trax_main.49
	.loc	1 137 25
	c_olt_s	$1, $f21
.trax_main.38:
	bc1t	.trax_main.49
	nop
.trax_main.40:
	.loc	1 56 21
	mul_s	$f27, $f25, $f26
	.loc	1 56 35
	mul_s	$f29, $f28, $f24
	.loc	1 57 21
	mul_s	$f30, $f28, $f22
	.loc	1 57 35
	mul_s	$f26, $f23, $f26
	.loc	1 56 35
	sub_s	$f28, $f27, $f29
	.loc	1 57 35
	sub_s	$f27, $f30, $f26
	.loc	1 58 21
	mul_s	$f23, $f23, $f24
	.loc	1 58 35
	mul_s	$f24, $f25, $f22
	.loc	1 63 19
	mul_s	$f22, $f10, $f28
	.loc	1 63 33
	mul_s	$f25, $f11, $f27
	.loc	1 58 35
	sub_s	$f29, $f23, $f24
	.loc	1 63 33
	add_s	$f22, $f22, $f25
	.loc	1 63 47
	mul_s	$f23, $f14, $f29
	add_s	$f22, $f22, $f23
	.loc	1 140 35
	mul_s	$f22, $f22, $f20
	.loc	1 141 13
	c_olt_s	$f22, $zero
	bc1t	.trax_main.49
	.loc	1 141 25
	add_s	$f21, $f21, $f22
.trax_main.42:
	.loc	1 141 29
	c_olt_s	$1, $f21
	bc1t	.trax_main.49
	nop
.trax_main.44:
	.loc	1 63 19
	mul_s	$fp, $fp, $f28
	.loc	1 63 33
	mul_s	$23, $23, $f27
	.loc	1 63 47
	mul_s	$22, $22, $f29
	.loc	1 63 33
	add_s	$23, $fp, $23
	.loc	1 63 47
	add_s	$22, $23, $22
	.loc	1 143 31
	mul_s	$22, $22, $f20
	.loc	1 11 15
	c_ole_s	$22, $f2
	bc1t	.trax_main.49
	.loc	1 144 28
	c_ole_s	$f19, $22
.trax_main.46:
	bc1t	.trax_main.49.d
	addiu	$20, $20, 1
.trax_main.48:
	j	.trax_main.53
	move	$f19, $5
.trax_main.49:
	addiu	$20, $20, 1
.trax_main.49.d:
	.loc	1 175 21
	bne	$20, $8, .trax_main.34
	addiu	$21, $21, 11
.trax_main.52:
	mul_s	$f10, $6, $16
	add_s	$f19, $5, $f10
.trax_main.53:
	.loc	1 226 17
	LOAD	$f10, $f16, 10
	mul	$f10, $f10, $4
	.loc	1 227 39
	addu	$f14, $25, $f10
	.loc	1 42 18
	LOAD	$f10, $f14, 4
	.loc	1 43 18
	LOAD	$f11, $f14, 5
	.loc	1 44 18
	LOAD	$f16, $f14, 6
	.loc	1 228 23
	mul_s	$f14, $f10, $f19
	.loc	1 229 23
	mul_s	$f11, $f11, $f19
	.loc	1 230 23
	mul_s	$f10, $f16, $f19
.trax_main.54:
	.loc	1 81 13
	c_olt_s	$f14, $zero
	bc1f	.trax_main.56
	nop
.trax_main.55:
	j	.trax_main.57
	move	$f14, $2
.trax_main.56:
	FPMIN	$f14, $1, $f14
.trax_main.57:
	mul	$f16, $11, $3
	.loc	1 235 37
	addu	$11, $26, $f16
	.loc	1 81 13
	c_olt_s	$f11, $zero
	bc1f	.trax_main.59
	.loc	1 236 33
	STORE	$11, $f14, 0
.trax_main.58:
	.loc	1 81 13
	j	.trax_main.60
	move	$f11, $2
.trax_main.59:
	FPMIN	$f11, $1, $f11
.trax_main.60:
	c_olt_s	$f10, $zero
	bc1f	.trax_main.62
	.loc	1 237 33
	STORE	$11, $f11, 1
.trax_main.61:
	.loc	1 81 13
	j	.trax_main.63
	move	$f10, $2
.trax_main.62:
	FPMIN	$f10, $1, $f10
.trax_main.63:
	.loc	1 238 33
	STORE	$11, $f10, 2
	.loc	1 250 77
	ATOMIC_INC	$11, $zero
	.loc	1 250 49
	slt	$f10, $11, $27
	bnez	$f10, .trax_main.3.d
	.loc	1 251 23
	div	$zero, $11, $12
.trax_main.66:
	.loc	1 250 49
	jr	$ra
	nop
.TRaX_INIT:
