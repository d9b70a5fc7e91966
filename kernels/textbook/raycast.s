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
	addiu	$sp, $sp, -32
	LOAD	$24, $zero, 10
	LOAD	$1, $zero, 12
	LOAD	$27, $zero, 11
	.loc	1 156 15
	LOADIMM	$18, 1
	.loc	1 42 18
	LOAD	$f14, $24, 0
	.loc	1 43 18
	LOAD	$f11, $24, 1
	.loc	1 44 18
	LOAD	$f6, $24, 2
	.loc	1 42 18
	LOAD	$9, $24, 12
	sw	$9, 28($sp)
	.loc	1 43 18
	LOAD	$9, $24, 13
	.loc	1 44 18
	LOAD	$10, $24, 14
	.loc	1 42 18
	LOAD	$11, $24, 15
	.loc	1 43 18
	LOAD	$12, $24, 16
	.loc	1 44 18
	LOAD	$13, $24, 17
	.loc	1 42 18
	LOAD	$14, $24, 18
	.loc	1 43 18
	LOAD	$15, $24, 19
	.loc	1 44 18
	LOAD	$24, $24, 20
	.loc	1 42 18
	LOAD	$25, $1, 0
	.loc	1 43 18
	LOAD	$26, $1, 1
	.loc	1 44 18
	LOAD	$f17, $1, 2
	.loc	1 42 18
	LOAD	$f13, $27, 0
	sw	$f13, 8($sp)
	.loc	1 43 18
	LOAD	$f15, $27, 1
	sw	$f15, 12($sp)
	.loc	1 44 18
	LOAD	$f19, $27, 2
	sw	$f19, 16($sp)
	.loc	1 250 26
	ATOMIC_INC	$f5, $zero
	LOAD	$f3, $zero, 1
	LOAD	$f8, $zero, 4
	LOAD	$3, $zero, 29
	LOAD	$f12, $zero, 28
	sw	$f12, 4($sp)
	LOAD	$f4, $zero, 2
	LOAD	$1, $zero, 5
	LOAD	$27, $zero, 9
	LOAD	$2, $zero, 7
	.loc	1 250 49
	mul	$4, $f3, $f8
	LOADIMM	$5, 1065353216
	.loc	1 81 13
	LOADIMM	$f7, 0
	sw	$f7, 0($sp)
	LOADIMM	$7, 3
	LOADIMM	$f0, 25
	LOADIMM	$f1, 1045220557
	LOADIMM	$f8, 1061997773
	.loc	1 11 15
	LOADIMM	$f16, 953267991
	.loc	1 10 21
	LOADIMM	$f2, 841731191
	LOADIMM	$f9, 2147483647
	.loc	1 221 46
	LOADIMM	$f10, 1008981770
	LOADIMM	$f18, -1082130432
	.loc	1 158 21
	LOADIMM	$8, 1900671690
	sw	$8, 20($sp)
	.loc	1 111 36
	LOADIMM	$16, 1073741824
	.loc	1 111 28
	LOADIMM	$17, 1056964608
	.loc	1 250 49
	slt	$8, $f5, $4
	.loc	1 156 15
	negu	$6, $18
	.loc	1 250 49
	beqz	$8, .trax_main.66
	sw	$6, 24($sp)
.trax_main.3:
	.loc	1 251 23
	div	$zero, $f5, $f3
	mfhi	$8
	.loc	1 110 24
	cvt_s_w	$8, $8
	.loc	1 252 23
	mflo	$6
	.loc	1 110 28
	add_s	$8, $8, $17
	.loc	1 111 24
	cvt_s_w	$6, $6
	.loc	1 110 36
	mul_s	$8, $8, $16
	.loc	1 111 28
	add_s	$6, $6, $17
	.loc	1 110 43
	mul_s	$8, $8, $f4
	.loc	1 111 36
	mul_s	$6, $6, $16
	.loc	1 110 57
	sub_s	$f12, $8, $5
	.loc	1 111 43
	mul_s	$8, $6, $1
	.loc	1 114 33
	mul_s	$6, $f12, $12
	.loc	1 111 57
	sub_s	$f15, $8, $5
	.loc	1 113 33
	mul_s	$f13, $f12, $11
	.loc	1 114 33
	add_s	$6, $9, $6
	.loc	1 114 51
	mul_s	$f7, $f15, $15
	lw	$8, 28($sp)
	.loc	1 113 33
	add_s	$f19, $8, $f13
	.loc	1 113 51
	mul_s	$20, $f15, $14
	.loc	1 115 33
	mul_s	$18, $f12, $13
	.loc	1 114 51
	add_s	$f13, $6, $f7
	.loc	1 113 51
	add_s	$f12, $f19, $20
	.loc	1 115 33
	add_s	$f19, $10, $18
	.loc	1 115 51
	mul_s	$f7, $f15, $24
	.loc	1 63 19
	mul_s	$6, $f12, $f12
	.loc	1 63 33
	mul_s	$8, $f13, $f13
	.loc	1 115 51
	add_s	$f19, $f19, $f7
	.loc	1 63 33
	add_s	$8, $6, $8
	.loc	1 63 47
	mul_s	$6, $f19, $f19
	add_s	$8, $8, $6
	FPINVSQRT	$6, $8
	.loc	1 69 13
	mul_s	$23, $f13, $6
	.loc	1 70 13
	mul_s	$20, $f19, $6
	.loc	1 158 21
	blez	$3, .trax_main.5
	.loc	1 68 13
	mul_s	$f24, $f12, $6
.trax_main.4:
	lw	$19, 24($sp)
	lw	$21, 20($sp)
	lw	$22, 0($sp)
	.loc	1 158 21
	j	.trax_main.6
	lw	$fp, 4($sp)
.trax_main.5:
	lw	$19, 24($sp)
	j	.trax_main.24
	lw	$21, 20($sp)
.trax_main.6:
	.loc	1 42 18
	LOAD	$f26, $fp, 0
	.loc	1 43 18
	LOAD	$f27, $fp, 1
	.loc	1 44 18
	LOAD	$f23, $fp, 2
	.loc	1 42 18
	LOAD	$f19, $fp, 6
	.loc	1 43 18
	LOAD	$f13, $fp, 7
	.loc	1 44 18
	LOAD	$f7, $fp, 8
	.loc	1 42 18
	LOAD	$f12, $fp, 3
	.loc	1 43 18
	LOAD	$6, $fp, 4
	.loc	1 50 21
	sub_s	$f20, $f13, $f27
	.loc	1 51 21
	sub_s	$f29, $f7, $f23
	.loc	1 49 21
	sub_s	$f21, $f19, $f26
	.loc	1 44 18
	LOAD	$f7, $fp, 5
	.loc	1 56 21
	mul_s	$f13, $23, $f29
	.loc	1 56 35
	mul_s	$f19, $20, $f20
	.loc	1 57 21
	mul_s	$f15, $20, $f21
	.loc	1 57 35
	mul_s	$f22, $f24, $f29
	.loc	1 49 21
	sub_s	$f25, $f12, $f26
	.loc	1 56 35
	sub_s	$f12, $f13, $f19
	.loc	1 50 21
	sub_s	$6, $6, $f27
	.loc	1 57 35
	sub_s	$f13, $f15, $f22
	.loc	1 58 21
	mul_s	$f15, $f24, $f20
	.loc	1 58 35
	mul_s	$f22, $23, $f21
	.loc	1 63 19
	mul_s	$f19, $f25, $f12
	.loc	1 63 33
	mul_s	$f28, $6, $f13
	.loc	1 51 21
	sub_s	$f7, $f7, $f23
	.loc	1 58 35
	sub_s	$f15, $f15, $f22
	.loc	1 63 33
	add_s	$8, $f19, $f28
	.loc	1 63 47
	mul_s	$f19, $f7, $f15
	add_s	$f19, $8, $f19
	and_m	$8, $f19, $f9
	.loc	1 10 21
	c_olt_s	$8, $f2
	bc1t	.trax_main.21
	.loc	1 49 21
	sub_s	$f26, $f14, $f26
.trax_main.8:
	FPINV	$f22, $f19
	.loc	1 50 21
	sub_s	$f27, $f11, $f27
	.loc	1 63 19
	mul_s	$f12, $f26, $f12
	.loc	1 63 33
	mul_s	$8, $f27, $f13
	.loc	1 51 21
	sub_s	$f13, $f6, $f23
	.loc	1 63 33
	add_s	$8, $f12, $8
	.loc	1 63 47
	mul_s	$f12, $f13, $f15
	add_s	$8, $8, $f12
	.loc	1 136 33
	mul_s	$f12, $8, $f22
	.loc	1 137 13
	c_olt_s	$f12, $zero
	bc1t	.trax_main.21
	.loc	1 137 25
	c_olt_s	$5, $f12
.trax_main.10:
	bc1t	.trax_main.21
	nop
.trax_main.12:
	.loc	1 56 21
	mul_s	$f15, $f27, $f7
	.loc	1 56 35
	mul_s	$f19, $f13, $6
	.loc	1 57 21
	mul_s	$f13, $f13, $f25
	.loc	1 57 35
	mul_s	$8, $f26, $f7
	.loc	1 56 35
	sub_s	$f7, $f15, $f19
	.loc	1 57 35
	sub_s	$f13, $f13, $8
	.loc	1 58 21
	mul_s	$6, $f26, $6
	.loc	1 58 35
	mul_s	$f19, $f27, $f25
	.loc	1 63 19
	mul_s	$f15, $f24, $f7
	.loc	1 63 33
	mul_s	$8, $23, $f13
	.loc	1 58 35
	sub_s	$6, $6, $f19
	.loc	1 63 33
	add_s	$8, $f15, $8
	.loc	1 63 47
	mul_s	$f15, $20, $6
	add_s	$8, $8, $f15
	.loc	1 140 35
	mul_s	$8, $8, $f22
	.loc	1 141 13
	c_olt_s	$8, $zero
	bc1t	.trax_main.21
	.loc	1 141 25
	add_s	$8, $f12, $8
.trax_main.14:
	.loc	1 141 29
	c_olt_s	$5, $8
	bc1t	.trax_main.21
	nop
.trax_main.16:
	.loc	1 63 19
	mul_s	$f7, $f21, $f7
	.loc	1 63 33
	mul_s	$8, $f20, $f13
	.loc	1 63 47
	mul_s	$6, $f29, $6
	.loc	1 63 33
	add_s	$8, $f7, $8
	.loc	1 63 47
	add_s	$8, $8, $6
	.loc	1 143 31
	mul_s	$6, $8, $f22
	c_ole_s	$6, $f16
	bc1t	.trax_main.21
	.loc	1 144 28
	c_ole_s	$21, $6
.trax_main.18:
	bc1t	.trax_main.21
	c_olt_s	$6, $21
.trax_main.20:
	FPMIN	$21, $6, $21
	movt	$19, $fp, $fcc0
.trax_main.21:
	addiu	$22, $22, 1
	.loc	1 158 21
	bne	$22, $3, .trax_main.6
	addiu	$fp, $fp, 11
.trax_main.24:
	.loc	1 202 18
	bgez	$19, .trax_main.26
	lw	$6, 16($sp)
.trax_main.25:
	lw	$f7, 12($sp)
	j	.trax_main.54
	lw	$f12, 8($sp)
.trax_main.26:
	.loc	1 42 18
	LOAD	$6, $19, 0
	.loc	1 43 18
	LOAD	$f15, $19, 1
	.loc	1 44 18
	LOAD	$f13, $19, 2
	.loc	1 42 18
	LOAD	$f12, $19, 3
	.loc	1 43 18
	LOAD	$f7, $19, 4
	.loc	1 44 18
	LOAD	$18, $19, 5
	.loc	1 42 18
	LOAD	$f19, $19, 6
	.loc	1 43 18
	LOAD	$fp, $19, 7
	.loc	1 44 18
	LOAD	$22, $19, 8
	.loc	1 50 21
	sub_s	$f7, $f7, $f15
	.loc	1 51 21
	sub_s	$18, $18, $f13
	.loc	1 50 21
	sub_s	$f15, $fp, $f15
	.loc	1 51 21
	sub_s	$f31, $22, $f13
	.loc	1 49 21
	sub_s	$f13, $f19, $6
	sub_s	$f19, $f12, $6
	.loc	1 56 21
	mul_s	$6, $f7, $f31
	.loc	1 56 35
	mul_s	$f12, $18, $f15
	.loc	1 57 21
	mul_s	$18, $18, $f13
	.loc	1 57 35
	mul_s	$8, $f19, $f31
	.loc	1 56 35
	sub_s	$6, $6, $f12
	.loc	1 57 35
	sub_s	$f12, $18, $8
	.loc	1 58 21
	mul_s	$f15, $f19, $f15
	.loc	1 58 35
	mul_s	$f7, $f7, $f13
	.loc	1 63 19
	mul_s	$f13, $6, $6
	.loc	1 63 33
	mul_s	$f19, $f12, $f12
	.loc	1 58 35
	sub_s	$f7, $f15, $f7
	.loc	1 63 33
	add_s	$8, $f13, $f19
	.loc	1 63 47
	mul_s	$f13, $f7, $f7
	add_s	$8, $8, $f13
	FPINVSQRT	$f13, $8
	.loc	1 68 13
	mul_s	$f21, $6, $f13
	.loc	1 69 13
	mul_s	$f20, $f12, $f13
	.loc	1 63 19
	mul_s	$6, $f21, $f24
	.loc	1 63 33
	mul_s	$f12, $f20, $23
	.loc	1 70 13
	mul_s	$f22, $f7, $f13
	.loc	1 63 33
	add_s	$8, $6, $f12
	.loc	1 63 47
	mul_s	$6, $f22, $20
	add_s	$8, $8, $6
	.loc	1 207 32
	c_olt_s	$zero, $8
	bc1f	.trax_main.29
	nop
.trax_main.28:
	mul_s	$f21, $f21, $f18
	mul_s	$f20, $f20, $f18
	mul_s	$f22, $f22, $f18
.trax_main.29:
	.loc	1 209 29
	mul_s	$8, $21, $f24
	.loc	1 210 29
	mul_s	$f7, $21, $23
	.loc	1 209 29
	add_s	$6, $f14, $8
	.loc	1 210 29
	add_s	$f7, $f11, $f7
	.loc	1 211 29
	mul_s	$f15, $21, $20
	.loc	1 49 21
	sub_s	$f12, $25, $6
	.loc	1 50 21
	sub_s	$f13, $26, $f7
	.loc	1 211 29
	add_s	$f23, $f6, $f15
	.loc	1 63 19
	mul_s	$f19, $f12, $f12
	.loc	1 63 33
	mul_s	$8, $f13, $f13
	.loc	1 51 21
	sub_s	$f15, $f17, $f23
	.loc	1 63 33
	add_s	$8, $f19, $8
	.loc	1 63 47
	mul_s	$f19, $f15, $f15
	add_s	$8, $8, $f19
	FPINVSQRT	$f19, $8
	.loc	1 213 30
	FPSQRT	$20, $8
	.loc	1 68 13
	mul_s	$21, $f12, $f19
	.loc	1 69 13
	mul_s	$22, $f13, $f19
	.loc	1 63 19
	mul_s	$f12, $f21, $21
	.loc	1 63 33
	mul_s	$8, $f20, $22
	.loc	1 70 13
	mul_s	$23, $f15, $f19
	.loc	1 63 33
	add_s	$8, $f12, $8
	.loc	1 63 47
	mul_s	$f12, $f22, $23
	add_s	$fp, $8, $f12
	.loc	1 218 15
	c_olt_s	$zero, $fp
	bc1f	.trax_main.53
	move	$f19, $f1
.trax_main.31:
	.loc	1 219 46
	mul_s	$f12, $f10, $f21
	.loc	1 220 46
	mul_s	$f13, $f10, $f20
	.loc	1 221 46
	mul_s	$f15, $f10, $f22
	.loc	1 219 46
	add_s	$f20, $6, $f12
	.loc	1 220 46
	add_s	$f21, $f7, $f13
	.loc	1 175 21
	blez	$3, .trax_main.52
	.loc	1 221 46
	add_s	$f22, $f23, $f15
.trax_main.32:
	lw	$f23, 0($sp)
	lw	$f24, 4($sp)
.trax_main.34:
	.loc	1 42 18
	LOAD	$f31, $f24, 0
	.loc	1 43 18
	LOAD	$6, $f24, 1
	.loc	1 44 18
	LOAD	$f29, $f24, 2
	.loc	1 42 18
	LOAD	$f12, $f24, 6
	.loc	1 43 18
	LOAD	$f19, $f24, 7
	.loc	1 44 18
	LOAD	$f15, $f24, 8
	.loc	1 42 18
	LOAD	$f13, $f24, 3
	.loc	1 43 18
	LOAD	$f7, $f24, 4
	.loc	1 50 21
	sub_s	$f25, $f19, $6
	.loc	1 51 21
	sub_s	$f26, $f15, $f29
	.loc	1 49 21
	sub_s	$f27, $f12, $f31
	.loc	1 44 18
	LOAD	$f12, $f24, 5
	.loc	1 56 21
	mul_s	$f15, $22, $f26
	.loc	1 56 35
	mul_s	$18, $23, $f25
	.loc	1 57 21
	mul_s	$f19, $23, $f27
	.loc	1 57 35
	mul_s	$f28, $21, $f26
	.loc	1 49 21
	sub_s	$f30, $f13, $f31
	.loc	1 56 35
	sub_s	$f13, $f15, $18
	.loc	1 50 21
	sub_s	$f7, $f7, $6
	.loc	1 57 35
	sub_s	$f19, $f19, $f28
	.loc	1 58 21
	mul_s	$f15, $21, $f25
	.loc	1 58 35
	mul_s	$18, $22, $f27
	.loc	1 63 19
	mul_s	$f28, $f30, $f13
	.loc	1 63 33
	mul_s	$8, $f7, $f19
	.loc	1 51 21
	sub_s	$f12, $f12, $f29
	.loc	1 58 35
	sub_s	$18, $f15, $18
	.loc	1 63 33
	add_s	$f15, $f28, $8
	.loc	1 63 47
	mul_s	$8, $f12, $18
	add_s	$8, $f15, $8
	and_m	$f15, $8, $f9
	.loc	1 10 21
	c_olt_s	$f15, $f2
	bc1t	.trax_main.49
	.loc	1 49 21
	sub_s	$f31, $f20, $f31
.trax_main.36:
	FPINV	$f28, $8
	.loc	1 50 21
	sub_s	$f15, $f21, $6
	.loc	1 63 19
	mul_s	$6, $f31, $f13
	.loc	1 63 33
	mul_s	$f19, $f15, $f19
	.loc	1 51 21
	sub_s	$f13, $f22, $f29
	.loc	1 63 33
	add_s	$6, $6, $f19
	.loc	1 63 47
	mul_s	$f19, $f13, $18
	add_s	$6, $6, $f19
	.loc	1 136 33
	mul_s	$6, $6, $f28
	.loc	1 137 13
	c_olt_s	$6, $zero
	bc1t	.trax_main.49
	.loc	1 137 25
	c_olt_s	$5, $6
.trax_main.38:
	bc1t	.trax_main.49
	nop
.trax_main.40:
	.loc	1 56 21
	mul_s	$f19, $f15, $f12
	.loc	1 56 35
	mul_s	$8, $f13, $f7
	.loc	1 57 21
	mul_s	$f13, $f13, $f30
	.loc	1 57 35
	mul_s	$18, $f31, $f12
	.loc	1 56 35
	sub_s	$f12, $f19, $8
	.loc	1 57 35
	sub_s	$f13, $f13, $18
	.loc	1 58 21
	mul_s	$f7, $f31, $f7
	.loc	1 58 35
	mul_s	$f19, $f15, $f30
	.loc	1 63 19
	mul_s	$f15, $21, $f12
	.loc	1 63 33
	mul_s	$8, $22, $f13
	.loc	1 58 35
	sub_s	$f7, $f7, $f19
	.loc	1 63 33
	add_s	$f15, $f15, $8
	.loc	1 63 47
	mul_s	$f19, $23, $f7
	add_s	$f15, $f15, $f19
	.loc	1 140 35
	mul_s	$f15, $f15, $f28
	.loc	1 141 13
	c_olt_s	$f15, $zero
	bc1t	.trax_main.49
	.loc	1 141 25
	add_s	$6, $6, $f15
.trax_main.42:
	.loc	1 141 29
	c_olt_s	$5, $6
	bc1t	.trax_main.49
	nop
.trax_main.44:
	.loc	1 63 19
	mul_s	$6, $f27, $f12
	.loc	1 63 33
	mul_s	$f12, $f25, $f13
	.loc	1 63 47
	mul_s	$f7, $f26, $f7
	.loc	1 63 33
	add_s	$6, $6, $f12
	.loc	1 63 47
	add_s	$6, $6, $f7
	.loc	1 143 31
	mul_s	$8, $6, $f28
	.loc	1 11 15
	c_ole_s	$8, $f16
	bc1t	.trax_main.49
	.loc	1 144 28
	c_ole_s	$20, $8
.trax_main.46:
	bc1f	.trax_main.53
	move	$f19, $f1
.trax_main.49:
	addiu	$f23, $f23, 1
	.loc	1 175 21
	bne	$f23, $3, .trax_main.34
	addiu	$f24, $f24, 11
.trax_main.52:
	mul_s	$6, $f8, $fp
	add_s	$f19, $f1, $6
.trax_main.53:
	.loc	1 226 17
	LOAD	$6, $19, 10
	mul	$6, $6, $f0
	.loc	1 227 39
	addu	$6, $27, $6
	.loc	1 42 18
	LOAD	$f7, $6, 4
	.loc	1 43 18
	LOAD	$f13, $6, 5
	.loc	1 44 18
	LOAD	$6, $6, 6
	.loc	1 228 23
	mul_s	$f12, $f7, $f19
	.loc	1 229 23
	mul_s	$f7, $f13, $f19
	.loc	1 230 23
	mul_s	$6, $6, $f19
.trax_main.54:
	.loc	1 81 13
	c_olt_s	$f12, $zero
	bc1f	.trax_main.56
	nop
.trax_main.55:
	j	.trax_main.57
	lw	$f12, 0($sp)
.trax_main.56:
	FPMIN	$f12, $5, $f12
.trax_main.57:
	mul	$f5, $f5, $7
	.loc	1 235 37
	addu	$f5, $2, $f5
	.loc	1 236 33
	STORE	$f5, $f12, 0
	.loc	1 81 13
	c_olt_s	$f7, $zero
	bc1t	.trax_main.60
	lw	$8, 0($sp)
.trax_main.59:
	FPMIN	$8, $5, $f7
.trax_main.60:
	c_olt_s	$6, $zero
	bc1f	.trax_main.62
	.loc	1 237 33
	STORE	$f5, $8, 1
.trax_main.61:
	.loc	1 81 13
	j	.trax_main.63
	lw	$6, 0($sp)
.trax_main.62:
	FPMIN	$6, $5, $6
.trax_main.63:
	.loc	1 238 33
	STORE	$f5, $6, 2
	.loc	1 250 77
	ATOMIC_INC	$f5, $zero
	.loc	1 250 49
	slt	$6, $f5, $4
	bnez	$6, .trax_main.3
	nop
.trax_main.66:
	jr	$ra
	addiu	$sp, $sp, 32
.TRaX_INIT:
