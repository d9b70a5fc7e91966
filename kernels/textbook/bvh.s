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
	addiu	$sp, $sp, -840
	LOAD	$12, $zero, 10
	LOAD	$11, $zero, 12
	LOAD	$10, $zero, 11
	.loc	1 294 17
	LOADIMM	$27, 1
	.loc	1 46 18
	LOAD	$8, $12, 0
	.loc	1 47 18
	LOAD	$9, $12, 1
	.loc	1 48 18
	LOAD	$f15, $12, 2
	.loc	1 46 18
	LOAD	$13, $12, 12
	sw	$13, 56($sp)
	.loc	1 47 18
	LOAD	$f16, $12, 13
	.loc	1 48 18
	LOAD	$f10, $12, 14
	sw	$f10, 36($sp)
	.loc	1 46 18
	LOAD	$13, $12, 15
	sw	$13, 60($sp)
	.loc	1 47 18
	LOAD	$13, $12, 16
	sw	$13, 44($sp)
	.loc	1 48 18
	LOAD	$f13, $12, 17
	.loc	1 46 18
	LOAD	$14, $12, 18
	sw	$14, 48($sp)
	.loc	1 47 18
	LOAD	$15, $12, 19
	sw	$15, 40($sp)
	.loc	1 48 18
	LOAD	$f12, $12, 20
	.loc	1 46 18
	LOAD	$24, $11, 0
	sw	$24, 16($sp)
	.loc	1 47 18
	LOAD	$6, $11, 1
	sw	$6, 12($sp)
	.loc	1 48 18
	LOAD	$14, $11, 2
	sw	$14, 8($sp)
	.loc	1 46 18
	LOAD	$1, $10, 0
	sw	$1, 20($sp)
	.loc	1 47 18
	LOAD	$2, $10, 1
	sw	$2, 24($sp)
	.loc	1 48 18
	LOAD	$18, $10, 2
	sw	$18, 28($sp)
	.loc	1 384 26
	ATOMIC_INC	$f6, $zero
	LOAD	$3, $zero, 1
	LOAD	$4, $zero, 4
	LOAD	$f9, $zero, 8
	LOAD	$24, $zero, 2
	sw	$24, 64($sp)
	LOAD	$15, $zero, 5
	sw	$15, 52($sp)
	LOAD	$f14, $zero, 9
	LOAD	$f7, $zero, 7
	sw	$f7, 0($sp)
	.loc	1 384 49
	mul	$7, $3, $4
	LOADIMM	$f3, 1065353216
	.loc	1 85 13
	LOADIMM	$f5, 0
	LOADIMM	$f10, 3
	LOADIMM	$f7, 25
	sw	$f7, 4($sp)
	LOADIMM	$f0, 1045220557
	LOADIMM	$f1, 1061997773
	.loc	1 13 15
	LOADIMM	$f2, 953267991
	.loc	1 12 21
	LOADIMM	$f8, 841731191
	LOADIMM	$f11, 2147483647
	.loc	1 355 46
	LOADIMM	$f17, 1008981770
	LOADIMM	$f18, -1082130432
	.loc	1 226 49
	LOADIMM	$f19, 1900671690
	LOADIMM	$16, 1073741824
	LOADIMM	$17, 1056964608
	.loc	1 222 15
	negu	$f7, $27
	sw	$f7, 32($sp)
	.loc	1 384 49
	slt	$10, $f6, $7
	beqz	$10, .trax_main.113
	addiu	$f24, $sp, 580
.trax_main.3:
	.loc	1 385 23
	div	$zero, $f6, $3
	.loc	1 176 20
	LOAD	$11, $f9, 0
	.loc	1 177 19
	LOAD	$10, $f9, 3
	.loc	1 385 23
	mfhi	$12
	.loc	1 115 24
	cvt_s_w	$12, $12
	.loc	1 386 23
	mflo	$13
	add_s	$12, $12, $17
	.loc	1 116 24
	cvt_s_w	$13, $13
	mul_s	$12, $12, $16
	add_s	$13, $13, $17
	lw	$24, 64($sp)
	.loc	1 115 43
	mul_s	$12, $12, $24
	mul_s	$13, $13, $16
	sub_s	$12, $12, $f3
	lw	$15, 52($sp)
	.loc	1 116 43
	mul_s	$14, $13, $15
	lw	$15, 60($sp)
	.loc	1 118 33
	mul_s	$13, $12, $15
	sub_s	$f4, $14, $f3
	lw	$1, 44($sp)
	.loc	1 119 33
	mul_s	$15, $12, $1
	lw	$24, 56($sp)
	.loc	1 118 33
	add_s	$13, $24, $13
	lw	$6, 48($sp)
	.loc	1 118 51
	mul_s	$14, $f4, $6
	.loc	1 119 33
	add_s	$25, $f16, $15
	lw	$f7, 40($sp)
	.loc	1 119 51
	mul_s	$15, $f4, $f7
	.loc	1 120 33
	mul_s	$24, $12, $f13
	.loc	1 118 51
	add_s	$12, $13, $14
	.loc	1 119 51
	add_s	$21, $25, $15
	lw	$14, 36($sp)
	.loc	1 120 33
	add_s	$13, $14, $24
	.loc	1 120 51
	mul_s	$15, $f4, $f12
	.loc	1 67 19
	mul_s	$14, $12, $12
	.loc	1 67 33
	mul_s	$24, $21, $21
	.loc	1 120 51
	add_s	$22, $13, $15
	.loc	1 67 33
	add_s	$13, $14, $24
	.loc	1 67 47
	mul_s	$14, $22, $22
	.loc	1 176 31
	sub_s	$11, $11, $8
	.loc	1 67 47
	add_s	$13, $13, $14
	.loc	1 177 30
	sub_s	$10, $10, $8
	FPINVSQRT	$23, $13
	.loc	1 72 13
	mul_s	$20, $12, $23
	FPINV	$f20, $20
	.loc	1 176 43
	mul_s	$11, $11, $f20
	.loc	1 177 42
	mul_s	$12, $10, $f20
	FPMIN	$10, $12, $11
	FPMAX	$11, $11, $12
	FPMAX	$10, $10, $zero
	FPMIN	$11, $11, $f19
	.loc	1 184 14
	c_olt_s	$11, $10
	bc1f	.trax_main.5
	lw	$19, 32($sp)
.trax_main.4:
	j	.trax_main.58
	move	$fp, $f19
.trax_main.5:
	.loc	1 73 13
	mul_s	$f21, $21, $23
	.loc	1 187 20
	LOAD	$12, $f9, 1
	FPINV	$f22, $f21
	.loc	1 188 19
	LOAD	$13, $f9, 4
	.loc	1 187 31
	sub_s	$12, $12, $9
	.loc	1 188 30
	sub_s	$13, $13, $9
	.loc	1 187 43
	mul_s	$12, $12, $f22
	.loc	1 188 42
	mul_s	$14, $13, $f22
	FPMIN	$13, $14, $12
	FPMAX	$12, $12, $14
	FPMAX	$10, $13, $10
	FPMIN	$11, $12, $11
	.loc	1 195 14
	c_olt_s	$11, $10
	bc1f	.trax_main.7
	lw	$19, 32($sp)
.trax_main.6:
	j	.trax_main.58
	move	$fp, $f19
.trax_main.7:
	.loc	1 74 13
	mul_s	$f23, $22, $23
	.loc	1 198 20
	LOAD	$12, $f9, 2
	FPINV	$f25, $f23
	.loc	1 199 19
	LOAD	$13, $f9, 5
	.loc	1 198 31
	sub_s	$12, $12, $f15
	.loc	1 199 30
	sub_s	$13, $13, $f15
	.loc	1 198 43
	mul_s	$12, $12, $f25
	.loc	1 199 42
	mul_s	$14, $13, $f25
	FPMIN	$13, $14, $12
	FPMAX	$12, $12, $14
	FPMAX	$10, $13, $10
	FPMIN	$11, $12, $11
	.loc	1 206 14
	c_olt_s	$11, $10
	bc1f	.trax_main.9
	lw	$19, 32($sp)
.trax_main.8:
	j	.trax_main.58
	move	$fp, $f19
.trax_main.9:
	addiu	$f26, $sp, 68
	lw	$19, 32($sp)
	move	$fp, $f19
	move	$f27, $f5
	move	$f28, $f5
.trax_main.10:
	sll	$10, $f28, 3
.trax_main.10.d:
	.loc	1 229 33
	addu	$10, $f9, $10
	.loc	1 230 27
	LOAD	$f29, $10, 6
	.loc	1 232 21
	bgez	$f29, .trax_main.31
	.loc	1 231 27
	LOAD	$f28, $10, 7
.trax_main.11:
	sll	$10, $f28, 3
	.loc	1 172 29
	addu	$f29, $f9, $10
	.loc	1 176 20
	LOAD	$10, $f29, 0
	.loc	1 177 19
	LOAD	$11, $f29, 3
	.loc	1 176 31
	sub_s	$10, $10, $8
	.loc	1 177 30
	sub_s	$11, $11, $8
	.loc	1 176 43
	mul_s	$10, $10, $f20
	.loc	1 177 42
	mul_s	$12, $11, $f20
	FPMIN	$11, $12, $10
	FPMAX	$12, $10, $12
	FPMAX	$10, $11, $zero
	FPMIN	$11, $12, $fp
	.loc	1 184 14
	c_olt_s	$11, $10
	bc1f	.trax_main.13
	move	$26, $f5
.trax_main.12:
	j	.trax_main.16
	move	$1, $f5
.trax_main.13:
	.loc	1 187 20
	LOAD	$12, $f29, 1
	.loc	1 188 19
	LOAD	$13, $f29, 4
	.loc	1 187 31
	sub_s	$12, $12, $9
	.loc	1 188 30
	sub_s	$13, $13, $9
	.loc	1 187 43
	mul_s	$12, $12, $f22
	.loc	1 188 42
	mul_s	$14, $13, $f22
	FPMIN	$13, $14, $12
	FPMAX	$12, $12, $14
	FPMAX	$10, $13, $10
	FPMIN	$11, $12, $11
	.loc	1 195 14
	c_olt_s	$11, $10
	bc1f	.trax_main.15
	move	$26, $f5
.trax_main.14:
	j	.trax_main.16
	move	$1, $f5
.trax_main.15:
	.loc	1 198 20
	LOAD	$12, $f29, 2
	.loc	1 199 19
	LOAD	$13, $f29, 5
	.loc	1 198 31
	sub_s	$12, $12, $f15
	.loc	1 199 30
	sub_s	$13, $13, $f15
	.loc	1 198 43
	mul_s	$12, $12, $f25
	.loc	1 199 42
	mul_s	$14, $13, $f25
	FPMIN	$13, $14, $12
	FPMAX	$12, $12, $14
	FPMAX	$26, $13, $10
	FPMIN	$10, $12, $11
	c_olt_s	$10, $26
	move	$1, $27
	movt	$1, $f5, $fcc0
	movt	$26, $f5, $fcc0
.trax_main.16:
	.loc	1 176 20
	LOAD	$10, $f29, 8
	.loc	1 177 19
	LOAD	$11, $f29, 11
	.loc	1 176 31
	sub_s	$10, $10, $8
	.loc	1 177 30
	sub_s	$11, $11, $8
	.loc	1 176 43
	mul_s	$10, $10, $f20
	.loc	1 177 42
	mul_s	$12, $11, $f20
	FPMIN	$11, $12, $10
	FPMAX	$12, $10, $12
	FPMAX	$10, $11, $zero
	FPMIN	$11, $12, $fp
	.loc	1 184 14
	c_olt_s	$11, $10
	bc1f	.trax_main.18
	move	$f4, $f5
.trax_main.17:
	j	.trax_main.21
	move	$10, $f5
.trax_main.18:
	.loc	1 187 20
	LOAD	$12, $f29, 9
	.loc	1 188 19
	LOAD	$13, $f29, 12
	.loc	1 187 31
	sub_s	$12, $12, $9
	.loc	1 188 30
	sub_s	$13, $13, $9
	.loc	1 187 43
	mul_s	$12, $12, $f22
	.loc	1 188 42
	mul_s	$14, $13, $f22
	FPMIN	$13, $14, $12
	FPMAX	$12, $12, $14
	FPMAX	$10, $13, $10
	FPMIN	$11, $12, $11
	.loc	1 195 14
	c_olt_s	$11, $10
	bc1f	.trax_main.20
	move	$f4, $f5
.trax_main.19:
	j	.trax_main.21
	move	$10, $f5
.trax_main.20:
	.loc	1 198 20
	LOAD	$12, $f29, 10
	.loc	1 199 19
	LOAD	$13, $f29, 13
	.loc	1 198 31
	sub_s	$12, $12, $f15
	.loc	1 199 30
	sub_s	$13, $13, $f15
	.loc	1 198 43
	mul_s	$12, $12, $f25
	.loc	1 199 42
	mul_s	$14, $13, $f25
	FPMIN	$13, $14, $12
	FPMAX	$12, $12, $14
	FPMAX	$f4, $13, $10
	FPMIN	$10, $12, $11
	c_olt_s	$10, $f4
	move	$10, $27
	movt	$10, $f5, $fcc0
	movt	$f4, $f5, $fcc0
.trax_main.21:
	.loc	1 236 17
	beqz	$1, .trax_main.28
	nop
.trax_main.22:
	.loc	1 236 29
	beqz	$10, .trax_main.10.d
	sll	$10, $f28, 3
.trax_main.24:
	sll	$11, $f27, 3
	addiu	$10, $f28, 1
	.loc	1 237 31
	c_ole_s	$26, $f4
	bc1f	.trax_main.26
	addu	$11, $f26, $11
.trax_main.25:
	.loc	1 238 27
	sw	$10, 0($11)
	.loc	1 240 28
	j	.trax_main.27
	.loc	1 239 27
	sw	$f4, 4($11)
.trax_main.26:
	.loc	1 242 27
	sw	$f28, 0($11)
	.loc	1 243 27
	sw	$26, 4($11)
	move	$f28, $10
.trax_main.27:
	.loc	1 246 17
	j	.trax_main.10
	addiu	$f27, $f27, 1
.trax_main.28:
	.loc	1 253 17
	beqz	$10, .trax_main.53
	addiu	$f28, $f28, 1
.trax_main.30:
	.loc	1 254 32
	j	.trax_main.10.d
	sll	$10, $f28, 3
.trax_main.31:
	.loc	1 259 29
	blez	$f29, .trax_main.53
	nop
.trax_main.32:
	move	$f30, $f5
.trax_main.34:
	.loc	1 46 18
	LOAD	$11, $f28, 0
	.loc	1 47 18
	LOAD	$12, $f28, 1
	.loc	1 48 18
	LOAD	$18, $f28, 2
	.loc	1 46 18
	LOAD	$4, $f28, 6
	.loc	1 47 18
	LOAD	$14, $f28, 7
	.loc	1 48 18
	LOAD	$13, $f28, 8
	.loc	1 46 18
	LOAD	$10, $f28, 3
	.loc	1 47 18
	LOAD	$f4, $f28, 4
	.loc	1 54 21
	sub_s	$f31, $14, $12
	.loc	1 55 21
	sub_s	$26, $13, $18
	.loc	1 53 21
	sub_s	$1, $4, $11
	.loc	1 48 18
	LOAD	$25, $f28, 5
	.loc	1 60 21
	mul_s	$13, $f21, $26
	.loc	1 60 35
	mul_s	$14, $f23, $f31
	.loc	1 61 21
	mul_s	$2, $f23, $1
	.loc	1 61 35
	mul_s	$4, $20, $26
	.loc	1 53 21
	sub_s	$10, $10, $11
	.loc	1 60 35
	sub_s	$14, $13, $14
	.loc	1 54 21
	sub_s	$13, $f4, $12
	.loc	1 61 35
	sub_s	$5, $2, $4
	.loc	1 62 21
	mul_s	$2, $20, $f31
	.loc	1 62 35
	mul_s	$f4, $f21, $1
	.loc	1 67 19
	mul_s	$4, $10, $14
	.loc	1 67 33
	mul_s	$15, $13, $5
	.loc	1 55 21
	sub_s	$25, $25, $18
	.loc	1 62 35
	sub_s	$f4, $2, $f4
	.loc	1 67 33
	add_s	$15, $4, $15
	.loc	1 67 47
	mul_s	$24, $25, $f4
	add_s	$15, $15, $24
	and_m	$24, $15, $f11
	.loc	1 12 21
	c_olt_s	$24, $f8
	bc1t	.trax_main.49
	.loc	1 53 21
	sub_s	$4, $8, $11
.trax_main.36:
	FPINV	$2, $15
	.loc	1 54 21
	sub_s	$12, $9, $12
	.loc	1 67 19
	mul_s	$11, $4, $14
	.loc	1 67 33
	mul_s	$15, $12, $5
	.loc	1 55 21
	sub_s	$14, $f15, $18
	.loc	1 67 33
	add_s	$11, $11, $15
	.loc	1 67 47
	mul_s	$15, $14, $f4
	add_s	$11, $11, $15
	.loc	1 141 33
	mul_s	$11, $11, $2
	.loc	1 142 13
	c_olt_s	$11, $zero
	bc1t	.trax_main.49
	.loc	1 142 25
	c_olt_s	$f3, $11
.trax_main.38:
	bc1t	.trax_main.49
	nop
.trax_main.40:
	.loc	1 60 21
	mul_s	$5, $12, $25
	.loc	1 60 35
	mul_s	$15, $14, $13
	.loc	1 61 21
	mul_s	$14, $14, $10
	.loc	1 61 35
	mul_s	$24, $4, $25
	.loc	1 60 35
	sub_s	$5, $5, $15
	.loc	1 61 35
	sub_s	$14, $14, $24
	.loc	1 62 21
	mul_s	$13, $4, $13
	.loc	1 62 35
	mul_s	$12, $12, $10
	.loc	1 67 19
	mul_s	$10, $20, $5
	.loc	1 67 33
	mul_s	$15, $f21, $14
	.loc	1 62 35
	sub_s	$f4, $13, $12
	.loc	1 67 33
	add_s	$10, $10, $15
	.loc	1 67 47
	mul_s	$12, $f23, $f4
	add_s	$10, $10, $12
	.loc	1 145 35
	mul_s	$10, $10, $2
	.loc	1 146 13
	c_olt_s	$10, $zero
	bc1t	.trax_main.49
	.loc	1 146 25
	add_s	$10, $11, $10
.trax_main.42:
	.loc	1 146 29
	c_olt_s	$f3, $10
	bc1t	.trax_main.49
	nop
.trax_main.44:
	.loc	1 67 19
	mul_s	$10, $1, $5
	.loc	1 67 33
	mul_s	$11, $f31, $14
	.loc	1 67 47
	mul_s	$f7, $26, $f4
	.loc	1 67 33
	add_s	$10, $10, $11
	.loc	1 67 47
	add_s	$f7, $10, $f7
	.loc	1 148 31
	mul_s	$10, $f7, $2
	.loc	1 13 15
	c_ole_s	$10, $f2
	bc1t	.trax_main.49
	.loc	1 149 28
	c_ole_s	$fp, $10
.trax_main.46:
	bc1t	.trax_main.49
	c_olt_s	$10, $fp
.trax_main.48:
	FPMIN	$fp, $10, $fp
	movt	$19, $f28, $fcc0
.trax_main.49:
	addiu	$f30, $f30, 1
	.loc	1 259 29
	bne	$f30, $f29, .trax_main.34
	addiu	$f28, $f28, 11
.trax_main.53:
	.loc	1 273 23
	beqz	$f27, .trax_main.58
	sll	$10, $f27, 3
.trax_main.55:
	addu	$10, $f26, $10
	.loc	1 276 23
	lw	$11, -4($10)
	.loc	1 276 31
	c_olt_s	$11, $fp
	bc1f	.trax_main.53
	addiu	$f27, $f27, -1
.trax_main.56:
	.loc	1 279 22
	j	.trax_main.10
	lw	$f28, -8($10)
.trax_main.58:
	.loc	1 336 18
	bgez	$19, .trax_main.60
	lw	$10, 28($sp)
.trax_main.59:
	lw	$11, 20($sp)
	lw	$13, 24($sp)
	lw	$14, 4($sp)
	lw	$24, 16($sp)
	lw	$25, 8($sp)
	j	.trax_main.101
	lw	$6, 12($sp)
.trax_main.60:
	.loc	1 46 18
	LOAD	$10, $19, 0
	.loc	1 47 18
	LOAD	$14, $19, 1
	.loc	1 48 18
	LOAD	$13, $19, 2
	.loc	1 46 18
	LOAD	$12, $19, 3
	.loc	1 47 18
	LOAD	$11, $19, 4
	.loc	1 48 18
	LOAD	$26, $19, 5
	.loc	1 46 18
	LOAD	$25, $19, 6
	.loc	1 47 18
	LOAD	$2, $19, 7
	.loc	1 48 18
	LOAD	$1, $19, 8
	.loc	1 54 21
	sub_s	$11, $11, $14
	.loc	1 55 21
	sub_s	$26, $26, $13
	.loc	1 54 21
	sub_s	$14, $2, $14
	.loc	1 55 21
	sub_s	$13, $1, $13
	.loc	1 53 21
	sub_s	$25, $25, $10
	sub_s	$10, $12, $10
	.loc	1 60 21
	mul_s	$12, $11, $13
	.loc	1 60 35
	mul_s	$15, $26, $14
	.loc	1 61 21
	mul_s	$24, $26, $25
	.loc	1 61 35
	mul_s	$13, $10, $13
	.loc	1 60 35
	sub_s	$12, $12, $15
	.loc	1 61 35
	sub_s	$13, $24, $13
	.loc	1 62 21
	mul_s	$10, $10, $14
	.loc	1 62 35
	mul_s	$14, $11, $25
	.loc	1 67 19
	mul_s	$11, $12, $12
	.loc	1 67 33
	mul_s	$15, $13, $13
	.loc	1 62 35
	sub_s	$14, $10, $14
	.loc	1 67 33
	add_s	$11, $11, $15
	.loc	1 67 47
	mul_s	$15, $14, $14
	mul_s	$10, $21, $23
	add_s	$15, $11, $15
	mul_s	$11, $22, $23
	FPINVSQRT	$25, $15
	.loc	1 72 13
	mul_s	$1, $12, $25
	.loc	1 73 13
	mul_s	$26, $13, $25
	.loc	1 67 19
	mul_s	$12, $1, $20
	.loc	1 67 33
	mul_s	$13, $26, $10
	.loc	1 74 13
	mul_s	$f23, $14, $25
	.loc	1 67 33
	add_s	$12, $12, $13
	.loc	1 67 47
	mul_s	$13, $f23, $11
	add_s	$12, $12, $13
	.loc	1 341 32
	c_olt_s	$zero, $12
	bc1f	.trax_main.63
	nop
.trax_main.62:
	mul_s	$1, $1, $f18
	mul_s	$26, $26, $f18
	mul_s	$f23, $f23, $f18
.trax_main.63:
	.loc	1 343 29
	mul_s	$12, $fp, $20
	.loc	1 344 29
	mul_s	$10, $fp, $10
	.loc	1 343 29
	add_s	$2, $8, $12
	.loc	1 344 29
	add_s	$10, $9, $10
	.loc	1 345 29
	mul_s	$11, $fp, $11
	lw	$24, 16($sp)
	.loc	1 53 21
	sub_s	$12, $24, $2
	lw	$6, 12($sp)
	.loc	1 54 21
	sub_s	$13, $6, $10
	.loc	1 345 29
	add_s	$11, $f15, $11
	.loc	1 67 19
	mul_s	$15, $12, $12
	.loc	1 67 33
	mul_s	$4, $13, $13
	lw	$25, 8($sp)
	.loc	1 55 21
	sub_s	$14, $25, $11
	.loc	1 67 33
	add_s	$15, $15, $4
	.loc	1 67 47
	mul_s	$4, $14, $14
	add_s	$15, $15, $4
	FPINVSQRT	$4, $15
	.loc	1 347 30
	FPSQRT	$20, $15
	.loc	1 72 13
	mul_s	$21, $12, $4
	.loc	1 73 13
	mul_s	$22, $13, $4
	.loc	1 67 19
	mul_s	$12, $1, $21
	.loc	1 67 33
	mul_s	$13, $26, $22
	.loc	1 74 13
	mul_s	$23, $14, $4
	.loc	1 67 33
	add_s	$12, $12, $13
	.loc	1 67 47
	mul_s	$13, $f23, $23
	add_s	$fp, $12, $13
	.loc	1 352 15
	c_olt_s	$zero, $fp
	bc1f	.trax_main.100
	move	$f4, $f0
.trax_main.65:
	FPINV	$f20, $21
	FPINV	$f21, $22
	FPINV	$f22, $23
	.loc	1 353 46
	mul_s	$12, $f17, $1
	.loc	1 354 46
	mul_s	$13, $f17, $26
	.loc	1 355 46
	mul_s	$14, $f17, $f23
	.loc	1 353 46
	add_s	$f23, $2, $12
	.loc	1 354 46
	add_s	$f25, $10, $13
	.loc	1 355 46
	add_s	$f26, $11, $14
	.loc	1 293 11
	sw	$zero, 580($sp)
	move	$f27, $27
.trax_main.66:
	sll	$10, $f27, 2
.trax_main.66.d:
	addu	$26, $f24, $10
	.loc	1 295 26
	lw	$10, -4($26)
	sll	$10, $10, 3
	.loc	1 172 29
	addu	$1, $f9, $10
	.loc	1 176 20
	LOAD	$10, $1, 0
	.loc	1 177 19
	LOAD	$11, $1, 3
	.loc	1 176 31
	sub_s	$10, $10, $f23
	.loc	1 177 30
	sub_s	$11, $11, $f23
	.loc	1 176 43
	mul_s	$10, $10, $f20
	.loc	1 177 42
	mul_s	$12, $11, $f20
	FPMIN	$11, $12, $10
	FPMAX	$12, $10, $12
	FPMAX	$10, $11, $zero
	FPMIN	$11, $12, $20
	.loc	1 184 14
	c_olt_s	$11, $10
	bc1t	.trax_main.72
	nop
.trax_main.68:
	.loc	1 187 20
	LOAD	$12, $1, 1
	.loc	1 188 19
	LOAD	$13, $1, 4
	.loc	1 187 31
	sub_s	$12, $12, $f25
	.loc	1 188 30
	sub_s	$13, $13, $f25
	.loc	1 187 43
	mul_s	$12, $12, $f21
	.loc	1 188 42
	mul_s	$14, $13, $f21
	FPMIN	$13, $14, $12
	FPMAX	$12, $12, $14
	FPMAX	$10, $13, $10
	FPMIN	$11, $12, $11
	.loc	1 195 14
	c_olt_s	$11, $10
	bc1t	.trax_main.72
	nop
.trax_main.70:
	.loc	1 198 20
	LOAD	$12, $1, 2
	.loc	1 199 19
	LOAD	$13, $1, 5
	.loc	1 198 31
	sub_s	$12, $12, $f26
	.loc	1 199 30
	sub_s	$13, $13, $f26
	.loc	1 198 43
	mul_s	$12, $12, $f22
	.loc	1 199 42
	mul_s	$14, $13, $f22
	FPMIN	$13, $14, $12
	FPMAX	$12, $12, $14
	FPMAX	$10, $13, $10
	FPMIN	$11, $12, $11
	.loc	1 206 14
	c_olt_s	$11, $10
	bc1f	.trax_main.73
	nop
.trax_main.72:
	.loc	1 298 57
	j	.trax_main.97
	addiu	$f27, $f27, -1
.trax_main.73:
	.loc	1 300 23
	LOAD	$f29, $1, 6
	.loc	1 302 21
	bgez	$f29, .trax_main.75
	.loc	1 301 23
	LOAD	$f28, $1, 7
.trax_main.74:
	addiu	$10, $f28, 1
	.loc	1 303 19
	sw	$10, -4($26)
	.loc	1 304 19
	sw	$f28, 0($26)
	j	.trax_main.97
	addiu	$f27, $f27, 1
.trax_main.75:
	.loc	1 307 29
	blez	$f29, .trax_main.96
	nop
.trax_main.76:
	move	$f30, $f5
.trax_main.78:
	.loc	1 46 18
	LOAD	$11, $f28, 0
	.loc	1 47 18
	LOAD	$12, $f28, 1
	.loc	1 48 18
	LOAD	$10, $f28, 2
	.loc	1 46 18
	LOAD	$14, $f28, 6
	.loc	1 47 18
	LOAD	$26, $f28, 7
	.loc	1 48 18
	LOAD	$1, $f28, 8
	.loc	1 46 18
	LOAD	$2, $f28, 3
	.loc	1 47 18
	LOAD	$13, $f28, 4
	.loc	1 54 21
	sub_s	$26, $26, $12
	.loc	1 55 21
	sub_s	$f31, $1, $10
	.loc	1 53 21
	sub_s	$1, $14, $11
	.loc	1 48 18
	LOAD	$14, $f28, 5
	.loc	1 60 21
	mul_s	$4, $22, $f31
	.loc	1 60 35
	mul_s	$f4, $23, $26
	.loc	1 61 21
	mul_s	$5, $23, $1
	.loc	1 61 35
	mul_s	$15, $21, $f31
	.loc	1 53 21
	sub_s	$18, $2, $11
	.loc	1 60 35
	sub_s	$4, $4, $f4
	.loc	1 54 21
	sub_s	$13, $13, $12
	.loc	1 61 35
	sub_s	$5, $5, $15
	.loc	1 62 21
	mul_s	$2, $21, $26
	.loc	1 62 35
	mul_s	$f4, $22, $1
	.loc	1 67 19
	mul_s	$15, $18, $4
	.loc	1 67 33
	mul_s	$f7, $13, $5
	.loc	1 55 21
	sub_s	$14, $14, $10
	.loc	1 62 35
	sub_s	$f4, $2, $f4
	.loc	1 67 33
	add_s	$15, $15, $f7
	.loc	1 67 47
	mul_s	$2, $14, $f4
	add_s	$15, $15, $2
	and_m	$2, $15, $f11
	.loc	1 12 21
	c_olt_s	$2, $f8
	bc1t	.trax_main.93
	.loc	1 53 21
	sub_s	$11, $f23, $11
.trax_main.80:
	FPINV	$2, $15
	.loc	1 54 21
	sub_s	$12, $f25, $12
	.loc	1 67 19
	mul_s	$15, $11, $4
	.loc	1 67 33
	mul_s	$5, $12, $5
	.loc	1 55 21
	sub_s	$4, $f26, $10
	.loc	1 67 33
	add_s	$10, $15, $5
	.loc	1 67 47
	mul_s	$15, $4, $f4
	add_s	$10, $10, $15
	.loc	1 141 33
	mul_s	$10, $10, $2
	.loc	1 142 13
	c_olt_s	$10, $zero
	bc1t	.trax_main.93
	.loc	1 142 25
	c_olt_s	$f3, $10
.trax_main.82:
	bc1t	.trax_main.93
	nop
.trax_main.84:
	.loc	1 60 21
	mul_s	$15, $12, $14
	.loc	1 60 35
	mul_s	$5, $4, $13
	.loc	1 61 21
	mul_s	$4, $4, $18
	.loc	1 61 35
	mul_s	$f4, $11, $14
	.loc	1 60 35
	sub_s	$14, $15, $5
	.loc	1 61 35
	sub_s	$4, $4, $f4
	.loc	1 62 21
	mul_s	$11, $11, $13
	.loc	1 62 35
	mul_s	$13, $12, $18
	.loc	1 67 19
	mul_s	$12, $21, $14
	.loc	1 67 33
	mul_s	$15, $22, $4
	.loc	1 62 35
	sub_s	$11, $11, $13
	.loc	1 67 33
	add_s	$12, $12, $15
	.loc	1 67 47
	mul_s	$13, $23, $11
	add_s	$12, $12, $13
	.loc	1 145 35
	mul_s	$12, $12, $2
	.loc	1 146 13
	c_olt_s	$12, $zero
	bc1t	.trax_main.93
	.loc	1 146 25
	add_s	$10, $10, $12
.trax_main.86:
	.loc	1 146 29
	c_olt_s	$f3, $10
	bc1t	.trax_main.93
	nop
.trax_main.88:
	.loc	1 67 19
	mul_s	$10, $1, $14
	.loc	1 67 33
	mul_s	$12, $26, $4
	.loc	1 67 47
	mul_s	$11, $f31, $11
	.loc	1 67 33
	add_s	$10, $10, $12
	.loc	1 67 47
	add_s	$10, $10, $11
	.loc	1 148 31
	mul_s	$10, $10, $2
	.loc	1 13 15
	c_ole_s	$10, $f2
	bc1t	.trax_main.93
	.loc	1 149 28
	c_ole_s	$20, $10
.trax_main.90:
	bc1f	.trax_main.100
	move	$f4, $f0
.trax_main.93:
	addiu	$f30, $f30, 1
	.loc	1 307 29
	bne	$f30, $f29, .trax_main.78
	addiu	$f28, $f28, 11
.trax_main.96:
	addiu	$f27, $f27, -1
.trax_main.97:
	.loc	1 294 17
	bgtz	$f27, .trax_main.66.d
	sll	$10, $f27, 2
.trax_main.99:
	mul_s	$10, $f1, $fp
	add_s	$f4, $f0, $10
.trax_main.100:
	.loc	1 360 17
	LOAD	$10, $19, 10
	lw	$14, 4($sp)
	mul	$10, $10, $14
	.loc	1 361 39
	addu	$10, $f14, $10
	.loc	1 46 18
	LOAD	$11, $10, 4
	.loc	1 47 18
	LOAD	$12, $10, 5
	.loc	1 48 18
	LOAD	$10, $10, 6
	.loc	1 362 23
	mul_s	$11, $11, $f4
	.loc	1 363 23
	mul_s	$13, $12, $f4
	.loc	1 364 23
	mul_s	$10, $10, $f4
.trax_main.101:
	.loc	1 85 13
	c_olt_s	$11, $zero
	bc1t	.trax_main.104
	move	$15, $f5
.trax_main.103:
	FPMIN	$15, $f3, $11
.trax_main.104:
	mul	$12, $f6, $f10
	lw	$11, 0($sp)
	.loc	1 369 37
	addu	$12, $11, $12
	.loc	1 85 13
	c_olt_s	$13, $zero
	bc1f	.trax_main.106
	.loc	1 370 33
	STORE	$12, $15, 0
.trax_main.105:
	.loc	1 85 13
	j	.trax_main.107
	move	$13, $f5
.trax_main.106:
	FPMIN	$13, $f3, $13
.trax_main.107:
	c_olt_s	$10, $zero
	bc1f	.trax_main.109
	.loc	1 371 33
	STORE	$12, $13, 1
.trax_main.108:
	.loc	1 85 13
	j	.trax_main.110
	move	$10, $f5
.trax_main.109:
	FPMIN	$10, $f3, $10
.trax_main.110:
	.loc	1 372 33
	STORE	$12, $10, 2
	.loc	1 384 77
	ATOMIC_INC	$f6, $zero
	.loc	1 384 49
	slt	$12, $f6, $7
	beqz	$12, .trax_main.113
	nop
.trax_main.111:
	sw	$11, 0($sp)
	sw	$14, 4($sp)
	sw	$25, 8($sp)
	sw	$6, 12($sp)
	j	.trax_main.3
	sw	$24, 16($sp)
.trax_main.113:
	jr	$ra
	addiu	$sp, $sp, 840
.TRaX_INIT:
