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
	addiu	$sp, $sp, -832
	LOAD	$12, $zero, 10
	LOAD	$11, $zero, 12
	LOAD	$10, $zero, 11
	.loc	1 294 17
	LOADIMM	$1, 1
	.loc	1 46 18
	LOAD	$8, $12, 0
	.loc	1 47 18
	LOAD	$9, $12, 1
	.loc	1 48 18
	LOAD	$f16, $12, 2
	.loc	1 46 18
	LOAD	$13, $12, 12
	sw	$13, 48($sp)
	.loc	1 47 18
	LOAD	$13, $12, 13
	sw	$13, 40($sp)
	.loc	1 48 18
	LOAD	$f18, $12, 14
	sw	$f18, 32($sp)
	.loc	1 46 18
	LOAD	$f10, $12, 15
	sw	$f10, 52($sp)
	.loc	1 47 18
	LOAD	$13, $12, 16
	sw	$13, 44($sp)
	.loc	1 48 18
	LOAD	$13, $12, 17
	sw	$13, 36($sp)
	.loc	1 46 18
	LOAD	$13, $12, 18
	.loc	1 47 18
	LOAD	$14, $12, 19
	.loc	1 48 18
	LOAD	$f15, $12, 20
	.loc	1 46 18
	LOAD	$15, $11, 0
	.loc	1 47 18
	LOAD	$24, $11, 1
	.loc	1 48 18
	LOAD	$25, $11, 2
	.loc	1 46 18
	LOAD	$27, $10, 0
	sw	$27, 16($sp)
	.loc	1 47 18
	LOAD	$2, $10, 1
	sw	$2, 20($sp)
	.loc	1 48 18
	LOAD	$19, $10, 2
	sw	$19, 24($sp)
	.loc	1 384 26
	ATOMIC_INC	$f4, $zero
	LOAD	$3, $zero, 1
	LOAD	$6, $zero, 4
	LOAD	$f11, $zero, 8
	LOAD	$5, $zero, 2
	sw	$5, 56($sp)
	LOAD	$5, $zero, 5
	LOAD	$f12, $zero, 9
	sw	$f12, 8($sp)
	LOAD	$f5, $zero, 7
	sw	$f5, 0($sp)
	.loc	1 384 49
	mul	$6, $3, $6
	LOADIMM	$f1, 1065353216
	.loc	1 85 13
	LOADIMM	$f3, 0
	LOADIMM	$f12, 3
	sw	$f12, 4($sp)
	LOADIMM	$7, 25
	LOADIMM	$f0, 1045220557
	LOADIMM	$10, 1061997773
	sw	$10, 12($sp)
	.loc	1 13 15
	LOADIMM	$f6, 953267991
	.loc	1 12 21
	LOADIMM	$f7, 841731191
	LOADIMM	$f9, 2147483647
	LOADIMM	$f13, 11
	.loc	1 355 46
	LOADIMM	$f14, 1008981770
	LOADIMM	$f19, -1082130432
	.loc	1 226 49
	LOADIMM	$16, 1900671690
	LOADIMM	$17, 1073741824
	LOADIMM	$18, 1056964608
	.loc	1 384 49
	slt	$10, $f4, $6
	.loc	1 222 15
	negu	$f10, $1
	sw	$f10, 28($sp)
	.loc	1 384 49
	beqz	$10, .trax_main.113
	addiu	$f27, $sp, 572
.trax_main.3:
	.loc	1 385 23
	div	$zero, $f4, $3
	.loc	1 176 20
	LOAD	$11, $f11, 0
	.loc	1 177 19
	LOAD	$10, $f11, 3
	.loc	1 385 23
	mfhi	$12
	.loc	1 115 24
	cvt_s_w	$12, $12
	.loc	1 386 23
	mflo	$f17
	add_s	$12, $12, $18
	.loc	1 116 24
	cvt_s_w	$f17, $f17
	mul_s	$12, $12, $17
	add_s	$f17, $f17, $18
	lw	$f2, 56($sp)
	.loc	1 115 43
	mul_s	$12, $12, $f2
	mul_s	$f17, $f17, $17
	sub_s	$f5, $12, $f1
	.loc	1 116 43
	mul_s	$f18, $f17, $5
	lw	$f10, 52($sp)
	.loc	1 118 33
	mul_s	$12, $f5, $f10
	sub_s	$f8, $f18, $f1
	lw	$2, 44($sp)
	.loc	1 119 33
	mul_s	$f18, $f5, $2
	lw	$27, 48($sp)
	.loc	1 118 33
	add_s	$12, $27, $12
	.loc	1 118 51
	mul_s	$26, $f8, $13
	lw	$f10, 40($sp)
	.loc	1 119 33
	add_s	$f18, $f10, $f18
	.loc	1 119 51
	mul_s	$27, $f8, $14
	lw	$2, 36($sp)
	.loc	1 120 33
	mul_s	$f12, $f5, $2
	.loc	1 118 51
	add_s	$f5, $12, $26
	.loc	1 119 51
	add_s	$22, $f18, $27
	lw	$f18, 32($sp)
	.loc	1 120 33
	add_s	$f10, $f18, $f12
	.loc	1 120 51
	mul_s	$f12, $f8, $f15
	.loc	1 67 19
	mul_s	$12, $f5, $f5
	.loc	1 67 33
	mul_s	$26, $22, $22
	.loc	1 120 51
	add_s	$23, $f10, $f12
	.loc	1 67 33
	add_s	$12, $12, $26
	.loc	1 67 47
	mul_s	$f17, $23, $23
	.loc	1 176 31
	sub_s	$f18, $11, $8
	.loc	1 67 47
	add_s	$f17, $12, $f17
	.loc	1 177 30
	sub_s	$10, $10, $8
	FPINVSQRT	$fp, $f17
	.loc	1 72 13
	mul_s	$21, $f5, $fp
	FPINV	$f21, $21
	.loc	1 176 43
	mul_s	$f18, $f18, $f21
	.loc	1 177 42
	mul_s	$10, $10, $f21
	FPMIN	$f17, $10, $f18
	FPMAX	$10, $f18, $10
	FPMAX	$f18, $f17, $zero
	FPMIN	$f10, $10, $16
	.loc	1 184 14
	c_olt_s	$f10, $f18
	bc1f	.trax_main.5
	lw	$20, 28($sp)
.trax_main.4:
	j	.trax_main.58
	move	$f20, $16
.trax_main.5:
	.loc	1 73 13
	mul_s	$f22, $22, $fp
	.loc	1 187 20
	LOAD	$10, $f11, 1
	FPINV	$f23, $f22
	.loc	1 188 19
	LOAD	$11, $f11, 4
	.loc	1 187 31
	sub_s	$10, $10, $9
	.loc	1 188 30
	sub_s	$11, $11, $9
	.loc	1 187 43
	mul_s	$10, $10, $f23
	.loc	1 188 42
	mul_s	$12, $11, $f23
	FPMIN	$11, $12, $10
	FPMAX	$10, $10, $12
	FPMAX	$f18, $11, $f18
	FPMIN	$10, $10, $f10
	.loc	1 195 14
	c_olt_s	$10, $f18
	bc1f	.trax_main.7
	lw	$20, 28($sp)
.trax_main.6:
	j	.trax_main.58
	move	$f20, $16
.trax_main.7:
	.loc	1 74 13
	mul_s	$f24, $23, $fp
	.loc	1 198 20
	LOAD	$11, $f11, 2
	FPINV	$f25, $f24
	.loc	1 199 19
	LOAD	$12, $f11, 5
	.loc	1 198 31
	sub_s	$11, $11, $f16
	.loc	1 199 30
	sub_s	$12, $12, $f16
	.loc	1 198 43
	mul_s	$11, $11, $f25
	.loc	1 199 42
	mul_s	$26, $12, $f25
	FPMIN	$12, $26, $11
	FPMAX	$11, $11, $26
	FPMAX	$12, $12, $f18
	FPMIN	$10, $11, $10
	.loc	1 206 14
	c_olt_s	$10, $12
	bc1f	.trax_main.9
	lw	$20, 28($sp)
.trax_main.8:
	j	.trax_main.58
	move	$f20, $16
.trax_main.9:
	addiu	$f26, $sp, 60
	lw	$20, 28($sp)
	move	$f20, $16
	move	$f28, $f3
	move	$f29, $f3
.trax_main.10:
	sll	$10, $f29, 3
.trax_main.10.d:
	.loc	1 229 33
	addu	$11, $f11, $10
	.loc	1 230 27
	LOAD	$10, $11, 6
	.loc	1 232 21
	bgez	$10, .trax_main.31
	.loc	1 231 27
	LOAD	$f29, $11, 7
.trax_main.11:
	sll	$10, $f29, 3
	.loc	1 172 29
	addu	$f30, $f11, $10
	.loc	1 176 20
	LOAD	$10, $f30, 0
	.loc	1 177 19
	LOAD	$11, $f30, 3
	.loc	1 176 31
	sub_s	$10, $10, $8
	.loc	1 177 30
	sub_s	$11, $11, $8
	.loc	1 176 43
	mul_s	$10, $10, $f21
	.loc	1 177 42
	mul_s	$12, $11, $f21
	FPMIN	$11, $12, $10
	FPMAX	$10, $10, $12
	FPMAX	$f18, $11, $zero
	FPMIN	$10, $10, $f20
	.loc	1 184 14
	c_olt_s	$10, $f18
	bc1f	.trax_main.13
	move	$26, $f3
.trax_main.12:
	j	.trax_main.16
	move	$27, $f3
.trax_main.13:
	.loc	1 187 20
	LOAD	$11, $f30, 1
	.loc	1 188 19
	LOAD	$12, $f30, 4
	.loc	1 187 31
	sub_s	$11, $11, $9
	.loc	1 188 30
	sub_s	$12, $12, $9
	.loc	1 187 43
	mul_s	$11, $11, $f23
	.loc	1 188 42
	mul_s	$26, $12, $f23
	FPMIN	$12, $26, $11
	FPMAX	$26, $11, $26
	FPMAX	$11, $12, $f18
	FPMIN	$f18, $26, $10
	.loc	1 195 14
	c_olt_s	$f18, $11
	bc1f	.trax_main.15
	move	$26, $f3
.trax_main.14:
	j	.trax_main.16
	move	$27, $f3
.trax_main.15:
	.loc	1 198 20
	LOAD	$10, $f30, 2
	.loc	1 199 19
	LOAD	$12, $f30, 5
	.loc	1 198 31
	sub_s	$10, $10, $f16
	.loc	1 199 30
	sub_s	$12, $12, $f16
	.loc	1 198 43
	mul_s	$10, $10, $f25
	.loc	1 199 42
	mul_s	$26, $12, $f25
	FPMIN	$12, $26, $10
	FPMAX	$10, $10, $26
	FPMAX	$26, $12, $11
	FPMIN	$10, $10, $f18
	c_olt_s	$10, $26
	move	$27, $1
	movt	$27, $f3, $fcc0
	movt	$26, $f3, $fcc0
.trax_main.16:
	.loc	1 176 20
	LOAD	$10, $f30, 8
	.loc	1 177 19
	LOAD	$11, $f30, 11
	.loc	1 176 31
	sub_s	$10, $10, $8
	.loc	1 177 30
	sub_s	$11, $11, $8
	.loc	1 176 43
	mul_s	$10, $10, $f21
	.loc	1 177 42
	mul_s	$12, $11, $f21
	FPMIN	$11, $12, $10
	FPMAX	$12, $10, $12
	FPMAX	$10, $11, $zero
	FPMIN	$f18, $12, $f20
	.loc	1 184 14
	c_olt_s	$f18, $10
	bc1f	.trax_main.18
	move	$f5, $f3
.trax_main.17:
	j	.trax_main.21
	move	$f8, $f3
.trax_main.18:
	.loc	1 187 20
	LOAD	$11, $f30, 9
	.loc	1 188 19
	LOAD	$12, $f30, 12
	.loc	1 187 31
	sub_s	$11, $11, $9
	.loc	1 188 30
	sub_s	$12, $12, $9
	.loc	1 187 43
	mul_s	$11, $11, $f23
	.loc	1 188 42
	mul_s	$2, $12, $f23
	FPMIN	$12, $2, $11
	FPMAX	$11, $11, $2
	FPMAX	$10, $12, $10
	FPMIN	$f18, $11, $f18
	.loc	1 195 14
	c_olt_s	$f18, $10
	bc1f	.trax_main.20
	move	$f5, $f3
.trax_main.19:
	j	.trax_main.21
	move	$f8, $f3
.trax_main.20:
	.loc	1 198 20
	LOAD	$11, $f30, 10
	.loc	1 199 19
	LOAD	$12, $f30, 13
	.loc	1 198 31
	sub_s	$11, $11, $f16
	.loc	1 199 30
	sub_s	$12, $12, $f16
	.loc	1 198 43
	mul_s	$11, $11, $f25
	.loc	1 199 42
	mul_s	$2, $12, $f25
	FPMIN	$12, $2, $11
	FPMAX	$11, $11, $2
	FPMAX	$f5, $12, $10
	FPMIN	$10, $11, $f18
	c_olt_s	$10, $f5
	move	$f8, $1
	movt	$f8, $f3, $fcc0
	movt	$f5, $f3, $fcc0
.trax_main.21:
	.loc	1 236 17
	beqz	$27, .trax_main.28
	nop
.trax_main.22:
	.loc	1 236 29
	beqz	$f8, .trax_main.10.d
	sll	$10, $f29, 3
.trax_main.24:
	sll	$11, $f28, 3
	addiu	$10, $f29, 1
	.loc	1 237 31
	c_ole_s	$26, $f5
	bc1f	.trax_main.26
	addu	$11, $f26, $11
.trax_main.25:
	.loc	1 238 27
	sw	$10, 0($11)
	.loc	1 240 28
	j	.trax_main.27
	.loc	1 239 27
	sw	$f5, 4($11)
.trax_main.26:
	.loc	1 242 27
	sw	$f29, 0($11)
	.loc	1 243 27
	sw	$26, 4($11)
	move	$f29, $10
.trax_main.27:
	.loc	1 246 17
	j	.trax_main.10
	addiu	$f28, $f28, 1
.trax_main.28:
	.loc	1 253 17
	beqz	$f8, .trax_main.53
	addiu	$f29, $f29, 1
.trax_main.30:
	.loc	1 254 32
	j	.trax_main.10.d
	sll	$10, $f29, 3
.trax_main.31:
	mul	$f2, $10, $f13
	addu	$f2, $f29, $f2
	.loc	1 259 29
	blez	$10, .trax_main.53
	addiu	$f30, $f2, -11
.trax_main.34:
	.loc	1 46 18
	LOAD	$12, $f29, 0
	.loc	1 47 18
	LOAD	$11, $f29, 1
	.loc	1 48 18
	LOAD	$19, $f29, 2
	.loc	1 46 18
	LOAD	$f2, $f29, 6
	.loc	1 47 18
	LOAD	$f18, $f29, 7
	.loc	1 48 18
	LOAD	$f10, $f29, 8
	.loc	1 46 18
	LOAD	$f8, $f29, 3
	.loc	1 47 18
	LOAD	$f5, $f29, 4
	.loc	1 54 21
	sub_s	$f31, $f18, $11
	.loc	1 55 21
	sub_s	$26, $f10, $19
	.loc	1 53 21
	sub_s	$27, $f2, $12
	.loc	1 48 18
	LOAD	$f18, $f29, 5
	.loc	1 60 21
	mul_s	$f10, $f22, $26
	.loc	1 60 35
	mul_s	$4, $f24, $f31
	.loc	1 61 21
	mul_s	$2, $f24, $27
	.loc	1 61 35
	mul_s	$f12, $21, $26
	.loc	1 53 21
	sub_s	$10, $f8, $12
	.loc	1 60 35
	sub_s	$f2, $f10, $4
	.loc	1 54 21
	sub_s	$f10, $f5, $11
	.loc	1 61 35
	sub_s	$f5, $2, $f12
	.loc	1 62 21
	mul_s	$2, $21, $f31
	.loc	1 62 35
	mul_s	$f12, $f22, $27
	.loc	1 67 19
	mul_s	$4, $10, $f2
	.loc	1 67 33
	mul_s	$f17, $f10, $f5
	.loc	1 55 21
	sub_s	$f18, $f18, $19
	.loc	1 62 35
	sub_s	$f8, $2, $f12
	.loc	1 67 33
	add_s	$f17, $4, $f17
	.loc	1 67 47
	mul_s	$2, $f18, $f8
	add_s	$f12, $f17, $2
	and_m	$f17, $f12, $f9
	.loc	1 12 21
	c_olt_s	$f17, $f7
	bc1t	.trax_main.49
	.loc	1 53 21
	sub_s	$12, $8, $12
.trax_main.36:
	FPINV	$2, $f12
	.loc	1 54 21
	sub_s	$4, $9, $11
	.loc	1 67 19
	mul_s	$f17, $12, $f2
	.loc	1 67 33
	mul_s	$11, $4, $f5
	.loc	1 55 21
	sub_s	$f2, $f16, $19
	.loc	1 67 33
	add_s	$f17, $f17, $11
	.loc	1 67 47
	mul_s	$11, $f2, $f8
	add_s	$f17, $f17, $11
	.loc	1 141 33
	mul_s	$11, $f17, $2
	.loc	1 142 13
	c_olt_s	$11, $zero
	bc1t	.trax_main.49
	.loc	1 142 25
	c_olt_s	$f1, $11
.trax_main.38:
	bc1t	.trax_main.49
	nop
.trax_main.40:
	.loc	1 60 21
	mul_s	$f5, $4, $f18
	.loc	1 60 35
	mul_s	$f8, $f2, $f10
	.loc	1 61 21
	mul_s	$f17, $f2, $10
	.loc	1 61 35
	mul_s	$f18, $12, $f18
	.loc	1 60 35
	sub_s	$f2, $f5, $f8
	.loc	1 61 35
	sub_s	$f5, $f17, $f18
	.loc	1 62 21
	mul_s	$f12, $12, $f10
	.loc	1 62 35
	mul_s	$f17, $4, $10
	.loc	1 67 19
	mul_s	$10, $21, $f2
	.loc	1 67 33
	mul_s	$12, $f22, $f5
	.loc	1 62 35
	sub_s	$f8, $f12, $f17
	.loc	1 67 33
	add_s	$f17, $10, $12
	.loc	1 67 47
	mul_s	$f18, $f24, $f8
	add_s	$f17, $f17, $f18
	.loc	1 145 35
	mul_s	$f17, $f17, $2
	.loc	1 146 13
	c_olt_s	$f17, $zero
	bc1t	.trax_main.49
	.loc	1 146 25
	add_s	$f17, $11, $f17
.trax_main.42:
	.loc	1 146 29
	c_olt_s	$f1, $f17
	bc1t	.trax_main.49
	nop
.trax_main.44:
	.loc	1 67 19
	mul_s	$f12, $27, $f2
	.loc	1 67 33
	mul_s	$f17, $f31, $f5
	.loc	1 67 47
	mul_s	$f18, $26, $f8
	.loc	1 67 33
	add_s	$f12, $f12, $f17
	.loc	1 67 47
	add_s	$f10, $f12, $f18
	.loc	1 148 31
	mul_s	$f10, $f10, $2
	.loc	1 13 15
	c_ole_s	$f10, $f6
	bc1t	.trax_main.49
	.loc	1 149 28
	c_ole_s	$f20, $f10
.trax_main.46:
	bc1t	.trax_main.49
	c_olt_s	$f10, $f20
.trax_main.48:
	FPMIN	$f20, $f10, $f20
	movt	$20, $f29, $fcc0
.trax_main.49:
	.loc	1 259 29
	bne	$f29, $f30, .trax_main.34
	addiu	$f29, $f29, 11
.trax_main.53:
	.loc	1 273 23
	beqz	$f28, .trax_main.58
	sll	$10, $f28, 3
.trax_main.55:
	addu	$10, $f26, $10
	.loc	1 276 23
	lw	$11, -4($10)
	.loc	1 276 31
	c_olt_s	$11, $f20
	bc1f	.trax_main.53
	addiu	$f28, $f28, -1
.trax_main.56:
	.loc	1 279 22
	j	.trax_main.10
	lw	$f29, -8($10)
.trax_main.58:
	.loc	1 336 18
	bgez	$20, .trax_main.60
	lw	$12, 20($sp)
.trax_main.59:
	lw	$4, 12($sp)
	lw	$f5, 8($sp)
	lw	$f10, 16($sp)
	j	.trax_main.101
	lw	$f18, 24($sp)
.trax_main.60:
	.loc	1 46 18
	LOAD	$f18, $20, 0
	.loc	1 47 18
	LOAD	$12, $20, 1
	.loc	1 48 18
	LOAD	$11, $20, 2
	.loc	1 46 18
	LOAD	$10, $20, 3
	.loc	1 47 18
	LOAD	$27, $20, 4
	.loc	1 48 18
	LOAD	$2, $20, 5
	.loc	1 46 18
	LOAD	$26, $20, 6
	.loc	1 47 18
	LOAD	$f2, $20, 7
	.loc	1 48 18
	LOAD	$4, $20, 8
	.loc	1 54 21
	sub_s	$f10, $27, $12
	.loc	1 55 21
	sub_s	$27, $2, $11
	.loc	1 54 21
	sub_s	$12, $f2, $12
	.loc	1 55 21
	sub_s	$11, $4, $11
	.loc	1 53 21
	sub_s	$26, $26, $f18
	sub_s	$f18, $10, $f18
	.loc	1 60 21
	mul_s	$10, $f10, $11
	.loc	1 60 35
	mul_s	$2, $27, $12
	.loc	1 61 21
	mul_s	$27, $27, $26
	.loc	1 61 35
	mul_s	$11, $f18, $11
	.loc	1 60 35
	sub_s	$10, $10, $2
	.loc	1 61 35
	sub_s	$11, $27, $11
	.loc	1 62 21
	mul_s	$12, $f18, $12
	.loc	1 62 35
	mul_s	$27, $f10, $26
	.loc	1 67 19
	mul_s	$26, $10, $10
	.loc	1 67 33
	mul_s	$2, $11, $11
	.loc	1 62 35
	sub_s	$12, $12, $27
	.loc	1 67 33
	add_s	$26, $26, $2
	.loc	1 67 47
	mul_s	$27, $12, $12
	mul_s	$f10, $22, $fp
	add_s	$26, $26, $27
	mul_s	$f18, $23, $fp
	FPINVSQRT	$2, $26
	.loc	1 72 13
	mul_s	$26, $10, $2
	.loc	1 73 13
	mul_s	$27, $11, $2
	.loc	1 67 19
	mul_s	$10, $26, $21
	.loc	1 67 33
	mul_s	$11, $27, $f10
	.loc	1 74 13
	mul_s	$f24, $12, $2
	.loc	1 67 33
	add_s	$10, $10, $11
	.loc	1 67 47
	mul_s	$11, $f24, $f18
	add_s	$10, $10, $11
	.loc	1 341 32
	c_olt_s	$zero, $10
	bc1f	.trax_main.63
	nop
.trax_main.62:
	mul_s	$26, $26, $f19
	mul_s	$27, $27, $f19
	mul_s	$f24, $f24, $f19
.trax_main.63:
	.loc	1 343 29
	mul_s	$10, $f20, $21
	.loc	1 344 29
	mul_s	$11, $f20, $f10
	.loc	1 343 29
	add_s	$f10, $8, $10
	.loc	1 344 29
	add_s	$10, $9, $11
	.loc	1 345 29
	mul_s	$f17, $f20, $f18
	.loc	1 53 21
	sub_s	$f18, $15, $f10
	.loc	1 54 21
	sub_s	$12, $24, $10
	.loc	1 345 29
	add_s	$11, $f16, $f17
	.loc	1 67 19
	mul_s	$4, $f18, $f18
	.loc	1 67 33
	mul_s	$f2, $12, $12
	.loc	1 55 21
	sub_s	$2, $25, $11
	.loc	1 67 33
	add_s	$4, $4, $f2
	.loc	1 67 47
	mul_s	$f2, $2, $2
	add_s	$f2, $4, $f2
	FPINVSQRT	$4, $f2
	.loc	1 347 30
	FPSQRT	$21, $f2
	.loc	1 72 13
	mul_s	$22, $f18, $4
	.loc	1 73 13
	mul_s	$23, $12, $4
	.loc	1 67 19
	mul_s	$12, $26, $22
	.loc	1 67 33
	mul_s	$f2, $27, $23
	.loc	1 74 13
	mul_s	$fp, $2, $4
	.loc	1 67 33
	add_s	$12, $12, $f2
	.loc	1 67 47
	mul_s	$2, $f24, $fp
	add_s	$f20, $12, $2
	.loc	1 352 15
	c_olt_s	$zero, $f20
	bc1t	.trax_main.65.d
	FPINV	$f21, $22
.trax_main.64:
	lw	$4, 12($sp)
	j	.trax_main.100
	move	$f2, $f0
.trax_main.65:
	FPINV	$f21, $22
.trax_main.65.d:
	FPINV	$f22, $23
	FPINV	$f23, $fp
	.loc	1 353 46
	mul_s	$12, $f14, $26
	.loc	1 354 46
	mul_s	$26, $f14, $27
	.loc	1 355 46
	mul_s	$27, $f14, $f24
	.loc	1 353 46
	add_s	$f24, $f10, $12
	.loc	1 354 46
	add_s	$f25, $10, $26
	.loc	1 355 46
	add_s	$f26, $11, $27
	.loc	1 293 11
	sw	$zero, 572($sp)
	move	$f28, $1
.trax_main.66:
	sll	$10, $f28, 2
.trax_main.66.d:
	addu	$26, $f27, $10
	.loc	1 295 26
	lw	$10, -4($26)
	sll	$10, $10, 3
	.loc	1 172 29
	addu	$27, $f11, $10
	.loc	1 176 20
	LOAD	$10, $27, 0
	.loc	1 177 19
	LOAD	$11, $27, 3
	.loc	1 176 31
	sub_s	$10, $10, $f24
	.loc	1 177 30
	sub_s	$11, $11, $f24
	.loc	1 176 43
	mul_s	$10, $10, $f21
	.loc	1 177 42
	mul_s	$12, $11, $f21
	FPMIN	$11, $12, $10
	FPMAX	$12, $10, $12
	FPMAX	$10, $11, $zero
	FPMIN	$f18, $12, $21
	.loc	1 184 14
	c_olt_s	$f18, $10
	bc1t	.trax_main.72
	nop
.trax_main.68:
	.loc	1 187 20
	LOAD	$11, $27, 1
	.loc	1 188 19
	LOAD	$12, $27, 4
	.loc	1 187 31
	sub_s	$11, $11, $f25
	.loc	1 188 30
	sub_s	$12, $12, $f25
	.loc	1 187 43
	mul_s	$11, $11, $f22
	.loc	1 188 42
	mul_s	$2, $12, $f22
	FPMIN	$12, $2, $11
	FPMAX	$11, $11, $2
	FPMAX	$10, $12, $10
	FPMIN	$f18, $11, $f18
	.loc	1 195 14
	c_olt_s	$f18, $10
	bc1t	.trax_main.72
	nop
.trax_main.70:
	.loc	1 198 20
	LOAD	$11, $27, 2
	.loc	1 199 19
	LOAD	$12, $27, 5
	.loc	1 198 31
	sub_s	$11, $11, $f26
	.loc	1 199 30
	sub_s	$12, $12, $f26
	.loc	1 198 43
	mul_s	$11, $11, $f23
	.loc	1 199 42
	mul_s	$2, $12, $f23
	FPMIN	$12, $2, $11
	FPMAX	$11, $11, $2
	FPMAX	$10, $12, $10
	FPMIN	$11, $11, $f18
	.loc	1 206 14
	c_olt_s	$11, $10
	bc1f	.trax_main.73
	nop
.trax_main.72:
	.loc	1 298 57
	j	.trax_main.97
	addiu	$f28, $f28, -1
.trax_main.73:
	.loc	1 300 23
	LOAD	$10, $27, 6
	.loc	1 302 21
	bgez	$10, .trax_main.75
	.loc	1 301 23
	LOAD	$f29, $27, 7
.trax_main.74:
	addiu	$f17, $f29, 1
	.loc	1 303 19
	sw	$f17, -4($26)
	.loc	1 304 19
	sw	$f29, 0($26)
	j	.trax_main.97
	addiu	$f28, $f28, 1
.trax_main.75:
	mul	$11, $10, $f13
	addu	$11, $f29, $11
	.loc	1 307 29
	blez	$10, .trax_main.96
	addiu	$f30, $11, -11
.trax_main.78:
	.loc	1 46 18
	LOAD	$11, $f29, 0
	.loc	1 47 18
	LOAD	$12, $f29, 1
	.loc	1 48 18
	LOAD	$10, $f29, 2
	.loc	1 46 18
	LOAD	$27, $f29, 6
	.loc	1 47 18
	LOAD	$26, $f29, 7
	.loc	1 48 18
	LOAD	$2, $f29, 8
	.loc	1 46 18
	LOAD	$4, $f29, 3
	.loc	1 47 18
	LOAD	$f2, $f29, 4
	.loc	1 54 21
	sub_s	$26, $26, $12
	.loc	1 55 21
	sub_s	$f31, $2, $10
	.loc	1 53 21
	sub_s	$27, $27, $11
	.loc	1 48 18
	LOAD	$2, $f29, 5
	.loc	1 60 21
	mul_s	$f5, $23, $f31
	.loc	1 60 35
	mul_s	$f10, $fp, $26
	.loc	1 61 21
	mul_s	$f8, $fp, $27
	.loc	1 61 35
	mul_s	$f12, $22, $f31
	.loc	1 53 21
	sub_s	$19, $4, $11
	.loc	1 60 35
	sub_s	$4, $f5, $f10
	.loc	1 54 21
	sub_s	$f10, $f2, $12
	.loc	1 61 35
	sub_s	$f2, $f8, $f12
	.loc	1 62 21
	mul_s	$f5, $22, $26
	.loc	1 62 35
	mul_s	$f12, $23, $27
	.loc	1 67 19
	mul_s	$f8, $19, $4
	.loc	1 67 33
	mul_s	$f17, $f10, $f2
	.loc	1 55 21
	sub_s	$f18, $2, $10
	.loc	1 62 35
	sub_s	$f5, $f5, $f12
	.loc	1 67 33
	add_s	$2, $f8, $f17
	.loc	1 67 47
	mul_s	$f8, $f18, $f5
	add_s	$2, $2, $f8
	and_m	$f8, $2, $f9
	.loc	1 12 21
	c_olt_s	$f8, $f7
	bc1t	.trax_main.93
	.loc	1 53 21
	sub_s	$11, $f24, $11
.trax_main.80:
	FPINV	$2, $2
	.loc	1 54 21
	sub_s	$12, $f25, $12
	.loc	1 67 19
	mul_s	$f8, $11, $4
	.loc	1 67 33
	mul_s	$f2, $12, $f2
	.loc	1 55 21
	sub_s	$4, $f26, $10
	.loc	1 67 33
	add_s	$f2, $f8, $f2
	.loc	1 67 47
	mul_s	$f5, $4, $f5
	add_s	$f2, $f2, $f5
	.loc	1 141 33
	mul_s	$10, $f2, $2
	.loc	1 142 13
	c_olt_s	$10, $zero
	bc1t	.trax_main.93
	.loc	1 142 25
	c_olt_s	$f1, $10
.trax_main.82:
	bc1t	.trax_main.93
	nop
.trax_main.84:
	.loc	1 60 21
	mul_s	$f2, $12, $f18
	.loc	1 60 35
	mul_s	$f5, $4, $f10
	.loc	1 61 21
	mul_s	$f8, $4, $19
	.loc	1 61 35
	mul_s	$f12, $11, $f18
	.loc	1 60 35
	sub_s	$4, $f2, $f5
	.loc	1 61 35
	sub_s	$f2, $f8, $f12
	.loc	1 62 21
	mul_s	$11, $11, $f10
	.loc	1 62 35
	mul_s	$12, $12, $19
	.loc	1 67 19
	mul_s	$f5, $22, $4
	.loc	1 67 33
	mul_s	$f8, $23, $f2
	.loc	1 62 35
	sub_s	$11, $11, $12
	.loc	1 67 33
	add_s	$12, $f5, $f8
	.loc	1 67 47
	mul_s	$f5, $fp, $11
	add_s	$12, $12, $f5
	.loc	1 145 35
	mul_s	$12, $12, $2
	.loc	1 146 13
	c_olt_s	$12, $zero
	bc1t	.trax_main.93
	.loc	1 146 25
	add_s	$12, $10, $12
.trax_main.86:
	.loc	1 146 29
	c_olt_s	$f1, $12
	bc1t	.trax_main.93
	nop
.trax_main.88:
	.loc	1 67 19
	mul_s	$10, $27, $4
	.loc	1 67 33
	mul_s	$12, $26, $f2
	.loc	1 67 47
	mul_s	$11, $f31, $11
	.loc	1 67 33
	add_s	$10, $10, $12
	.loc	1 67 47
	add_s	$10, $10, $11
	.loc	1 148 31
	mul_s	$10, $10, $2
	.loc	1 13 15
	c_ole_s	$10, $f6
	bc1t	.trax_main.93
	.loc	1 149 28
	c_ole_s	$21, $10
.trax_main.90:
	bc1t	.trax_main.93
	lw	$4, 12($sp)
.trax_main.92:
	j	.trax_main.100
	move	$f2, $f0
.trax_main.93:
	.loc	1 307 29
	bne	$f29, $f30, .trax_main.78
	addiu	$f29, $f29, 11
.trax_main.96:
	addiu	$f28, $f28, -1
.trax_main.97:
	.loc	1 294 17
	bgtz	$f28, .trax_main.66.d
	sll	$10, $f28, 2
.trax_main.99:
	lw	$4, 12($sp)
	mul_s	$10, $4, $f20
	add_s	$f2, $f0, $10
.trax_main.100:
	.loc	1 360 17
	LOAD	$10, $20, 10
	mul	$10, $10, $7
	lw	$f5, 8($sp)
	.loc	1 361 39
	addu	$10, $f5, $10
	.loc	1 46 18
	LOAD	$11, $10, 4
	.loc	1 47 18
	LOAD	$12, $10, 5
	.loc	1 48 18
	LOAD	$10, $10, 6
	.loc	1 362 23
	mul_s	$f10, $11, $f2
	.loc	1 363 23
	mul_s	$12, $12, $f2
	.loc	1 364 23
	mul_s	$f18, $10, $f2
.trax_main.101:
	.loc	1 85 13
	c_olt_s	$f10, $zero
	bc1f	.trax_main.103
	lw	$10, 4($sp)
.trax_main.102:
	j	.trax_main.104
	move	$26, $f3
.trax_main.103:
	FPMIN	$26, $f1, $f10
	lw	$10, 4($sp)
.trax_main.104:
	mul	$11, $f4, $10
	lw	$f10, 0($sp)
	.loc	1 369 37
	addu	$11, $f10, $11
	.loc	1 85 13
	c_olt_s	$12, $zero
	bc1f	.trax_main.106
	.loc	1 370 33
	STORE	$11, $26, 0
.trax_main.105:
	.loc	1 85 13
	j	.trax_main.107
	move	$12, $f3
.trax_main.106:
	FPMIN	$12, $f1, $12
.trax_main.107:
	.loc	1 371 33
	STORE	$11, $12, 1
	.loc	1 85 13
	c_olt_s	$f18, $zero
	bc1t	.trax_main.110
	move	$12, $f3
.trax_main.109:
	FPMIN	$12, $f1, $f18
.trax_main.110:
	.loc	1 372 33
	STORE	$11, $12, 2
	.loc	1 384 77
	ATOMIC_INC	$f4, $zero
	.loc	1 384 49
	slt	$26, $f4, $6
	beqz	$26, .trax_main.113
	nop
.trax_main.111:
	sw	$f10, 0($sp)
	sw	$10, 4($sp)
	sw	$f5, 8($sp)
	j	.trax_main.3
	sw	$4, 12($sp)
.trax_main.113:
	jr	$ra
	addiu	$sp, $sp, 832
.TRaX_INIT:
