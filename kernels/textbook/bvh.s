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
	.file	1 "kernels/textbook/bvh.c"
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -864
	.loc	1 384 26
	ATOMIC_INC	$11, $zero
	.loc	1 102 20
	LOAD	$12, $zero, 8
	LOAD	$6, $zero, 10
	LOAD	$5, $zero, 11
	LOAD	$1, $zero, 12
	.loc	1 95 21
	LOAD	$8, $zero, 1
	.loc	1 96 21
	LOAD	$14, $zero, 4
	.loc	1 176 20
	LOAD	$15, $12, 0
	.loc	1 46 18
	LOAD	$9, $6, 0
	.loc	1 177 19
	LOAD	$24, $12, 3
	.loc	1 187 20
	LOAD	$25, $12, 1
	.loc	1 47 18
	LOAD	$10, $6, 1
	.loc	1 188 19
	LOAD	$26, $12, 4
	.loc	1 198 20
	LOAD	$27, $12, 2
	.loc	1 48 18
	LOAD	$13, $6, 2
	.loc	1 199 19
	LOAD	$4, $12, 5
	.loc	1 46 18
	LOAD	$2, $6, 12
	sw	$2, 80($sp)
	.loc	1 97 25
	LOAD	$2, $zero, 2
	sw	$2, 88($sp)
	.loc	1 46 18
	LOAD	$2, $6, 15
	sw	$2, 84($sp)
	.loc	1 98 25
	LOAD	$2, $zero, 5
	sw	$2, 76($sp)
	.loc	1 46 18
	LOAD	$2, $6, 18
	sw	$2, 72($sp)
	.loc	1 47 18
	LOAD	$2, $6, 13
	sw	$2, 64($sp)
	LOAD	$2, $6, 16
	sw	$2, 68($sp)
	LOAD	$3, $6, 19
	sw	$3, 60($sp)
	.loc	1 48 18
	LOAD	$f18, $6, 14
	sw	$f18, 52($sp)
	LOAD	$f0, $6, 17
	sw	$f0, 56($sp)
	LOAD	$f19, $6, 20
	sw	$f19, 48($sp)
	.loc	1 46 18
	LOAD	$2, $5, 0
	sw	$2, 20($sp)
	.loc	1 47 18
	LOAD	$6, $5, 1
	sw	$6, 24($sp)
	.loc	1 48 18
	LOAD	$fp, $5, 2
	sw	$fp, 28($sp)
	.loc	1 46 18
	LOAD	$3, $1, 0
	sw	$3, 16($sp)
	.loc	1 47 18
	LOAD	$f1, $1, 1
	sw	$f1, 12($sp)
	.loc	1 48 18
	LOAD	$f9, $1, 2
	sw	$f9, 8($sp)
	.loc	1 103 26
	LOAD	$f19, $zero, 9
	sw	$f19, 4($sp)
	.loc	1 99 28
	LOAD	$f10, $zero, 7
	sw	$f10, 0($sp)
	.loc	1 294 17
	LOADIMM	$f2, 1
	.loc	1 384 49
	mul	$f5, $8, $14
	.loc	1 176 31
	sub_s	$f4, $15, $9
	sw	$f4, 44($sp)
	.loc	1 177 30
	sub_s	$f6, $24, $9
	sw	$f6, 40($sp)
	.loc	1 187 31
	sub_s	$f7, $25, $10
	sw	$f7, 36($sp)
	.loc	1 188 30
	sub_s	$f7, $26, $10
	.loc	1 198 31
	sub_s	$f11, $27, $13
	.loc	1 199 30
	sub_s	$f12, $4, $13
	LOADIMM	$f15, 1065353216
	.loc	1 85 13
	LOADIMM	$f8, 0
	LOADIMM	$f10, 3
	LOADIMM	$f13, 25
	LOADIMM	$f14, 1045220557
	LOADIMM	$f16, 1061997773
	.loc	1 13 15
	LOADIMM	$16, 953267991
	.loc	1 12 21
	LOADIMM	$17, 841731191
	LOADIMM	$18, 2147483647
	.loc	1 355 46
	LOADIMM	$19, 1008981770
	LOADIMM	$20, -1082130432
	.loc	1 226 49
	LOADIMM	$21, 1900671690
	LOADIMM	$22, 1073741824
	.loc	1 384 49
	slt	$14, $11, $f5
	LOADIMM	$23, 1056964608
	.loc	1 222 15
	negu	$f18, $f2
	sw	$f18, 32($sp)
	.loc	1 384 49
	beqz	$14, .trax_main.113
	addiu	$f20, $sp, 604
.trax_main.3:
	.loc	1 385 23
	div	$zero, $11, $8
	mfhi	$14
	.loc	1 115 24
	cvt_s_w	$14, $14
	.loc	1 386 23
	mflo	$f18
	add_s	$14, $14, $23
	.loc	1 116 24
	cvt_s_w	$f18, $f18
	mul_s	$14, $14, $22
	add_s	$f18, $f18, $23
	lw	$24, 88($sp)
	.loc	1 115 43
	mul_s	$14, $14, $24
	mul_s	$f18, $f18, $22
	sub_s	$f9, $14, $f15
	lw	$26, 76($sp)
	.loc	1 116 43
	mul_s	$f19, $f18, $26
	lw	$25, 84($sp)
	.loc	1 118 33
	mul_s	$14, $f9, $25
	sub_s	$f17, $f19, $f15
	lw	$2, 68($sp)
	.loc	1 119 33
	mul_s	$f18, $f9, $2
	lw	$15, 80($sp)
	.loc	1 118 33
	add_s	$14, $15, $14
	lw	$27, 72($sp)
	.loc	1 118 51
	mul_s	$15, $f17, $27
	lw	$1, 64($sp)
	.loc	1 119 33
	add_s	$f18, $1, $f18
	lw	$3, 60($sp)
	.loc	1 119 51
	mul_s	$f19, $f17, $3
	lw	$f0, 56($sp)
	.loc	1 120 33
	mul_s	$24, $f9, $f0
	.loc	1 118 51
	add_s	$f9, $14, $15
	.loc	1 119 51
	add_s	$f23, $f18, $f19
	lw	$f19, 52($sp)
	.loc	1 120 33
	add_s	$f18, $f19, $24
	lw	$f19, 48($sp)
	.loc	1 120 51
	mul_s	$f17, $f17, $f19
	.loc	1 67 19
	mul_s	$14, $f9, $f9
	.loc	1 67 33
	mul_s	$15, $f23, $f23
	.loc	1 120 51
	add_s	$f24, $f18, $f17
	.loc	1 67 33
	add_s	$f17, $14, $15
	.loc	1 67 47
	mul_s	$f18, $f24, $f24
	add_s	$f17, $f17, $f18
	FPINVSQRT	$f25, $f17
	.loc	1 72 13
	mul_s	$f22, $f9, $f25
	FPINV	$f27, $f22
	lw	$f4, 44($sp)
	.loc	1 176 43
	mul_s	$f17, $f4, $f27
	lw	$f6, 40($sp)
	.loc	1 177 42
	mul_s	$f19, $f6, $f27
	FPMIN	$f18, $f19, $f17
	FPMAX	$f19, $f17, $f19
	FPMAX	$f17, $f18, $zero
	FPMIN	$f18, $f19, $21
	.loc	1 184 14
	c_olt_s	$f18, $f17
	bc1f	.trax_main.5
	move	$f26, $21
.trax_main.4:
	j	.trax_main.58
	lw	$f21, 32($sp)
.trax_main.5:
	.loc	1 73 13
	mul_s	$f28, $f23, $f25
	FPINV	$f29, $f28
	lw	$14, 36($sp)
	.loc	1 187 43
	mul_s	$f19, $14, $f29
	.loc	1 188 42
	mul_s	$15, $f7, $f29
	FPMIN	$14, $15, $f19
	FPMAX	$f19, $f19, $15
	FPMAX	$f17, $14, $f17
	FPMIN	$f18, $f19, $f18
	.loc	1 195 14
	c_olt_s	$f18, $f17
	bc1f	.trax_main.7
	move	$f26, $21
.trax_main.6:
	j	.trax_main.58
	lw	$f21, 32($sp)
.trax_main.7:
	.loc	1 74 13
	mul_s	$f30, $f24, $f25
	FPINV	$f31, $f30
	.loc	1 198 43
	mul_s	$f19, $f11, $f31
	.loc	1 199 42
	mul_s	$15, $f12, $f31
	FPMIN	$14, $15, $f19
	FPMAX	$f19, $f19, $15
	FPMAX	$14, $14, $f17
	FPMIN	$15, $f19, $f18
	.loc	1 206 14
	c_olt_s	$15, $14
	bc1f	.trax_main.9
	move	$f26, $21
.trax_main.8:
	j	.trax_main.58
	lw	$f21, 32($sp)
.trax_main.9:
	addiu	$4, $sp, 92
	move	$5, $f8
	move	$6, $f8
	lw	$f21, 32($sp)
	move	$f26, $21
.trax_main.10:
	sll	$14, $6, 3
.trax_main.10.d:
	.loc	1 229 33
	addu	$14, $12, $14
	.loc	1 230 27
	LOAD	$fp, $14, 6
	.loc	1 232 21
	bgez	$fp, .trax_main.31
	LOAD	$6, $14, 7
.trax_main.11:
	sll	$f18, $6, 3
	.loc	1 172 29
	addu	$14, $12, $f18
	.loc	1 176 20
	LOAD	$f19, $14, 0
	.loc	1 177 19
	LOAD	$f18, $14, 3
	.loc	1 176 31
	sub_s	$15, $f19, $9
	.loc	1 177 30
	sub_s	$f19, $f18, $9
	.loc	1 176 43
	mul_s	$f17, $15, $f27
	.loc	1 177 42
	mul_s	$f19, $f19, $f27
	FPMIN	$15, $f19, $f17
	FPMAX	$f19, $f17, $f19
	FPMAX	$f17, $15, $zero
	FPMIN	$f18, $f19, $f26
	.loc	1 184 14
	c_olt_s	$f18, $f17
	bc1f	.trax_main.13
	nop
.trax_main.12:
	move	$f17, $f8
	j	.trax_main.16
	move	$f18, $f8
.trax_main.13:
	.loc	1 187 20
	LOAD	$15, $14, 1
	.loc	1 188 19
	LOAD	$24, $14, 4
	.loc	1 187 31
	sub_s	$15, $15, $10
	.loc	1 188 30
	sub_s	$24, $24, $10
	.loc	1 187 43
	mul_s	$15, $15, $f29
	.loc	1 188 42
	mul_s	$25, $24, $f29
	FPMIN	$24, $25, $15
	FPMAX	$15, $15, $25
	FPMAX	$f17, $24, $f17
	FPMIN	$f18, $15, $f18
	.loc	1 195 14
	c_olt_s	$f18, $f17
	bc1f	.trax_main.15
	nop
.trax_main.14:
	move	$f17, $f8
	j	.trax_main.16
	move	$f18, $f8
.trax_main.15:
	.loc	1 198 20
	LOAD	$15, $14, 2
	.loc	1 199 19
	LOAD	$24, $14, 5
	.loc	1 198 31
	sub_s	$15, $15, $13
	.loc	1 199 30
	sub_s	$24, $24, $13
	.loc	1 198 43
	mul_s	$15, $15, $f31
	.loc	1 199 42
	mul_s	$25, $24, $f31
	FPMIN	$24, $25, $15
	FPMAX	$15, $15, $25
	FPMAX	$f17, $24, $f17
	FPMIN	$15, $15, $f18
	c_olt_s	$15, $f17
	move	$f18, $f2
	movt	$f18, $f8, $fcc0
	movt	$f17, $f8, $fcc0
.trax_main.16:
	.loc	1 176 20
	LOAD	$15, $14, 8
	.loc	1 177 19
	LOAD	$24, $14, 11
	.loc	1 176 31
	sub_s	$15, $15, $9
	.loc	1 177 30
	sub_s	$24, $24, $9
	.loc	1 176 43
	mul_s	$15, $15, $f27
	.loc	1 177 42
	mul_s	$25, $24, $f27
	FPMIN	$24, $25, $15
	FPMAX	$15, $15, $25
	FPMAX	$f19, $24, $zero
	FPMIN	$15, $15, $f26
	.loc	1 184 14
	c_olt_s	$15, $f19
	bc1f	.trax_main.18
	move	$f9, $f8
.trax_main.17:
	j	.trax_main.21
	move	$f19, $f8
.trax_main.18:
	.loc	1 187 20
	LOAD	$24, $14, 9
	.loc	1 188 19
	LOAD	$25, $14, 12
	.loc	1 187 31
	sub_s	$24, $24, $10
	.loc	1 188 30
	sub_s	$25, $25, $10
	.loc	1 187 43
	mul_s	$24, $24, $f29
	.loc	1 188 42
	mul_s	$26, $25, $f29
	FPMIN	$25, $26, $24
	FPMAX	$24, $24, $26
	FPMAX	$f19, $25, $f19
	FPMIN	$15, $24, $15
	.loc	1 195 14
	c_olt_s	$15, $f19
	bc1f	.trax_main.20
	move	$f9, $f8
.trax_main.19:
	j	.trax_main.21
	move	$f19, $f8
.trax_main.20:
	.loc	1 198 20
	LOAD	$24, $14, 10
	.loc	1 199 19
	LOAD	$25, $14, 13
	.loc	1 198 31
	sub_s	$14, $24, $13
	.loc	1 199 30
	sub_s	$24, $25, $13
	.loc	1 198 43
	mul_s	$14, $14, $f31
	.loc	1 199 42
	mul_s	$25, $24, $f31
	FPMIN	$24, $25, $14
	FPMAX	$14, $14, $25
	FPMAX	$f9, $24, $f19
	FPMIN	$14, $14, $15
	c_olt_s	$14, $f9
	move	$f19, $f2
	movt	$f19, $f8, $fcc0
	movt	$f9, $f8, $fcc0
.trax_main.21:
	.loc	1 236 17
	beqz	$f18, .trax_main.28
	nop
.trax_main.22:
	.loc	1 236 29
	beqz	$f19, .trax_main.10.d
	sll	$14, $6, 3
.trax_main.24:
	sll	$15, $5, 3
	addiu	$14, $6, 1
	.loc	1 237 31
	c_ole_s	$f17, $f9
	bc1f	.trax_main.26
	addu	$15, $4, $15
.trax_main.25:
	.loc	1 238 27
	sw	$14, 0($15)
	.loc	1 240 28
	j	.trax_main.27
	.loc	1 239 27
	sw	$f9, 4($15)
.trax_main.26:
	.loc	1 242 27
	sw	$6, 0($15)
	.loc	1 243 27
	sw	$f17, 4($15)
	move	$6, $14
.trax_main.27:
	.loc	1 246 17
	j	.trax_main.10
	addiu	$5, $5, 1
.trax_main.28:
	.loc	1 253 17
	beqz	$f19, .trax_main.53
	addiu	$6, $6, 1
.trax_main.30:
	.loc	1 254 32
	j	.trax_main.10.d
	sll	$14, $6, 3
.trax_main.31:
	.loc	1 259 29
	blez	$fp, .trax_main.53
	nop
.trax_main.32:
	move	$14, $f8
.trax_main.34:
	.loc	1 46 18
	LOAD	$26, $6, 0
	.loc	1 48 18
	LOAD	$7, $6, 8
	LOAD	$24, $6, 2
	.loc	1 47 18
	LOAD	$f0, $6, 7
	LOAD	$1, $6, 1
	.loc	1 46 18
	LOAD	$f1, $6, 6
	LOAD	$f9, $6, 3
	.loc	1 55 21
	sub_s	$f17, $7, $24
	.loc	1 54 21
	sub_s	$f18, $f0, $1
	.loc	1 47 18
	LOAD	$f3, $6, 4
	.loc	1 53 21
	sub_s	$f19, $f1, $26
	.loc	1 60 21
	mul_s	$27, $f28, $f17
	.loc	1 60 35
	mul_s	$3, $f30, $f18
	.loc	1 61 21
	mul_s	$2, $f30, $f19
	.loc	1 61 35
	mul_s	$f0, $f22, $f17
	.loc	1 48 18
	LOAD	$15, $6, 5
	.loc	1 53 21
	sub_s	$25, $f9, $26
	.loc	1 60 35
	sub_s	$7, $27, $3
	.loc	1 54 21
	sub_s	$27, $f3, $1
	.loc	1 61 35
	sub_s	$f0, $2, $f0
	.loc	1 62 21
	mul_s	$f9, $f22, $f18
	.loc	1 62 35
	mul_s	$f1, $f28, $f19
	.loc	1 67 19
	mul_s	$3, $25, $7
	.loc	1 67 33
	mul_s	$f3, $27, $f0
	.loc	1 55 21
	sub_s	$2, $15, $24
	.loc	1 62 35
	sub_s	$f1, $f9, $f1
	.loc	1 67 33
	add_s	$f9, $3, $f3
	.loc	1 67 47
	mul_s	$15, $2, $f1
	add_s	$f3, $f9, $15
	and_m	$15, $f3, $18
	.loc	1 12 21
	c_olt_s	$15, $17
	bc1t	.trax_main.49
	.loc	1 53 21
	sub_s	$3, $9, $26
.trax_main.36:
	FPINV	$15, $f3
	.loc	1 54 21
	sub_s	$1, $10, $1
	.loc	1 67 19
	mul_s	$26, $3, $7
	.loc	1 67 33
	mul_s	$7, $1, $f0
	.loc	1 55 21
	sub_s	$f9, $13, $24
	.loc	1 67 33
	add_s	$24, $26, $7
	.loc	1 67 47
	mul_s	$26, $f9, $f1
	add_s	$24, $24, $26
	.loc	1 141 33
	mul_s	$26, $24, $15
	.loc	1 142 13
	c_olt_s	$26, $zero
	bc1t	.trax_main.49
	.loc	1 142 25
	c_olt_s	$f15, $26
.trax_main.38:
	bc1t	.trax_main.49
	nop
.trax_main.40:
	.loc	1 60 21
	mul_s	$24, $1, $2
	.loc	1 60 35
	mul_s	$7, $f9, $27
	.loc	1 61 21
	mul_s	$f0, $f9, $25
	.loc	1 61 35
	mul_s	$2, $3, $2
	.loc	1 60 35
	sub_s	$7, $24, $7
	.loc	1 61 35
	sub_s	$f0, $f0, $2
	.loc	1 62 21
	mul_s	$f9, $3, $27
	.loc	1 62 35
	mul_s	$25, $1, $25
	.loc	1 67 19
	mul_s	$24, $f22, $7
	.loc	1 67 33
	mul_s	$27, $f28, $f0
	.loc	1 62 35
	sub_s	$f1, $f9, $25
	.loc	1 67 33
	add_s	$f9, $24, $27
	.loc	1 67 47
	mul_s	$24, $f30, $f1
	add_s	$24, $f9, $24
	.loc	1 145 35
	mul_s	$24, $24, $15
	.loc	1 146 13
	c_olt_s	$24, $zero
	bc1t	.trax_main.49
	.loc	1 146 25
	add_s	$24, $26, $24
.trax_main.42:
	.loc	1 146 29
	c_olt_s	$f15, $24
	bc1t	.trax_main.49
	nop
.trax_main.44:
	.loc	1 67 19
	mul_s	$f9, $f19, $7
	.loc	1 67 33
	mul_s	$f18, $f18, $f0
	.loc	1 67 47
	mul_s	$f17, $f17, $f1
	.loc	1 67 33
	add_s	$f9, $f9, $f18
	.loc	1 67 47
	add_s	$f6, $f9, $f17
	.loc	1 148 31
	mul_s	$f9, $f6, $15
	.loc	1 13 15
	c_ole_s	$f9, $16
	bc1t	.trax_main.49
	.loc	1 149 28
	c_ole_s	$f26, $f9
.trax_main.46:
	bc1t	.trax_main.49
	c_olt_s	$f9, $f26
.trax_main.48:
	FPMIN	$f26, $f9, $f26
	movt	$f21, $6, $fcc0
.trax_main.49:
	addiu	$14, $14, 1
	.loc	1 259 29
	bne	$14, $fp, .trax_main.34
	addiu	$6, $6, 11
.trax_main.53:
	.loc	1 273 23
	beqz	$5, .trax_main.58
	sll	$14, $5, 3
.trax_main.55:
	addu	$14, $4, $14
	.loc	1 276 23
	lw	$15, -4($14)
	.loc	1 276 31
	c_olt_s	$15, $f26
	bc1f	.trax_main.53
	addiu	$5, $5, -1
.trax_main.56:
	.loc	1 279 22
	j	.trax_main.10
	lw	$6, -8($14)
.trax_main.58:
	.loc	1 336 18
	bgez	$f21, .trax_main.60
	nop
.trax_main.59:
	lw	$15, 4($sp)
	lw	$7, 16($sp)
	lw	$f0, 12($sp)
	lw	$f9, 8($sp)
	lw	$f17, 28($sp)
	lw	$f18, 24($sp)
	j	.trax_main.101
	lw	$f19, 20($sp)
.trax_main.60:
	.loc	1 47 18
	LOAD	$f18, $f21, 4
	LOAD	$f17, $f21, 1
	.loc	1 48 18
	LOAD	$f19, $f21, 8
	LOAD	$14, $f21, 2
	LOAD	$15, $f21, 5
	.loc	1 47 18
	LOAD	$24, $f21, 7
	.loc	1 46 18
	LOAD	$25, $f21, 6
	LOAD	$26, $f21, 0
	LOAD	$1, $f21, 3
	.loc	1 54 21
	sub_s	$f9, $f18, $f17
	.loc	1 55 21
	sub_s	$f19, $f19, $14
	sub_s	$27, $15, $14
	.loc	1 54 21
	sub_s	$f18, $24, $f17
	.loc	1 53 21
	sub_s	$14, $25, $26
	sub_s	$15, $1, $26
	.loc	1 60 21
	mul_s	$24, $f9, $f19
	.loc	1 60 35
	mul_s	$25, $27, $f18
	.loc	1 61 21
	mul_s	$26, $27, $14
	.loc	1 61 35
	mul_s	$27, $15, $f19
	.loc	1 60 35
	sub_s	$f17, $24, $25
	.loc	1 61 35
	sub_s	$f19, $26, $27
	.loc	1 62 21
	mul_s	$f18, $15, $f18
	.loc	1 62 35
	mul_s	$14, $f9, $14
	.loc	1 67 19
	mul_s	$15, $f17, $f17
	.loc	1 67 33
	mul_s	$24, $f19, $f19
	.loc	1 62 35
	sub_s	$14, $f18, $14
	.loc	1 67 33
	add_s	$15, $15, $24
	.loc	1 67 47
	mul_s	$24, $14, $14
	mul_s	$4, $f23, $f25
	add_s	$15, $15, $24
	mul_s	$27, $f24, $f25
	FPINVSQRT	$15, $15
	.loc	1 72 13
	mul_s	$f18, $f17, $15
	.loc	1 73 13
	mul_s	$f17, $f19, $15
	.loc	1 67 19
	mul_s	$24, $f18, $f22
	.loc	1 67 33
	mul_s	$25, $f17, $4
	.loc	1 74 13
	mul_s	$f19, $14, $15
	.loc	1 67 33
	add_s	$14, $24, $25
	.loc	1 67 47
	mul_s	$15, $f19, $27
	add_s	$14, $14, $15
	.loc	1 341 32
	c_olt_s	$zero, $14
	bc1f	.trax_main.63
	nop
.trax_main.62:
	mul_s	$f18, $f18, $20
	mul_s	$f17, $f17, $20
	mul_s	$f19, $f19, $20
.trax_main.63:
	.loc	1 343 29
	mul_s	$14, $f26, $f22
	.loc	1 344 29
	mul_s	$15, $f26, $4
	.loc	1 343 29
	add_s	$14, $9, $14
	.loc	1 344 29
	add_s	$1, $10, $15
	.loc	1 345 29
	mul_s	$15, $f26, $27
	lw	$7, 16($sp)
	.loc	1 53 21
	sub_s	$24, $7, $14
	lw	$f0, 12($sp)
	.loc	1 54 21
	sub_s	$25, $f0, $1
	.loc	1 345 29
	add_s	$15, $13, $15
	.loc	1 67 19
	mul_s	$27, $24, $24
	.loc	1 67 33
	mul_s	$2, $25, $25
	lw	$f9, 8($sp)
	.loc	1 55 21
	sub_s	$26, $f9, $15
	.loc	1 67 33
	add_s	$27, $27, $2
	.loc	1 67 47
	mul_s	$2, $26, $26
	add_s	$2, $27, $2
	FPINVSQRT	$27, $2
	.loc	1 72 13
	mul_s	$5, $24, $27
	.loc	1 73 13
	mul_s	$6, $25, $27
	.loc	1 67 19
	mul_s	$24, $f18, $5
	.loc	1 67 33
	mul_s	$25, $f17, $6
	.loc	1 74 13
	mul_s	$f22, $26, $27
	.loc	1 67 33
	add_s	$24, $24, $25
	.loc	1 67 47
	mul_s	$25, $f19, $f22
	add_s	$f23, $24, $25
	.loc	1 352 15
	c_olt_s	$zero, $f23
	bc1t	.trax_main.65
	.loc	1 347 30
	FPSQRT	$4, $2
.trax_main.64:
	.loc	1 352 15
	j	.trax_main.100
	move	$6, $f14
.trax_main.65:
	FPINV	$f24, $5
	FPINV	$f25, $6
	FPINV	$f26, $f22
	.loc	1 353 46
	mul_s	$24, $19, $f18
	.loc	1 354 46
	mul_s	$25, $19, $f17
	.loc	1 355 46
	mul_s	$f19, $19, $f19
	.loc	1 353 46
	add_s	$f27, $14, $24
	.loc	1 354 46
	add_s	$f28, $1, $25
	.loc	1 355 46
	add_s	$f29, $15, $f19
	.loc	1 293 11
	sw	$zero, 604($sp)
	move	$f30, $f2
.trax_main.66:
	sll	$14, $f30, 2
.trax_main.66.d:
	addu	$14, $f20, $14
	.loc	1 295 26
	lw	$15, -4($14)
	sll	$15, $15, 3
	.loc	1 172 29
	addu	$15, $12, $15
	.loc	1 176 20
	LOAD	$24, $15, 0
	.loc	1 177 19
	LOAD	$25, $15, 3
	.loc	1 176 31
	sub_s	$24, $24, $f27
	.loc	1 177 30
	sub_s	$25, $25, $f27
	.loc	1 176 43
	mul_s	$f19, $24, $f24
	.loc	1 177 42
	mul_s	$25, $25, $f24
	FPMIN	$24, $25, $f19
	FPMAX	$25, $f19, $25
	FPMAX	$f17, $24, $zero
	FPMIN	$f18, $25, $4
	.loc	1 184 14
	c_olt_s	$f18, $f17
	bc1t	.trax_main.72
	nop
.trax_main.68:
	.loc	1 187 20
	LOAD	$24, $15, 1
	.loc	1 188 19
	LOAD	$25, $15, 4
	.loc	1 187 31
	sub_s	$24, $24, $f28
	.loc	1 188 30
	sub_s	$25, $25, $f28
	.loc	1 187 43
	mul_s	$24, $24, $f25
	.loc	1 188 42
	mul_s	$26, $25, $f25
	FPMIN	$25, $26, $24
	FPMAX	$24, $24, $26
	FPMAX	$f17, $25, $f17
	FPMIN	$f18, $24, $f18
	.loc	1 195 14
	c_olt_s	$f18, $f17
	bc1t	.trax_main.72
	nop
.trax_main.70:
	.loc	1 198 20
	LOAD	$24, $15, 2
	.loc	1 199 19
	LOAD	$25, $15, 5
	.loc	1 198 31
	sub_s	$24, $24, $f29
	.loc	1 199 30
	sub_s	$25, $25, $f29
	.loc	1 198 43
	mul_s	$24, $24, $f26
	.loc	1 199 42
	mul_s	$26, $25, $f26
	FPMIN	$25, $26, $24
	FPMAX	$24, $24, $26
	FPMAX	$25, $25, $f17
	FPMIN	$24, $24, $f18
	.loc	1 206 14
	c_olt_s	$24, $25
	bc1f	.trax_main.73
	nop
.trax_main.72:
	.loc	1 298 57
	j	.trax_main.97
	addiu	$f30, $f30, -1
.trax_main.73:
	.loc	1 300 23
	LOAD	$f31, $15, 6
	.loc	1 302 21
	bgez	$f31, .trax_main.75
	LOAD	$fp, $15, 7
.trax_main.74:
	addiu	$f17, $fp, 1
	.loc	1 303 19
	sw	$f17, -4($14)
	.loc	1 304 19
	sw	$fp, 0($14)
	j	.trax_main.97
	addiu	$f30, $f30, 1
.trax_main.75:
	.loc	1 307 29
	blez	$f31, .trax_main.96
	nop
.trax_main.76:
	move	$14, $f8
.trax_main.78:
	.loc	1 46 18
	LOAD	$26, $fp, 0
	.loc	1 48 18
	LOAD	$25, $fp, 8
	LOAD	$24, $fp, 2
	.loc	1 47 18
	LOAD	$27, $fp, 7
	LOAD	$1, $fp, 1
	.loc	1 46 18
	LOAD	$2, $fp, 6
	LOAD	$15, $fp, 3
	.loc	1 55 21
	sub_s	$f17, $25, $24
	.loc	1 54 21
	sub_s	$f18, $27, $1
	.loc	1 47 18
	LOAD	$27, $fp, 4
	.loc	1 53 21
	sub_s	$f19, $2, $26
	.loc	1 60 21
	mul_s	$3, $6, $f17
	.loc	1 60 35
	mul_s	$f3, $f22, $f18
	.loc	1 61 21
	mul_s	$f1, $f22, $f19
	.loc	1 61 35
	mul_s	$f4, $5, $f17
	.loc	1 48 18
	LOAD	$2, $fp, 5
	.loc	1 53 21
	sub_s	$25, $15, $26
	.loc	1 60 35
	sub_s	$3, $3, $f3
	.loc	1 54 21
	sub_s	$27, $27, $1
	.loc	1 61 35
	sub_s	$f1, $f1, $f4
	.loc	1 62 21
	mul_s	$15, $5, $f18
	.loc	1 62 35
	mul_s	$f3, $6, $f19
	.loc	1 67 19
	mul_s	$f4, $25, $3
	.loc	1 67 33
	mul_s	$f6, $27, $f1
	.loc	1 55 21
	sub_s	$2, $2, $24
	.loc	1 62 35
	sub_s	$f3, $15, $f3
	.loc	1 67 33
	add_s	$15, $f4, $f6
	.loc	1 67 47
	mul_s	$f4, $2, $f3
	add_s	$15, $15, $f4
	and_m	$f4, $15, $18
	.loc	1 12 21
	c_olt_s	$f4, $17
	bc1t	.trax_main.93
	.loc	1 53 21
	sub_s	$26, $f27, $26
.trax_main.80:
	FPINV	$15, $15
	.loc	1 54 21
	sub_s	$1, $f28, $1
	.loc	1 67 19
	mul_s	$f4, $26, $3
	.loc	1 67 33
	mul_s	$f1, $1, $f1
	.loc	1 55 21
	sub_s	$3, $f29, $24
	.loc	1 67 33
	add_s	$24, $f4, $f1
	.loc	1 67 47
	mul_s	$f1, $3, $f3
	add_s	$24, $24, $f1
	.loc	1 141 33
	mul_s	$24, $24, $15
	.loc	1 142 13
	c_olt_s	$24, $zero
	bc1t	.trax_main.93
	.loc	1 142 25
	c_olt_s	$f15, $24
.trax_main.82:
	bc1t	.trax_main.93
	nop
.trax_main.84:
	.loc	1 60 21
	mul_s	$f1, $1, $2
	.loc	1 60 35
	mul_s	$f3, $3, $27
	.loc	1 61 21
	mul_s	$3, $3, $25
	.loc	1 61 35
	mul_s	$f4, $26, $2
	.loc	1 60 35
	sub_s	$2, $f1, $f3
	.loc	1 61 35
	sub_s	$3, $3, $f4
	.loc	1 62 21
	mul_s	$26, $26, $27
	.loc	1 62 35
	mul_s	$25, $1, $25
	.loc	1 67 19
	mul_s	$27, $5, $2
	.loc	1 67 33
	mul_s	$1, $6, $3
	.loc	1 62 35
	sub_s	$25, $26, $25
	.loc	1 67 33
	add_s	$26, $27, $1
	.loc	1 67 47
	mul_s	$27, $f22, $25
	add_s	$26, $26, $27
	.loc	1 145 35
	mul_s	$26, $26, $15
	.loc	1 146 13
	c_olt_s	$26, $zero
	bc1t	.trax_main.93
	.loc	1 146 25
	add_s	$24, $24, $26
.trax_main.86:
	.loc	1 146 29
	c_olt_s	$f15, $24
	bc1t	.trax_main.93
	nop
.trax_main.88:
	.loc	1 67 19
	mul_s	$24, $f19, $2
	.loc	1 67 33
	mul_s	$26, $f18, $3
	.loc	1 67 47
	mul_s	$25, $f17, $25
	.loc	1 67 33
	add_s	$24, $24, $26
	.loc	1 67 47
	add_s	$24, $24, $25
	.loc	1 148 31
	mul_s	$15, $24, $15
	.loc	1 13 15
	c_ole_s	$15, $16
	bc1t	.trax_main.93
	.loc	1 149 28
	c_ole_s	$4, $15
.trax_main.90:
	bc1t	.trax_main.93.d
	addiu	$14, $14, 1
.trax_main.92:
	j	.trax_main.100
	move	$6, $f14
.trax_main.93:
	addiu	$14, $14, 1
.trax_main.93.d:
	.loc	1 307 29
	bne	$14, $f31, .trax_main.78
	addiu	$fp, $fp, 11
.trax_main.96:
	addiu	$f30, $f30, -1
.trax_main.97:
	.loc	1 294 17
	bgtz	$f30, .trax_main.66.d
	sll	$14, $f30, 2
.trax_main.99:
	mul_s	$14, $f16, $f23
	add_s	$6, $f14, $14
.trax_main.100:
	.loc	1 360 17
	LOAD	$14, $f21, 10
	mul	$14, $14, $f13
	lw	$15, 4($sp)
	.loc	1 361 39
	addu	$25, $15, $14
	.loc	1 46 18
	LOAD	$14, $25, 4
	.loc	1 47 18
	LOAD	$24, $25, 5
	.loc	1 48 18
	LOAD	$25, $25, 6
	.loc	1 362 23
	mul_s	$f19, $14, $6
	.loc	1 363 23
	mul_s	$f18, $24, $6
	.loc	1 364 23
	mul_s	$f17, $25, $6
.trax_main.101:
	.loc	1 85 13
	c_olt_s	$f19, $zero
	bc1f	.trax_main.103
	nop
.trax_main.102:
	j	.trax_main.104
	move	$f19, $f8
.trax_main.103:
	FPMIN	$f19, $f15, $f19
.trax_main.104:
	mul	$11, $11, $f10
	lw	$14, 0($sp)
	.loc	1 369 37
	addu	$11, $14, $11
	.loc	1 370 33
	STORE	$11, $f19, 0
	.loc	1 85 13
	c_olt_s	$f18, $zero
	bc1t	.trax_main.107
	move	$24, $f8
.trax_main.106:
	FPMIN	$24, $f15, $f18
.trax_main.107:
	.loc	1 371 33
	STORE	$11, $24, 1
	.loc	1 85 13
	c_olt_s	$f17, $zero
	bc1t	.trax_main.110
	move	$24, $f8
.trax_main.109:
	FPMIN	$24, $f15, $f17
.trax_main.110:
	.loc	1 372 33
	STORE	$11, $24, 2
	.loc	1 384 77
	ATOMIC_INC	$11, $zero
	.loc	1 384 49
	slt	$24, $11, $f5
	beqz	$24, .trax_main.113
	nop
.trax_main.111:
	sw	$14, 0($sp)
	sw	$15, 4($sp)
	sw	$f9, 8($sp)
	sw	$f0, 12($sp)
	j	.trax_main.3
	sw	$7, 16($sp)
.trax_main.113:
	jr	$ra
	addiu	$sp, $sp, 864
.TRaX_INIT:
