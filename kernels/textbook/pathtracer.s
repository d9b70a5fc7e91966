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
	.file	1 "kernels/textbook/pathtracer.c"
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -944
	LOAD	$f16, $zero, 10
	LOAD	$f15, $zero, 12
	LOAD	$f14, $zero, 11
	LOADIMM	$f0, 1065353216
	.loc	1 46 18
	LOAD	$7, $f16, 0
	sw	$7, 92($sp)
	.loc	1 47 18
	LOAD	$f1, $f16, 1
	sw	$f1, 96($sp)
	.loc	1 48 18
	LOAD	$f6, $f16, 2
	sw	$f6, 100($sp)
	.loc	1 46 18
	LOAD	$9, $f16, 12
	sw	$9, 140($sp)
	.loc	1 47 18
	LOAD	$10, $f16, 13
	sw	$10, 120($sp)
	.loc	1 48 18
	LOAD	$8, $f16, 14
	sw	$8, 108($sp)
	.loc	1 46 18
	LOAD	$11, $f16, 15
	sw	$11, 144($sp)
	.loc	1 47 18
	LOAD	$12, $f16, 16
	sw	$12, 124($sp)
	.loc	1 48 18
	LOAD	$13, $f16, 17
	sw	$13, 112($sp)
	.loc	1 46 18
	LOAD	$14, $f16, 18
	sw	$14, 128($sp)
	.loc	1 47 18
	LOAD	$f2, $f16, 19
	sw	$f2, 116($sp)
	.loc	1 48 18
	LOAD	$9, $f16, 20
	sw	$9, 104($sp)
	.loc	1 46 18
	LOAD	$25, $f15, 0
	sw	$25, 72($sp)
	.loc	1 47 18
	LOAD	$26, $f15, 1
	sw	$26, 68($sp)
	.loc	1 48 18
	LOAD	$27, $f15, 2
	sw	$27, 64($sp)
	.loc	1 46 18
	LOAD	$1, $f14, 0
	sw	$1, 52($sp)
	.loc	1 47 18
	LOAD	$2, $f14, 1
	sw	$2, 48($sp)
	.loc	1 48 18
	LOAD	$f5, $f14, 2
	sw	$f5, 44($sp)
	.loc	1 451 26
	ATOMIC_INC	$24, $zero
	sw	$24, 0($sp)
	LOAD	$f7, $zero, 1
	LOAD	$8, $zero, 4
	LOAD	$f12, $zero, 17
	sw	$f12, 40($sp)
	LOAD	$17, $zero, 16
	sw	$17, 56($sp)
	LOAD	$f3, $zero, 2
	sw	$f3, 148($sp)
	LOAD	$19, $zero, 5
	sw	$19, 132($sp)
	LOAD	$f4, $zero, 8
	LOAD	$f10, $zero, 9
	sw	$f10, 76($sp)
	LOAD	$f9, $zero, 7
	sw	$f9, 32($sp)
	.loc	1 451 49
	mul	$8, $f7, $8
	sw	$8, 24($sp)
	sw	$f7, 168($sp)
	.loc	1 85 13
	LOADIMM	$f8, 0
	LOADIMM	$22, 3
	sw	$22, 36($sp)
	LOADIMM	$16, 1056964608
	sw	$16, 60($sp)
	.loc	1 371 15
	LOADIMM	$f11, 2147483647
	LOADIMM	$f13, 1008981770
	LOADIMM	$f18, 1073741824
	LOADIMM	$f14, 864026624
	.loc	1 12 15
	LOADIMM	$f15, 953267991
	.loc	1 11 21
	LOADIMM	$f16, 841731191
	.loc	1 296 17
	LOADIMM	$f17, 1
	LOADIMM	$18, 25
	sw	$18, 80($sp)
	LOADIMM	$17, -1082130432
	.loc	1 228 49
	LOADIMM	$6, 1900671690
	sw	$6, 84($sp)
	.loc	1 451 49
	slt	$1, $24, $8
	LOADIMM	$20, -2073254261
	sw	$20, 156($sp)
	.loc	1 471 34
	cvt_s_w	$21, $f12
	sw	$21, 28($sp)
	LOADIMM	$4, 2146121005
	sw	$4, 160($sp)
	LOADIMM	$3, 9781
	.loc	1 451 49
	beqz	$1, .trax_main.127
	sw	$3, 164($sp)
.trax_main.1:
	lw	$f7, 168($sp)
	lw	$fp, 0($sp)
.trax_main.3:
	.loc	1 452 23
	div	$zero, $fp, $f7
	lw	$3, 164($sp)
	lw	$fp, 0($sp)
	sw	$f7, 168($sp)
	mul	$24, $fp, $3
	sw	$24, 8($sp)
	.loc	1 224 15
	negu	$f6, $f17
	sw	$f6, 88($sp)
	.loc	1 452 23
	mfhi	$f1
	.loc	1 453 23
	mflo	$f2
	.loc	1 117 24
	cvt_s_w	$4, $f1
	sw	$4, 152($sp)
	.loc	1 118 24
	cvt_s_w	$f27, $f2
	lw	$f12, 40($sp)
	.loc	1 457 25
	blez	$f12, .trax_main.5
	sw	$f27, 136($sp)
.trax_main.4:
	lw	$24, 8($sp)
	sw	$f8, 4($sp)
	sw	$f8, 12($sp)
	sw	$f8, 16($sp)
	j	.trax_main.6
	sw	$f8, 20($sp)
.trax_main.5:
	lw	$11, 60($sp)
	lw	$f19, 56($sp)
	lw	$21, 28($sp)
	move	$f22, $f8
	move	$f30, $f8
	j	.trax_main.115
	move	$f31, $f8
.trax_main.6:
	addiu	$f3, $24, 1
	sw	$24, 8($sp)
	srl_m	$f5, $f3, 16
	.loc	1 326 15
	xor_m	$f3, $f3, $f5
	lw	$f21, 160($sp)
	mul	$f2, $f3, $f21
	srl_m	$f5, $f2, 15
	.loc	1 328 15
	xor_m	$f2, $f2, $f5
	lw	$20, 156($sp)
	mul	$f1, $f2, $20
	srl_m	$f3, $f1, 16
	.loc	1 330 15
	xor_m	$f2, $f1, $f3
	ori	$f1, $f2, 1
	sll	$f3, $f1, 13
	.loc	1 338 15
	xor_m	$f1, $f1, $f3
	srl_m	$f3, $f1, 17
	.loc	1 339 15
	xor_m	$f1, $f1, $f3
	sll	$f3, $f1, 5
	.loc	1 340 15
	xor_m	$5, $f1, $f3
	sll	$f3, $5, 13
	.loc	1 338 15
	xor_m	$f2, $5, $f3
	srl_m	$f5, $f2, 17
	.loc	1 339 15
	xor_m	$f2, $f2, $f5
	sll	$f5, $f2, 5
	srl_m	$f3, $5, 8
	.loc	1 340 15
	xor_m	$f23, $f2, $f5
	.loc	1 342 30
	cvt_s_w	$f3, $f3
	mul_s	$f3, $f3, $f14
	srl_m	$3, $f23, 8
	cvt_s_w	$3, $3
	lw	$4, 152($sp)
	.loc	1 117 28
	add_s	$f5, $4, $f3
	mul_s	$4, $3, $f14
	mul_s	$f5, $f5, $f18
	lw	$f27, 136($sp)
	.loc	1 118 28
	add_s	$4, $f27, $4
	lw	$f3, 148($sp)
	.loc	1 117 41
	mul_s	$f5, $f5, $f3
	mul_s	$4, $4, $f18
	sub_s	$10, $f5, $f0
	lw	$19, 132($sp)
	.loc	1 118 41
	mul_s	$5, $4, $19
	lw	$11, 144($sp)
	.loc	1 120 33
	mul_s	$f7, $10, $11
	sub_s	$9, $5, $f0
	lw	$12, 124($sp)
	.loc	1 121 33
	mul_s	$3, $10, $12
	lw	$f19, 140($sp)
	.loc	1 120 33
	add_s	$6, $f19, $f7
	lw	$14, 128($sp)
	.loc	1 120 51
	mul_s	$f1, $9, $14
	lw	$8, 120($sp)
	.loc	1 121 33
	add_s	$2, $8, $3
	lw	$f2, 116($sp)
	.loc	1 121 51
	mul_s	$4, $9, $f2
	lw	$13, 112($sp)
	.loc	1 122 33
	mul_s	$26, $10, $13
	.loc	1 120 51
	add_s	$10, $6, $f1
	.loc	1 121 51
	add_s	$11, $2, $4
	lw	$8, 108($sp)
	.loc	1 122 33
	add_s	$24, $8, $26
	lw	$8, 104($sp)
	.loc	1 122 51
	mul_s	$26, $9, $8
	.loc	1 67 19
	mul_s	$7, $10, $10
	.loc	1 67 33
	mul_s	$f1, $11, $11
	.loc	1 122 51
	add_s	$13, $24, $26
	.loc	1 67 33
	add_s	$27, $7, $f1
	.loc	1 67 47
	mul_s	$2, $13, $13
	addiu	$f24, $sp, 684
	add_s	$2, $27, $2
	FPINVSQRT	$27, $2
	.loc	1 72 13
	mul_s	$3, $10, $27
	.loc	1 73 13
	mul_s	$f7, $11, $27
	lw	$6, 56($sp)
	.loc	1 394 29
	blez	$6, .trax_main.8
	.loc	1 74 13
	mul_s	$22, $13, $27
.trax_main.7:
	sw	$6, 56($sp)
	move	$5, $f0
	move	$7, $f8
	move	$f1, $f0
	lw	$f6, 96($sp)
	lw	$f9, 92($sp)
	lw	$f20, 100($sp)
	move	$f25, $f8
	move	$f26, $f8
	move	$f28, $f8
	.loc	1 394 29
	j	.trax_main.9
	move	$f29, $f0
.trax_main.8:
	sw	$6, 56($sp)
	lw	$11, 60($sp)
	lw	$f19, 56($sp)
	lw	$f22, 12($sp)
	move	$f25, $f8
	move	$f26, $f8
	j	.trax_main.112
	move	$f28, $f8
.trax_main.9:
	FPINV	$8, $3
	.loc	1 178 20
	LOAD	$26, $f4, 0
	.loc	1 179 19
	LOAD	$25, $f4, 3
	.loc	1 178 31
	sub_s	$27, $26, $f9
	.loc	1 179 30
	sub_s	$26, $25, $f9
	.loc	1 178 43
	mul_s	$24, $27, $8
	.loc	1 179 42
	mul_s	$26, $26, $8
	FPMIN	$1, $26, $24
	FPMAX	$26, $24, $26
	FPMAX	$14, $1, $zero
	lw	$6, 84($sp)
	FPMIN	$11, $26, $6
	.loc	1 186 14
	c_olt_s	$11, $14
	bc1f	.trax_main.11
	lw	$9, 88($sp)
.trax_main.10:
	j	.trax_main.64
	lw	$10, 84($sp)
.trax_main.11:
	FPINV	$15, $f7
	.loc	1 189 20
	LOAD	$4, $f4, 1
	.loc	1 190 19
	LOAD	$f2, $f4, 4
	.loc	1 189 31
	sub_s	$6, $4, $f6
	.loc	1 190 30
	sub_s	$4, $f2, $f6
	.loc	1 189 43
	mul_s	$1, $6, $15
	.loc	1 190 42
	mul_s	$4, $4, $15
	FPMIN	$6, $4, $1
	FPMAX	$2, $1, $4
	FPMAX	$25, $6, $14
	FPMIN	$14, $2, $11
	.loc	1 197 14
	c_olt_s	$14, $25
	bc1f	.trax_main.13
	lw	$9, 88($sp)
.trax_main.12:
	j	.trax_main.64
	lw	$10, 84($sp)
.trax_main.13:
	FPINV	$f19, $22
	.loc	1 200 20
	LOAD	$f2, $f4, 2
	.loc	1 201 19
	LOAD	$6, $f4, 5
	.loc	1 200 31
	sub_s	$f2, $f2, $f20
	.loc	1 201 30
	sub_s	$f3, $6, $f20
	.loc	1 200 43
	mul_s	$4, $f2, $f19
	.loc	1 201 42
	mul_s	$6, $f3, $f19
	FPMIN	$f2, $6, $4
	FPMAX	$6, $4, $6
	FPMAX	$4, $f2, $25
	FPMIN	$6, $6, $14
	.loc	1 208 14
	c_olt_s	$6, $4
	bc1f	.trax_main.15
	lw	$9, 88($sp)
.trax_main.14:
	j	.trax_main.64
	lw	$10, 84($sp)
.trax_main.15:
	addiu	$11, $sp, 172
	lw	$9, 88($sp)
	lw	$10, 84($sp)
	move	$12, $f8
	move	$13, $f8
.trax_main.16:
	sll	$f2, $13, 3
.trax_main.16.d:
	.loc	1 231 33
	addu	$f3, $f4, $f2
	.loc	1 232 27
	LOAD	$f2, $f3, 6
	.loc	1 234 21
	bgez	$f2, .trax_main.37
	.loc	1 233 27
	LOAD	$13, $f3, 7
.trax_main.17:
	sll	$6, $13, 3
	.loc	1 174 29
	addu	$f12, $f4, $6
	.loc	1 178 20
	LOAD	$f2, $f12, 0
	.loc	1 179 19
	LOAD	$6, $f12, 3
	.loc	1 178 31
	sub_s	$f2, $f2, $f9
	.loc	1 179 30
	sub_s	$f3, $6, $f9
	.loc	1 178 43
	mul_s	$6, $f2, $8
	.loc	1 179 42
	mul_s	$f3, $f3, $8
	FPMIN	$f2, $f3, $6
	FPMAX	$f3, $6, $f3
	FPMAX	$4, $f2, $zero
	FPMIN	$27, $f3, $10
	.loc	1 186 14
	c_olt_s	$27, $4
	bc1f	.trax_main.19
	move	$14, $f8
.trax_main.18:
	j	.trax_main.22
	move	$4, $f8
.trax_main.19:
	.loc	1 189 20
	LOAD	$f3, $f12, 1
	.loc	1 190 19
	LOAD	$f2, $f12, 4
	.loc	1 189 31
	sub_s	$f5, $f3, $f6
	.loc	1 190 30
	sub_s	$f3, $f2, $f6
	.loc	1 189 43
	mul_s	$f2, $f5, $15
	.loc	1 190 42
	mul_s	$f3, $f3, $15
	FPMIN	$f5, $f3, $f2
	FPMAX	$f2, $f2, $f3
	FPMAX	$6, $f5, $4
	FPMIN	$2, $f2, $27
	.loc	1 197 14
	c_olt_s	$2, $6
	bc1f	.trax_main.21
	move	$14, $f8
.trax_main.20:
	j	.trax_main.22
	move	$4, $f8
.trax_main.21:
	.loc	1 200 20
	LOAD	$f5, $f12, 2
	.loc	1 201 19
	LOAD	$14, $f12, 5
	.loc	1 200 31
	sub_s	$f10, $f5, $f20
	.loc	1 201 30
	sub_s	$f5, $14, $f20
	.loc	1 200 43
	mul_s	$f2, $f10, $f19
	.loc	1 201 42
	mul_s	$f5, $f5, $f19
	FPMIN	$f10, $f5, $f2
	FPMAX	$f3, $f2, $f5
	FPMAX	$14, $f10, $6
	FPMIN	$f5, $f3, $2
	c_olt_s	$f5, $14
	move	$4, $f17
	movt	$4, $f8, $fcc0
	movt	$14, $f8, $fcc0
.trax_main.22:
	.loc	1 178 20
	LOAD	$f5, $f12, 8
	.loc	1 179 19
	LOAD	$24, $f12, 11
	.loc	1 178 31
	sub_s	$f10, $f5, $f9
	.loc	1 179 30
	sub_s	$f5, $24, $f9
	.loc	1 178 43
	mul_s	$f2, $f10, $8
	.loc	1 179 42
	mul_s	$f5, $f5, $8
	FPMIN	$f10, $f5, $f2
	FPMAX	$f5, $f2, $f5
	FPMAX	$f2, $f10, $zero
	FPMIN	$6, $f5, $10
	.loc	1 186 14
	c_olt_s	$6, $f2
	bc1f	.trax_main.24
	move	$f3, $f8
.trax_main.23:
	j	.trax_main.27
	move	$f2, $f8
.trax_main.24:
	.loc	1 189 20
	LOAD	$f10, $f12, 9
	.loc	1 190 19
	LOAD	$24, $f12, 12
	.loc	1 189 31
	sub_s	$f10, $f10, $f6
	.loc	1 190 30
	sub_s	$24, $24, $f6
	.loc	1 189 43
	mul_s	$f5, $f10, $15
	.loc	1 190 42
	mul_s	$24, $24, $15
	FPMIN	$f10, $24, $f5
	FPMAX	$f5, $f5, $24
	FPMAX	$f2, $f10, $f2
	FPMIN	$6, $f5, $6
	.loc	1 197 14
	c_olt_s	$6, $f2
	bc1f	.trax_main.26
	move	$f3, $f8
.trax_main.25:
	j	.trax_main.27
	move	$f2, $f8
.trax_main.26:
	.loc	1 200 20
	LOAD	$f10, $f12, 10
	.loc	1 201 19
	LOAD	$f12, $f12, 13
	.loc	1 200 31
	sub_s	$f10, $f10, $f20
	.loc	1 201 30
	sub_s	$f12, $f12, $f20
	.loc	1 200 43
	mul_s	$f5, $f10, $f19
	.loc	1 201 42
	mul_s	$f12, $f12, $f19
	FPMIN	$f10, $f12, $f5
	FPMAX	$f5, $f5, $f12
	FPMAX	$f2, $f10, $f2
	FPMIN	$f10, $f5, $6
	c_olt_s	$f10, $f2
	move	$f3, $f17
	movt	$f3, $f8, $fcc0
	movt	$f2, $f8, $fcc0
.trax_main.27:
	.loc	1 238 17
	beqz	$4, .trax_main.34
	nop
.trax_main.28:
	.loc	1 238 29
	beqz	$f3, .trax_main.16
	sll	$25, $12, 3
.trax_main.30:
	addiu	$24, $13, 1
	.loc	1 239 31
	c_ole_s	$14, $f2
	bc1f	.trax_main.32
	addu	$25, $11, $25
.trax_main.31:
	.loc	1 240 27
	sw	$24, 0($25)
	.loc	1 242 28
	j	.trax_main.33
	.loc	1 241 27
	sw	$f2, 4($25)
.trax_main.32:
	.loc	1 244 27
	sw	$13, 0($25)
	.loc	1 245 27
	sw	$14, 4($25)
	move	$13, $24
.trax_main.33:
	.loc	1 248 17
	j	.trax_main.16
	addiu	$12, $12, 1
.trax_main.34:
	.loc	1 255 17
	beqz	$f3, .trax_main.59
	addiu	$13, $13, 1
.trax_main.36:
	.loc	1 256 32
	j	.trax_main.16.d
	sll	$f2, $13, 3
.trax_main.37:
	.loc	1 261 29
	blez	$f2, .trax_main.59
	nop
.trax_main.38:
	move	$14, $f8
.trax_main.40:
	.loc	1 46 18
	LOAD	$24, $13, 0
	.loc	1 47 18
	LOAD	$25, $13, 1
	.loc	1 48 18
	LOAD	$20, $13, 2
	.loc	1 46 18
	LOAD	$27, $13, 6
	.loc	1 47 18
	LOAD	$4, $13, 7
	.loc	1 48 18
	LOAD	$2, $13, 8
	.loc	1 46 18
	LOAD	$1, $13, 3
	.loc	1 47 18
	LOAD	$26, $13, 4
	.loc	1 54 21
	sub_s	$4, $4, $25
	.loc	1 55 21
	sub_s	$f3, $2, $20
	.loc	1 53 21
	sub_s	$f12, $27, $24
	.loc	1 48 18
	LOAD	$27, $13, 5
	.loc	1 60 21
	mul_s	$2, $f7, $f3
	.loc	1 60 35
	mul_s	$f5, $22, $4
	.loc	1 61 21
	mul_s	$6, $22, $f12
	.loc	1 61 35
	mul_s	$f10, $3, $f3
	.loc	1 53 21
	sub_s	$21, $1, $24
	.loc	1 60 35
	sub_s	$1, $2, $f5
	.loc	1 54 21
	sub_s	$26, $26, $25
	.loc	1 61 35
	sub_s	$6, $6, $f10
	.loc	1 62 21
	mul_s	$2, $3, $4
	.loc	1 62 35
	mul_s	$f5, $f7, $f12
	.loc	1 67 19
	mul_s	$f10, $21, $1
	.loc	1 67 33
	mul_s	$16, $26, $6
	.loc	1 55 21
	sub_s	$27, $27, $20
	.loc	1 62 35
	sub_s	$f5, $2, $f5
	.loc	1 67 33
	add_s	$2, $f10, $16
	.loc	1 67 47
	mul_s	$f10, $27, $f5
	add_s	$2, $2, $f10
	and_m	$f10, $2, $f11
	.loc	1 11 21
	c_olt_s	$f10, $f16
	bc1t	.trax_main.55
	.loc	1 54 21
	sub_s	$25, $f6, $25
.trax_main.42:
	FPINV	$19, $2
	.loc	1 53 21
	sub_s	$2, $f9, $24
	.loc	1 67 19
	mul_s	$24, $2, $1
	.loc	1 67 33
	mul_s	$6, $25, $6
	.loc	1 55 21
	sub_s	$1, $f20, $20
	.loc	1 67 33
	add_s	$24, $24, $6
	.loc	1 67 47
	mul_s	$6, $1, $f5
	add_s	$24, $24, $6
	.loc	1 143 33
	mul_s	$24, $24, $19
	.loc	1 144 13
	c_olt_s	$24, $zero
	bc1t	.trax_main.55
	.loc	1 144 25
	c_olt_s	$f0, $24
.trax_main.44:
	bc1t	.trax_main.55
	nop
.trax_main.46:
	.loc	1 60 21
	mul_s	$6, $25, $27
	.loc	1 60 35
	mul_s	$f5, $1, $26
	.loc	1 61 21
	mul_s	$1, $1, $21
	.loc	1 61 35
	mul_s	$f10, $2, $27
	.loc	1 60 35
	sub_s	$27, $6, $f5
	.loc	1 61 35
	sub_s	$1, $1, $f10
	.loc	1 62 21
	mul_s	$26, $2, $26
	.loc	1 62 35
	mul_s	$25, $25, $21
	.loc	1 67 19
	mul_s	$2, $3, $27
	.loc	1 67 33
	mul_s	$6, $f7, $1
	.loc	1 62 35
	sub_s	$25, $26, $25
	.loc	1 67 33
	add_s	$26, $2, $6
	.loc	1 67 47
	mul_s	$2, $22, $25
	add_s	$26, $26, $2
	.loc	1 147 35
	mul_s	$26, $26, $19
	.loc	1 148 13
	c_olt_s	$26, $zero
	bc1t	.trax_main.55
	.loc	1 148 25
	add_s	$26, $24, $26
.trax_main.48:
	.loc	1 148 29
	c_olt_s	$f0, $26
	bc1t	.trax_main.55
	nop
.trax_main.50:
	.loc	1 67 19
	mul_s	$24, $f12, $27
	.loc	1 67 33
	mul_s	$26, $4, $1
	.loc	1 67 47
	mul_s	$25, $f3, $25
	.loc	1 67 33
	add_s	$24, $24, $26
	.loc	1 67 47
	add_s	$24, $24, $25
	.loc	1 150 31
	mul_s	$24, $24, $19
	.loc	1 12 15
	c_ole_s	$24, $f15
	bc1t	.trax_main.55
	.loc	1 151 28
	c_ole_s	$10, $24
.trax_main.52:
	bc1t	.trax_main.55
	c_olt_s	$24, $10
.trax_main.54:
	FPMIN	$10, $24, $10
	movt	$9, $13, $fcc0
.trax_main.55:
	addiu	$14, $14, 1
	.loc	1 261 29
	bne	$14, $f2, .trax_main.40
	addiu	$13, $13, 11
.trax_main.59:
	.loc	1 275 23
	beqz	$12, .trax_main.64
	sll	$13, $12, 3
.trax_main.61:
	addu	$13, $11, $13
	.loc	1 278 23
	lw	$14, -4($13)
	.loc	1 278 31
	c_olt_s	$14, $10
	bc1f	.trax_main.59
	addiu	$12, $12, -1
.trax_main.62:
	.loc	1 281 22
	j	.trax_main.16
	lw	$13, -8($13)
.trax_main.64:
	.loc	1 397 23
	bgez	$9, .trax_main.66
	lw	$2, 52($sp)
.trax_main.65:
	.loc	1 398 43
	mul_s	$f12, $f1, $2
	lw	$f5, 48($sp)
	.loc	1 399 43
	mul_s	$f10, $5, $f5
	lw	$25, 44($sp)
	.loc	1 400 43
	mul_s	$f9, $f29, $25
	.loc	1 398 43
	add_s	$f25, $f25, $f12
	.loc	1 399 43
	add_s	$f26, $f26, $f10
	.loc	1 400 43
	add_s	$f28, $f28, $f9
	lw	$11, 60($sp)
	lw	$f19, 56($sp)
	j	.trax_main.112
	lw	$f22, 12($sp)
.trax_main.66:
	.loc	1 46 18
	LOAD	$4, $9, 0
	.loc	1 47 18
	LOAD	$f3, $9, 1
	.loc	1 48 18
	LOAD	$f10, $9, 2
	.loc	1 46 18
	LOAD	$f2, $9, 3
	.loc	1 47 18
	LOAD	$f19, $9, 4
	.loc	1 48 18
	LOAD	$8, $9, 5
	.loc	1 46 18
	LOAD	$f12, $9, 6
	.loc	1 47 18
	LOAD	$12, $9, 7
	.loc	1 48 18
	LOAD	$11, $9, 8
	.loc	1 54 21
	sub_s	$6, $f19, $f3
	.loc	1 55 21
	sub_s	$f19, $8, $f10
	.loc	1 54 21
	sub_s	$f5, $12, $f3
	.loc	1 55 21
	sub_s	$8, $11, $f10
	.loc	1 53 21
	sub_s	$f10, $f12, $4
	sub_s	$f12, $f2, $4
	.loc	1 60 21
	mul_s	$11, $6, $8
	.loc	1 60 35
	mul_s	$12, $f19, $f5
	.loc	1 61 21
	mul_s	$f19, $f19, $f10
	.loc	1 61 35
	mul_s	$8, $f12, $8
	.loc	1 60 35
	sub_s	$f2, $11, $12
	.loc	1 61 35
	sub_s	$f3, $f19, $8
	.loc	1 62 21
	mul_s	$f5, $f12, $f5
	.loc	1 62 35
	mul_s	$f10, $6, $f10
	.loc	1 67 19
	mul_s	$f19, $f2, $f2
	.loc	1 67 33
	mul_s	$8, $f3, $f3
	.loc	1 62 35
	sub_s	$f5, $f5, $f10
	.loc	1 67 33
	add_s	$f10, $f19, $8
	.loc	1 67 47
	mul_s	$f12, $f5, $f5
	add_s	$f10, $f10, $f12
	FPINVSQRT	$f10, $f10
	.loc	1 72 13
	mul_s	$15, $f2, $f10
	.loc	1 73 13
	mul_s	$8, $f3, $f10
	.loc	1 67 19
	mul_s	$f12, $15, $3
	.loc	1 67 33
	mul_s	$11, $8, $f7
	.loc	1 74 13
	mul_s	$f19, $f5, $f10
	.loc	1 67 33
	add_s	$f10, $f12, $11
	.loc	1 67 47
	mul_s	$f12, $f19, $22
	add_s	$f10, $f10, $f12
	.loc	1 404 36
	c_olt_s	$zero, $f10
	bc1f	.trax_main.69
	nop
.trax_main.68:
	mul_s	$15, $15, $17
	mul_s	$8, $8, $17
	mul_s	$f19, $f19, $17
.trax_main.69:
	.loc	1 406 34
	mul_s	$f3, $10, $3
	.loc	1 407 34
	mul_s	$f2, $10, $f7
	.loc	1 406 34
	add_s	$3, $f9, $f3
	.loc	1 407 34
	add_s	$f6, $f6, $f2
	.loc	1 408 34
	mul_s	$f3, $10, $22
	lw	$26, 72($sp)
	.loc	1 53 21
	sub_s	$6, $26, $3
	lw	$27, 68($sp)
	.loc	1 54 21
	sub_s	$f2, $27, $f6
	.loc	1 408 34
	add_s	$10, $f20, $f3
	.loc	1 67 19
	mul_s	$f7, $6, $6
	.loc	1 67 33
	mul_s	$f9, $f2, $f2
	lw	$18, 64($sp)
	.loc	1 55 21
	sub_s	$f3, $18, $10
	.loc	1 67 33
	add_s	$f5, $f7, $f9
	.loc	1 67 47
	mul_s	$f7, $f3, $f3
	.loc	1 409 49
	LOAD	$9, $9, 10
	.loc	1 67 47
	add_s	$f7, $f5, $f7
	FPINVSQRT	$f5, $f7
	.loc	1 413 34
	FPSQRT	$11, $f7
	lw	$f10, 80($sp)
	mul	$9, $9, $f10
	lw	$24, 76($sp)
	.loc	1 409 49
	addu	$12, $24, $9
	.loc	1 46 18
	LOAD	$9, $12, 4
	.loc	1 47 18
	LOAD	$f7, $12, 5
	.loc	1 48 18
	LOAD	$f9, $12, 6
	.loc	1 72 13
	mul_s	$12, $6, $f5
	.loc	1 73 13
	mul_s	$13, $f2, $f5
	.loc	1 67 19
	mul_s	$14, $15, $12
	.loc	1 67 33
	mul_s	$24, $8, $13
	.loc	1 74 13
	mul_s	$f20, $f3, $f5
	.loc	1 67 33
	add_s	$f12, $14, $24
	.loc	1 67 47
	mul_s	$14, $f19, $f20
	add_s	$22, $f12, $14
	.loc	1 419 19
	c_olt_s	$zero, $22
	bc1f	.trax_main.107
	FPINV	$14, $12
.trax_main.71:
	FPINV	$f2, $13
	FPINV	$f3, $f20
	.loc	1 416 46
	mul_s	$24, $f13, $15
	.loc	1 417 46
	mul_s	$25, $f13, $8
	.loc	1 418 46
	mul_s	$26, $f13, $f19
	.loc	1 416 46
	add_s	$19, $3, $24
	.loc	1 417 46
	add_s	$20, $f6, $25
	.loc	1 418 46
	add_s	$21, $10, $26
	.loc	1 295 11
	sw	$zero, 684($sp)
	move	$f21, $f17
.trax_main.72:
	sll	$24, $f21, 2
.trax_main.72.d:
	addu	$f12, $f24, $24
	.loc	1 297 26
	lw	$24, -4($f12)
	sll	$24, $24, 3
	.loc	1 174 29
	addu	$23, $f4, $24
	.loc	1 178 20
	LOAD	$24, $23, 0
	.loc	1 179 19
	LOAD	$25, $23, 3
	.loc	1 178 31
	sub_s	$24, $24, $19
	.loc	1 179 30
	sub_s	$25, $25, $19
	.loc	1 178 43
	mul_s	$24, $24, $14
	.loc	1 179 42
	mul_s	$26, $25, $14
	FPMIN	$25, $26, $24
	FPMAX	$26, $24, $26
	FPMAX	$24, $25, $zero
	FPMIN	$25, $26, $11
	.loc	1 186 14
	c_olt_s	$25, $24
	bc1t	.trax_main.78
	nop
.trax_main.74:
	.loc	1 189 20
	LOAD	$26, $23, 1
	.loc	1 190 19
	LOAD	$27, $23, 4
	.loc	1 189 31
	sub_s	$26, $26, $20
	.loc	1 190 30
	sub_s	$27, $27, $20
	.loc	1 189 43
	mul_s	$26, $26, $f2
	.loc	1 190 42
	mul_s	$1, $27, $f2
	FPMIN	$27, $1, $26
	FPMAX	$26, $26, $1
	FPMAX	$24, $27, $24
	FPMIN	$25, $26, $25
	.loc	1 197 14
	c_olt_s	$25, $24
	bc1t	.trax_main.78
	nop
.trax_main.76:
	.loc	1 200 20
	LOAD	$26, $23, 2
	.loc	1 201 19
	LOAD	$27, $23, 5
	.loc	1 200 31
	sub_s	$26, $26, $21
	.loc	1 201 30
	sub_s	$27, $27, $21
	.loc	1 200 43
	mul_s	$26, $26, $f3
	.loc	1 201 42
	mul_s	$1, $27, $f3
	FPMIN	$27, $1, $26
	FPMAX	$26, $26, $1
	FPMAX	$24, $27, $24
	FPMIN	$25, $26, $25
	.loc	1 208 14
	c_olt_s	$25, $24
	bc1f	.trax_main.79
	nop
.trax_main.78:
	.loc	1 300 57
	j	.trax_main.103
	addiu	$f21, $f21, -1
.trax_main.79:
	.loc	1 302 23
	LOAD	$4, $23, 6
	.loc	1 304 21
	bgez	$4, .trax_main.81
	.loc	1 303 23
	LOAD	$f27, $23, 7
.trax_main.80:
	addiu	$24, $f27, 1
	.loc	1 305 19
	sw	$24, -4($f12)
	.loc	1 306 19
	sw	$f27, 0($f12)
	j	.trax_main.103
	addiu	$f21, $f21, 1
.trax_main.81:
	.loc	1 309 29
	blez	$4, .trax_main.102
	nop
.trax_main.82:
	move	$f12, $f8
.trax_main.84:
	.loc	1 46 18
	LOAD	$16, $f27, 0
	.loc	1 47 18
	LOAD	$6, $f27, 1
	.loc	1 48 18
	LOAD	$fp, $f27, 2
	.loc	1 46 18
	LOAD	$25, $f27, 6
	.loc	1 47 18
	LOAD	$1, $f27, 7
	.loc	1 48 18
	LOAD	$27, $f27, 8
	.loc	1 46 18
	LOAD	$24, $f27, 3
	.loc	1 47 18
	LOAD	$26, $f27, 4
	.loc	1 54 21
	sub_s	$23, $1, $6
	.loc	1 55 21
	sub_s	$f31, $27, $fp
	.loc	1 53 21
	sub_s	$f30, $25, $16
	.loc	1 48 18
	LOAD	$25, $f27, 5
	.loc	1 60 21
	mul_s	$27, $13, $f31
	.loc	1 60 35
	mul_s	$1, $f20, $23
	.loc	1 61 21
	mul_s	$2, $f20, $f30
	.loc	1 61 35
	mul_s	$f22, $12, $f31
	.loc	1 53 21
	sub_s	$24, $24, $16
	.loc	1 60 35
	sub_s	$f5, $27, $1
	.loc	1 54 21
	sub_s	$1, $26, $6
	.loc	1 61 35
	sub_s	$26, $2, $f22
	.loc	1 62 21
	mul_s	$27, $12, $23
	.loc	1 62 35
	mul_s	$18, $13, $f30
	.loc	1 67 19
	mul_s	$f22, $24, $f5
	.loc	1 67 33
	mul_s	$f10, $1, $26
	.loc	1 55 21
	sub_s	$2, $25, $fp
	.loc	1 62 35
	sub_s	$27, $27, $18
	.loc	1 67 33
	add_s	$25, $f22, $f10
	.loc	1 67 47
	mul_s	$f10, $2, $27
	add_s	$25, $25, $f10
	and_m	$f10, $25, $f11
	.loc	1 11 21
	c_olt_s	$f10, $f16
	bc1t	.trax_main.99
	.loc	1 53 21
	sub_s	$16, $19, $16
.trax_main.86:
	FPINV	$f22, $25
	.loc	1 54 21
	sub_s	$25, $20, $6
	.loc	1 67 19
	mul_s	$6, $16, $f5
	.loc	1 67 33
	mul_s	$f5, $25, $26
	.loc	1 55 21
	sub_s	$26, $21, $fp
	.loc	1 67 33
	add_s	$6, $6, $f5
	.loc	1 67 47
	mul_s	$27, $26, $27
	add_s	$27, $6, $27
	.loc	1 143 33
	mul_s	$6, $27, $f22
	.loc	1 144 13
	c_olt_s	$6, $zero
	bc1t	.trax_main.99
	.loc	1 144 25
	c_olt_s	$f0, $6
.trax_main.88:
	bc1t	.trax_main.99
	nop
.trax_main.90:
	.loc	1 60 21
	mul_s	$27, $25, $2
	.loc	1 60 35
	mul_s	$f5, $26, $1
	.loc	1 61 21
	mul_s	$f10, $26, $24
	.loc	1 61 35
	mul_s	$2, $16, $2
	.loc	1 60 35
	sub_s	$26, $27, $f5
	.loc	1 61 35
	sub_s	$2, $f10, $2
	.loc	1 62 21
	mul_s	$27, $16, $1
	.loc	1 62 35
	mul_s	$24, $25, $24
	.loc	1 67 19
	mul_s	$25, $12, $26
	.loc	1 67 33
	mul_s	$1, $13, $2
	.loc	1 62 35
	sub_s	$24, $27, $24
	.loc	1 67 33
	add_s	$25, $25, $1
	.loc	1 67 47
	mul_s	$27, $f20, $24
	add_s	$25, $25, $27
	.loc	1 147 35
	mul_s	$25, $25, $f22
	.loc	1 148 13
	c_olt_s	$25, $zero
	bc1t	.trax_main.99
	.loc	1 148 25
	add_s	$25, $6, $25
.trax_main.92:
	.loc	1 148 29
	c_olt_s	$f0, $25
	bc1t	.trax_main.99
	nop
.trax_main.94:
	.loc	1 67 19
	mul_s	$25, $f30, $26
	.loc	1 67 33
	mul_s	$26, $23, $2
	.loc	1 67 47
	mul_s	$24, $f31, $24
	.loc	1 67 33
	add_s	$25, $25, $26
	.loc	1 67 47
	add_s	$24, $25, $24
	.loc	1 150 31
	mul_s	$24, $24, $f22
	.loc	1 12 15
	c_ole_s	$24, $f15
	bc1t	.trax_main.99
	.loc	1 151 28
	c_ole_s	$11, $24
.trax_main.96:
	bc1f	.trax_main.107
	nop
.trax_main.99:
	addiu	$f12, $f12, 1
	.loc	1 309 29
	bne	$f12, $4, .trax_main.84
	addiu	$f27, $f27, 11
.trax_main.102:
	addiu	$f21, $f21, -1
.trax_main.103:
	.loc	1 296 17
	bgtz	$f21, .trax_main.72.d
	sll	$24, $f21, 2
.trax_main.105:
	.loc	1 422 47
	mul_s	$11, $f1, $9
	.loc	1 423 47
	mul_s	$12, $5, $f7
	.loc	1 424 47
	mul_s	$13, $f29, $f9
	.loc	1 422 54
	mul_s	$11, $11, $22
	.loc	1 423 54
	mul_s	$12, $12, $22
	.loc	1 424 54
	mul_s	$13, $13, $22
	.loc	1 422 54
	add_s	$f25, $f25, $11
	.loc	1 423 54
	add_s	$f26, $f26, $12
	.loc	1 424 54
	add_s	$f28, $f28, $13
.trax_main.107:
	sll	$11, $f23, 13
	.loc	1 338 15
	xor_m	$11, $f23, $11
	srl_m	$12, $11, 17
	.loc	1 339 15
	xor_m	$11, $11, $12
	sll	$12, $11, 5
	.loc	1 340 15
	xor_m	$11, $11, $12
	sll	$12, $11, 13
	.loc	1 338 15
	xor_m	$12, $11, $12
	srl_m	$13, $12, 17
	.loc	1 339 15
	xor_m	$12, $12, $13
	sll	$13, $12, 5
	.loc	1 340 15
	xor_m	$f23, $12, $13
	srl_m	$24, $11, 8
	srl_m	$11, $f23, 8
	.loc	1 342 30
	cvt_s_w	$25, $24
	cvt_s_w	$11, $11
	mul_s	$26, $25, $f14
	mul_s	$11, $11, $f14
	mul_s	$27, $f18, $26
	mul_s	$11, $f18, $11
	sub_s	$4, $27, $f0
	sub_s	$f2, $11, $f0
	.loc	1 365 17
	mul_s	$11, $4, $4
	.loc	1 365 25
	mul_s	$12, $f2, $f2
	add_s	$f12, $11, $12
	.loc	1 366 19
	c_ole_s	$f0, $f12
	bc1t	.trax_main.107
	.loc	1 371 15
	and_m	$12, $15, $f11
.trax_main.109:
	lw	$11, 60($sp)
	c_olt_s	$11, $12
	move	$14, $f8
	movt	$14, $f0, $fcc0
	move	$24, $f0
	movt	$24, $f8, $fcc0
	.loc	1 60 21
	mul_s	$12, $14, $f19
	mul_s	$13, $zero, $8
	mul_s	$25, $zero, $15
	.loc	1 61 35
	mul_s	$26, $24, $f19
	.loc	1 60 35
	sub_s	$13, $12, $13
	.loc	1 61 35
	sub_s	$12, $25, $26
	.loc	1 62 21
	mul_s	$24, $24, $8
	.loc	1 62 35
	mul_s	$14, $14, $15
	.loc	1 67 19
	mul_s	$25, $13, $13
	.loc	1 67 33
	mul_s	$26, $12, $12
	.loc	1 62 35
	sub_s	$14, $24, $14
	.loc	1 67 33
	add_s	$24, $25, $26
	.loc	1 67 47
	mul_s	$25, $14, $14
	sub_s	$26, $f0, $f12
	add_s	$24, $24, $25
	.loc	1 367 22
	FPSQRT	$f12, $26
	FPINVSQRT	$24, $24
	mul_s	$f5, $f13, $15
	mul_s	$f3, $f13, $8
	mul_s	$25, $f13, $f19
	mul_s	$f1, $f1, $9
	mul_s	$5, $5, $f7
	mul_s	$f29, $f29, $f9
	add_s	$f9, $3, $f5
	add_s	$f6, $f6, $f3
	add_s	$f20, $10, $25
	addiu	$7, $7, 1
	.loc	1 72 13
	mul_s	$13, $13, $24
	.loc	1 74 13
	mul_s	$9, $14, $24
	.loc	1 73 13
	mul_s	$10, $12, $24
	.loc	1 60 21
	mul_s	$24, $8, $9
	.loc	1 60 35
	mul_s	$26, $f19, $10
	.loc	1 61 21
	mul_s	$12, $f19, $13
	.loc	1 61 35
	mul_s	$14, $15, $9
	.loc	1 60 35
	sub_s	$27, $24, $26
	.loc	1 61 35
	sub_s	$12, $12, $14
	.loc	1 62 21
	mul_s	$14, $15, $10
	.loc	1 62 35
	mul_s	$25, $8, $13
	.loc	1 378 20
	mul_s	$2, $13, $4
	.loc	1 378 30
	mul_s	$6, $27, $f2
	.loc	1 379 20
	mul_s	$24, $10, $4
	.loc	1 379 30
	mul_s	$26, $12, $f2
	.loc	1 62 35
	sub_s	$10, $14, $25
	.loc	1 378 30
	add_s	$3, $2, $6
	.loc	1 378 41
	mul_s	$6, $15, $f12
	.loc	1 379 30
	add_s	$25, $24, $26
	.loc	1 379 41
	mul_s	$27, $8, $f12
	.loc	1 380 20
	mul_s	$12, $9, $4
	.loc	1 380 30
	mul_s	$10, $10, $f2
	.loc	1 378 41
	add_s	$8, $3, $6
	.loc	1 379 41
	add_s	$9, $25, $27
	.loc	1 380 30
	add_s	$10, $12, $10
	.loc	1 380 41
	mul_s	$12, $f19, $f12
	.loc	1 67 19
	mul_s	$4, $8, $8
	.loc	1 67 33
	mul_s	$6, $9, $9
	.loc	1 380 41
	add_s	$10, $10, $12
	.loc	1 67 33
	add_s	$12, $4, $6
	.loc	1 67 47
	mul_s	$13, $10, $10
	add_s	$12, $12, $13
	FPINVSQRT	$12, $12
	.loc	1 72 13
	mul_s	$3, $8, $12
	.loc	1 73 13
	mul_s	$f7, $9, $12
	lw	$f19, 56($sp)
	.loc	1 394 29
	beq	$7, $f19, .trax_main.111
	.loc	1 74 13
	mul_s	$22, $10, $12
.trax_main.110:
	sw	$f19, 56($sp)
	.loc	1 394 29
	j	.trax_main.9
	sw	$11, 60($sp)
.trax_main.111:
	lw	$f22, 12($sp)
.trax_main.112:
	.loc	1 467 22
	add_s	$f22, $f22, $f25
	lw	$f30, 16($sp)
	.loc	1 468 22
	add_s	$f30, $f30, $f26
	lw	$f31, 20($sp)
	.loc	1 469 22
	add_s	$f31, $f31, $f28
	lw	$fp, 4($sp)
	addiu	$fp, $fp, 1
	lw	$24, 8($sp)
	lw	$f12, 40($sp)
	.loc	1 457 25
	beq	$fp, $f12, .trax_main.114
	addiu	$24, $24, 6271
.trax_main.113:
	sw	$fp, 4($sp)
	sw	$f22, 12($sp)
	sw	$f30, 16($sp)
	sw	$f31, 20($sp)
	sw	$f19, 56($sp)
	j	.trax_main.6
	sw	$11, 60($sp)
.trax_main.114:
	lw	$21, 28($sp)
.trax_main.115:
	.loc	1 471 34
	div_s	$8, $f22, $21
	.loc	1 85 13
	c_olt_s	$8, $zero
	bc1t	.trax_main.118
	move	$f6, $f8
.trax_main.117:
	FPMIN	$f6, $f0, $8
.trax_main.118:
	.loc	1 472 34
	div_s	$9, $f30, $21
	lw	$22, 36($sp)
	lw	$fp, 0($sp)
	mul	$8, $fp, $22
	lw	$f9, 32($sp)
	.loc	1 439 37
	addu	$8, $f9, $8
	.loc	1 85 13
	c_olt_s	$9, $zero
	bc1f	.trax_main.120
	.loc	1 440 33
	STORE	$8, $f6, 0
.trax_main.119:
	.loc	1 85 13
	j	.trax_main.121
	move	$9, $f8
.trax_main.120:
	FPMIN	$9, $f0, $9
.trax_main.121:
	.loc	1 441 33
	STORE	$8, $9, 1
	.loc	1 473 34
	div_s	$9, $f31, $21
	.loc	1 85 13
	c_olt_s	$9, $zero
	bc1f	.trax_main.123
	nop
.trax_main.122:
	j	.trax_main.124
	move	$9, $f8
.trax_main.123:
	FPMIN	$9, $f0, $9
.trax_main.124:
	.loc	1 442 33
	STORE	$8, $9, 2
	.loc	1 451 77
	ATOMIC_INC	$fp, $zero
	lw	$8, 24($sp)
	.loc	1 451 49
	slt	$9, $fp, $8
	beqz	$9, .trax_main.127
	sw	$fp, 0($sp)
.trax_main.125:
	lw	$f7, 168($sp)
	lw	$fp, 0($sp)
	sw	$8, 24($sp)
	sw	$21, 28($sp)
	sw	$f9, 32($sp)
	sw	$22, 36($sp)
	sw	$f19, 56($sp)
	j	.trax_main.3
	sw	$11, 60($sp)
.trax_main.127:
	jr	$ra
	addiu	$sp, $sp, 944
.TRaX_INIT:
