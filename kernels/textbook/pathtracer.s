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
	addiu	$sp, $sp, -960
	.loc	1 451 26
	ATOMIC_INC	$f12, $zero
	sw	$f12, 0($sp)
	LOAD	$f14, $zero, 10
	.loc	1 102 20
	LOAD	$f11, $zero, 8
	LOAD	$10, $zero, 12
	LOAD	$9, $zero, 11
	.loc	1 95 21
	LOAD	$2, $zero, 1
	.loc	1 96 21
	LOAD	$8, $zero, 4
	LOAD	$12, $zero, 17
	sw	$12, 40($sp)
	LOAD	$f1, $zero, 16
	sw	$f1, 56($sp)
	.loc	1 46 18
	LOAD	$f10, $f14, 0
	sw	$f10, 108($sp)
	.loc	1 47 18
	LOAD	$f13, $f14, 1
	sw	$f13, 112($sp)
	.loc	1 48 18
	LOAD	$25, $f14, 2
	sw	$25, 116($sp)
	sw	$f14, 180($sp)
	.loc	1 97 25
	LOAD	$11, $zero, 2
	sw	$11, 164($sp)
	.loc	1 98 25
	LOAD	$17, $zero, 5
	sw	$17, 148($sp)
	.loc	1 178 20
	LOAD	$f15, $f11, 0
	sw	$f15, 104($sp)
	.loc	1 179 19
	LOAD	$15, $f11, 3
	sw	$15, 100($sp)
	.loc	1 189 20
	LOAD	$15, $f11, 1
	sw	$15, 96($sp)
	.loc	1 190 19
	LOAD	$f5, $f11, 4
	sw	$f5, 92($sp)
	.loc	1 200 20
	LOAD	$f4, $f11, 2
	sw	$f4, 88($sp)
	.loc	1 201 19
	LOAD	$5, $f11, 5
	sw	$5, 84($sp)
	.loc	1 46 18
	LOAD	$4, $10, 0
	sw	$4, 72($sp)
	.loc	1 47 18
	LOAD	$13, $10, 1
	move	$f28, $13
	.loc	1 48 18
	LOAD	$26, $10, 2
	move	$22, $26
	.loc	1 103 26
	LOAD	$f16, $zero, 9
	sw	$f16, 64($sp)
	.loc	1 46 18
	LOAD	$14, $9, 0
	sw	$14, 52($sp)
	.loc	1 47 18
	LOAD	$24, $9, 1
	sw	$24, 48($sp)
	.loc	1 48 18
	LOAD	$f0, $9, 2
	sw	$f0, 44($sp)
	.loc	1 99 28
	LOAD	$7, $zero, 7
	sw	$7, 32($sp)
	.loc	1 451 49
	mul	$11, $2, $8
	sw	$11, 24($sp)
	sw	$2, 188($sp)
	LOADIMM	$3, 1065353216
	.loc	1 85 13
	LOADIMM	$6, 0
	LOADIMM	$19, 3
	sw	$19, 36($sp)
	LOADIMM	$16, 1056964608
	sw	$16, 60($sp)
	.loc	1 371 15
	LOADIMM	$f2, 2147483647
	LOADIMM	$f3, 1008981770
	LOADIMM	$f19, 25
	sw	$f19, 68($sp)
	LOADIMM	$f6, 1073741824
	LOADIMM	$f7, 864026624
	.loc	1 12 15
	LOADIMM	$f9, 953267991
	.loc	1 11 21
	LOADIMM	$f17, 841731191
	.loc	1 296 17
	LOADIMM	$f18, 1
	LOADIMM	$f19, -1082130432
	.loc	1 228 49
	LOADIMM	$10, 1900671690
	sw	$10, 76($sp)
	LOADIMM	$18, -2073254261
	sw	$18, 172($sp)
	LOADIMM	$20, 2146121005
	sw	$20, 176($sp)
	LOADIMM	$8, 9781
	sw	$8, 184($sp)
	.loc	1 471 34
	cvt_s_w	$9, $12
	.loc	1 451 49
	slt	$f1, $f12, $11
	beqz	$f1, .trax_main.127
	sw	$9, 28($sp)
.trax_main.1:
	lw	$2, 188($sp)
	lw	$f12, 0($sp)
.trax_main.3:
	.loc	1 452 23
	div	$zero, $f12, $2
	lw	$f14, 180($sp)
	sw	$2, 188($sp)
	.loc	1 46 18
	LOAD	$f22, $f14, 12
	sw	$f22, 156($sp)
	LOAD	$f23, $f14, 15
	sw	$f23, 160($sp)
	LOAD	$23, $f14, 18
	sw	$23, 144($sp)
	.loc	1 47 18
	LOAD	$fp, $f14, 13
	sw	$fp, 136($sp)
	LOAD	$f21, $f14, 16
	sw	$f21, 140($sp)
	LOAD	$f23, $f14, 19
	sw	$f23, 132($sp)
	.loc	1 48 18
	LOAD	$f24, $f14, 14
	sw	$f24, 124($sp)
	LOAD	$f25, $f14, 17
	sw	$f25, 128($sp)
	LOAD	$f29, $f14, 20
	lw	$8, 184($sp)
	lw	$f12, 0($sp)
	sw	$f29, 120($sp)
	mul	$15, $f12, $8
	sw	$15, 8($sp)
	.loc	1 224 15
	negu	$25, $f18
	sw	$25, 80($sp)
	.loc	1 452 23
	mfhi	$f13
	.loc	1 453 23
	mflo	$f14
	.loc	1 117 24
	cvt_s_w	$f30, $f13
	sw	$f30, 168($sp)
	.loc	1 118 24
	cvt_s_w	$9, $f14
	lw	$12, 40($sp)
	.loc	1 457 25
	blez	$12, .trax_main.5
	sw	$9, 152($sp)
.trax_main.4:
	lw	$15, 8($sp)
	sw	$6, 4($sp)
	sw	$6, 12($sp)
	sw	$6, 16($sp)
	j	.trax_main.6
	sw	$6, 20($sp)
.trax_main.5:
	move	$f31, $6
	lw	$f16, 68($sp)
	lw	$f15, 64($sp)
	move	$f8, $6
	lw	$27, 56($sp)
	move	$26, $22
	move	$13, $f28
	move	$f28, $6
	lw	$9, 60($sp)
	j	.trax_main.115
	lw	$8, 28($sp)
.trax_main.6:
	addiu	$f15, $15, 1
	sw	$15, 8($sp)
	srl_m	$8, $f15, 16
	.loc	1 326 15
	xor_m	$f15, $f15, $8
	lw	$20, 176($sp)
	mul	$f14, $f15, $20
	srl_m	$f16, $f14, 15
	.loc	1 328 15
	xor_m	$f14, $f14, $f16
	lw	$18, 172($sp)
	mul	$f13, $f14, $18
	srl_m	$f15, $f13, 16
	.loc	1 330 15
	xor_m	$f14, $f13, $f15
	ori	$f13, $f14, 1
	sll	$f15, $f13, 13
	.loc	1 338 15
	xor_m	$f13, $f13, $f15
	srl_m	$f15, $f13, 17
	.loc	1 339 15
	xor_m	$f13, $f13, $f15
	sll	$f15, $f13, 5
	.loc	1 340 15
	xor_m	$f10, $f13, $f15
	sll	$f15, $f10, 13
	.loc	1 338 15
	xor_m	$f14, $f10, $f15
	srl_m	$f16, $f14, 17
	.loc	1 339 15
	xor_m	$f14, $f14, $f16
	sll	$f16, $f14, 5
	srl_m	$f15, $f10, 8
	.loc	1 340 15
	xor_m	$f10, $f14, $f16
	.loc	1 342 30
	cvt_s_w	$f15, $f15
	mul_s	$f15, $f15, $f7
	srl_m	$f8, $f10, 8
	cvt_s_w	$f8, $f8
	lw	$f30, 168($sp)
	.loc	1 117 28
	add_s	$f16, $f30, $f15
	mul_s	$f8, $f8, $f7
	mul_s	$f16, $f16, $f6
	lw	$9, 152($sp)
	.loc	1 118 28
	add_s	$f8, $9, $f8
	lw	$11, 164($sp)
	.loc	1 117 41
	mul_s	$8, $f16, $11
	mul_s	$f8, $f8, $f6
	sub_s	$4, $8, $3
	lw	$17, 148($sp)
	.loc	1 118 41
	mul_s	$f12, $f8, $17
	lw	$f23, 160($sp)
	.loc	1 120 33
	mul_s	$8, $4, $f23
	sub_s	$2, $f12, $3
	lw	$f21, 140($sp)
	.loc	1 121 33
	mul_s	$f8, $4, $f21
	lw	$f22, 156($sp)
	.loc	1 120 33
	add_s	$f12, $f22, $8
	lw	$23, 144($sp)
	.loc	1 120 51
	mul_s	$f13, $2, $23
	lw	$fp, 136($sp)
	.loc	1 121 33
	add_s	$f8, $fp, $f8
	lw	$f23, 132($sp)
	.loc	1 121 51
	mul_s	$f14, $2, $f23
	lw	$f25, 128($sp)
	.loc	1 122 33
	mul_s	$f4, $4, $f25
	.loc	1 120 51
	add_s	$4, $f12, $f13
	.loc	1 121 51
	add_s	$5, $f8, $f14
	lw	$f24, 124($sp)
	.loc	1 122 33
	add_s	$f1, $f24, $f4
	lw	$f29, 120($sp)
	.loc	1 122 51
	mul_s	$f4, $2, $f29
	.loc	1 67 19
	mul_s	$f12, $4, $4
	.loc	1 67 33
	mul_s	$f13, $5, $5
	.loc	1 122 51
	add_s	$7, $f1, $f4
	.loc	1 67 33
	add_s	$f4, $f12, $f13
	.loc	1 67 47
	mul_s	$f8, $7, $7
	addiu	$25, $sp, 704
	add_s	$f8, $f4, $f8
	FPINVSQRT	$f4, $f8
	.loc	1 72 13
	mul_s	$fp, $4, $f4
	.loc	1 73 13
	mul_s	$f22, $5, $f4
	lw	$f1, 56($sp)
	.loc	1 394 29
	blez	$f1, .trax_main.8
	.loc	1 74 13
	mul_s	$23, $7, $f4
.trax_main.7:
	sw	$f1, 56($sp)
	move	$8, $3
	move	$1, $3
	move	$2, $6
	move	$7, $6
	move	$f13, $6
	lw	$17, 108($sp)
	lw	$18, 112($sp)
	move	$19, $3
	lw	$20, 116($sp)
	.loc	1 394 29
	j	.trax_main.9
	move	$f27, $6
.trax_main.8:
	sw	$f1, 56($sp)
	lw	$9, 60($sp)
	move	$13, $f28
	move	$26, $22
	lw	$27, 56($sp)
	move	$7, $6
	lw	$f8, 12($sp)
	move	$f13, $6
	lw	$f15, 64($sp)
	lw	$f16, 68($sp)
	j	.trax_main.112
	move	$f27, $6
.trax_main.9:
	FPINV	$21, $fp
	lw	$f26, 104($sp)
	.loc	1 178 31
	sub_s	$f4, $f26, $17
	lw	$f15, 100($sp)
	.loc	1 179 30
	sub_s	$f1, $f15, $17
	.loc	1 178 43
	mul_s	$f0, $f4, $21
	.loc	1 179 42
	mul_s	$f1, $f1, $21
	FPMIN	$f4, $f1, $f0
	FPMAX	$f1, $f0, $f1
	FPMAX	$5, $f4, $zero
	lw	$15, 76($sp)
	FPMIN	$4, $f1, $15
	.loc	1 186 14
	c_olt_s	$4, $5
	bc1f	.trax_main.11
	nop
.trax_main.10:
	lw	$11, 80($sp)
	j	.trax_main.64
	lw	$f23, 76($sp)
.trax_main.11:
	FPINV	$f20, $f22
	lw	$9, 96($sp)
	.loc	1 189 31
	sub_s	$f5, $9, $18
	lw	$9, 92($sp)
	.loc	1 190 30
	sub_s	$f4, $9, $18
	.loc	1 189 43
	mul_s	$f1, $f5, $f20
	.loc	1 190 42
	mul_s	$f4, $f4, $f20
	FPMIN	$f5, $f4, $f1
	FPMAX	$f4, $f1, $f4
	FPMAX	$f0, $f5, $5
	FPMIN	$4, $f4, $4
	.loc	1 197 14
	c_olt_s	$4, $f0
	bc1f	.trax_main.13
	nop
.trax_main.12:
	lw	$11, 80($sp)
	j	.trax_main.64
	lw	$f23, 76($sp)
.trax_main.13:
	FPINV	$f21, $23
	lw	$10, 88($sp)
	.loc	1 200 31
	sub_s	$f8, $10, $20
	lw	$f4, 84($sp)
	.loc	1 201 30
	sub_s	$f5, $f4, $20
	.loc	1 200 43
	mul_s	$f4, $f8, $f21
	.loc	1 201 42
	mul_s	$f5, $f5, $f21
	FPMIN	$f8, $f5, $f4
	FPMAX	$f4, $f4, $f5
	FPMAX	$f5, $f8, $f0
	FPMIN	$f4, $f4, $4
	.loc	1 208 14
	c_olt_s	$f4, $f5
	bc1f	.trax_main.15.d
	addiu	$f24, $sp, 192
.trax_main.14:
	lw	$11, 80($sp)
	j	.trax_main.64
	lw	$f23, 76($sp)
.trax_main.15:
	addiu	$f24, $sp, 192
.trax_main.15.d:
	lw	$11, 80($sp)
	lw	$f23, 76($sp)
	move	$f25, $6
	move	$f29, $6
.trax_main.16:
	sll	$f5, $f29, 3
.trax_main.16.d:
	.loc	1 231 33
	addu	$f5, $f11, $f5
	.loc	1 232 27
	LOAD	$9, $f5, 6
	.loc	1 234 21
	bgez	$9, .trax_main.37
	LOAD	$f29, $f5, 7
.trax_main.17:
	sll	$f4, $f29, 3
	.loc	1 174 29
	addu	$9, $f11, $f4
	.loc	1 178 20
	LOAD	$f5, $9, 0
	.loc	1 179 19
	LOAD	$f4, $9, 3
	.loc	1 178 31
	sub_s	$f8, $f5, $17
	.loc	1 179 30
	sub_s	$f5, $f4, $17
	.loc	1 178 43
	mul_s	$f4, $f8, $21
	.loc	1 179 42
	mul_s	$f5, $f5, $21
	FPMIN	$f8, $f5, $f4
	FPMAX	$f5, $f4, $f5
	FPMAX	$f1, $f8, $zero
	FPMIN	$f0, $f5, $f23
	.loc	1 186 14
	c_olt_s	$f0, $f1
	bc1f	.trax_main.19
	move	$12, $6
.trax_main.18:
	j	.trax_main.22
	move	$13, $6
.trax_main.19:
	.loc	1 189 20
	LOAD	$f12, $9, 1
	.loc	1 190 19
	LOAD	$f8, $9, 4
	.loc	1 189 31
	sub_s	$f12, $f12, $18
	.loc	1 190 30
	sub_s	$f14, $f8, $18
	.loc	1 189 43
	mul_s	$f8, $f12, $f20
	.loc	1 190 42
	mul_s	$f14, $f14, $f20
	FPMIN	$f12, $f14, $f8
	FPMAX	$f8, $f8, $f14
	FPMAX	$f4, $f12, $f1
	FPMIN	$f0, $f8, $f0
	.loc	1 197 14
	c_olt_s	$f0, $f4
	bc1f	.trax_main.21
	move	$12, $6
.trax_main.20:
	j	.trax_main.22
	move	$13, $6
.trax_main.21:
	.loc	1 200 20
	LOAD	$f12, $9, 2
	.loc	1 201 19
	LOAD	$f14, $9, 5
	.loc	1 200 31
	sub_s	$f12, $f12, $20
	.loc	1 201 30
	sub_s	$f14, $f14, $20
	.loc	1 200 43
	mul_s	$f8, $f12, $f21
	.loc	1 201 42
	mul_s	$f14, $f14, $f21
	FPMIN	$f12, $f14, $f8
	FPMAX	$f14, $f8, $f14
	FPMAX	$12, $f12, $f4
	FPMIN	$f12, $f14, $f0
	c_olt_s	$f12, $12
	move	$13, $f18
	movt	$13, $6, $fcc0
	movt	$12, $6, $fcc0
.trax_main.22:
	.loc	1 178 20
	LOAD	$f12, $9, 8
	.loc	1 179 19
	LOAD	$f14, $9, 11
	.loc	1 178 31
	sub_s	$f12, $f12, $17
	.loc	1 179 30
	sub_s	$f14, $f14, $17
	.loc	1 178 43
	mul_s	$f8, $f12, $21
	.loc	1 179 42
	mul_s	$f14, $f14, $21
	FPMIN	$f12, $f14, $f8
	FPMAX	$f14, $f8, $f14
	FPMAX	$f5, $f12, $zero
	FPMIN	$f4, $f14, $f23
	.loc	1 186 14
	c_olt_s	$f4, $f5
	bc1f	.trax_main.24
	move	$f0, $6
.trax_main.23:
	j	.trax_main.27
	move	$f4, $6
.trax_main.24:
	.loc	1 189 20
	LOAD	$f14, $9, 9
	.loc	1 190 19
	LOAD	$f16, $9, 12
	.loc	1 189 31
	sub_s	$f15, $f14, $18
	.loc	1 190 30
	sub_s	$f14, $f16, $18
	.loc	1 189 43
	mul_s	$f12, $f15, $f20
	.loc	1 190 42
	mul_s	$f15, $f14, $f20
	FPMIN	$f14, $f15, $f12
	FPMAX	$f12, $f12, $f15
	FPMAX	$f5, $f14, $f5
	FPMIN	$f4, $f12, $f4
	.loc	1 197 14
	c_olt_s	$f4, $f5
	bc1f	.trax_main.26
	move	$f0, $6
.trax_main.25:
	j	.trax_main.27
	move	$f4, $6
.trax_main.26:
	.loc	1 200 20
	LOAD	$f15, $9, 10
	.loc	1 201 19
	LOAD	$f14, $9, 13
	.loc	1 200 31
	sub_s	$f16, $f15, $20
	.loc	1 201 30
	sub_s	$f14, $f14, $20
	.loc	1 200 43
	mul_s	$f12, $f16, $f21
	.loc	1 201 42
	mul_s	$f15, $f14, $f21
	FPMIN	$f14, $f15, $f12
	FPMAX	$f12, $f12, $f15
	FPMAX	$f0, $f14, $f5
	FPMIN	$f12, $f12, $f4
	c_olt_s	$f12, $f0
	move	$f4, $f18
	movt	$f4, $6, $fcc0
	movt	$f0, $6, $fcc0
.trax_main.27:
	.loc	1 238 17
	beqz	$13, .trax_main.34
	nop
.trax_main.28:
	.loc	1 238 29
	beqz	$f4, .trax_main.16.d
	sll	$f5, $f29, 3
.trax_main.30:
	sll	$14, $f25, 3
	addiu	$13, $f29, 1
	.loc	1 239 31
	c_ole_s	$12, $f0
	bc1f	.trax_main.32
	addu	$14, $f24, $14
.trax_main.31:
	.loc	1 240 27
	sw	$13, 0($14)
	.loc	1 242 28
	j	.trax_main.33
	.loc	1 241 27
	sw	$f0, 4($14)
.trax_main.32:
	.loc	1 244 27
	sw	$f29, 0($14)
	.loc	1 245 27
	sw	$12, 4($14)
	move	$f29, $13
.trax_main.33:
	.loc	1 248 17
	j	.trax_main.16
	addiu	$f25, $f25, 1
.trax_main.34:
	.loc	1 255 17
	beqz	$f4, .trax_main.59
	addiu	$f29, $f29, 1
.trax_main.36:
	.loc	1 256 32
	j	.trax_main.16.d
	sll	$f5, $f29, 3
.trax_main.37:
	.loc	1 261 29
	blez	$9, .trax_main.59
	nop
.trax_main.38:
	move	$12, $6
.trax_main.40:
	.loc	1 46 18
	LOAD	$15, $f29, 0
	.loc	1 48 18
	LOAD	$10, $f29, 8
	LOAD	$14, $f29, 2
	.loc	1 47 18
	LOAD	$13, $f29, 7
	LOAD	$27, $f29, 1
	.loc	1 46 18
	LOAD	$26, $f29, 6
	LOAD	$24, $f29, 3
	.loc	1 55 21
	sub_s	$f8, $10, $14
	.loc	1 54 21
	sub_s	$f12, $13, $27
	.loc	1 47 18
	LOAD	$13, $f29, 4
	.loc	1 53 21
	sub_s	$f14, $26, $15
	.loc	1 60 21
	mul_s	$26, $f22, $f8
	.loc	1 60 35
	mul_s	$f0, $23, $f12
	.loc	1 61 21
	mul_s	$5, $23, $f14
	.loc	1 61 35
	mul_s	$f1, $fp, $f8
	.loc	1 48 18
	LOAD	$4, $f29, 5
	.loc	1 53 21
	sub_s	$24, $24, $15
	.loc	1 60 35
	sub_s	$10, $26, $f0
	.loc	1 54 21
	sub_s	$26, $13, $27
	.loc	1 61 35
	sub_s	$5, $5, $f1
	.loc	1 62 21
	mul_s	$f0, $fp, $f12
	.loc	1 62 35
	mul_s	$f4, $f22, $f14
	.loc	1 67 19
	mul_s	$f1, $24, $10
	.loc	1 67 33
	mul_s	$f5, $26, $5
	.loc	1 55 21
	sub_s	$4, $4, $14
	.loc	1 62 35
	sub_s	$f0, $f0, $f4
	.loc	1 67 33
	add_s	$f1, $f1, $f5
	.loc	1 67 47
	mul_s	$f4, $4, $f0
	add_s	$13, $f1, $f4
	and_m	$f1, $13, $f2
	.loc	1 11 21
	c_olt_s	$f1, $f17
	bc1t	.trax_main.55
	.loc	1 53 21
	sub_s	$15, $17, $15
.trax_main.42:
	FPINV	$13, $13
	.loc	1 54 21
	sub_s	$27, $18, $27
	.loc	1 67 19
	mul_s	$f1, $15, $10
	.loc	1 67 33
	mul_s	$f4, $27, $5
	.loc	1 55 21
	sub_s	$5, $20, $14
	.loc	1 67 33
	add_s	$f1, $f1, $f4
	.loc	1 67 47
	mul_s	$f0, $5, $f0
	add_s	$f0, $f1, $f0
	.loc	1 143 33
	mul_s	$10, $f0, $13
	.loc	1 144 13
	c_olt_s	$10, $zero
	bc1t	.trax_main.55
	.loc	1 144 25
	c_olt_s	$3, $10
.trax_main.44:
	bc1t	.trax_main.55
	nop
.trax_main.46:
	.loc	1 60 21
	mul_s	$f0, $27, $4
	.loc	1 60 35
	mul_s	$f1, $5, $26
	.loc	1 61 21
	mul_s	$5, $5, $24
	.loc	1 61 35
	mul_s	$f4, $15, $4
	.loc	1 60 35
	sub_s	$14, $f0, $f1
	.loc	1 61 35
	sub_s	$4, $5, $f4
	.loc	1 62 21
	mul_s	$5, $15, $26
	.loc	1 62 35
	mul_s	$f1, $27, $24
	.loc	1 67 19
	mul_s	$f0, $fp, $14
	.loc	1 67 33
	mul_s	$f4, $f22, $4
	.loc	1 62 35
	sub_s	$15, $5, $f1
	.loc	1 67 33
	add_s	$5, $f0, $f4
	.loc	1 67 47
	mul_s	$f0, $23, $15
	add_s	$5, $5, $f0
	.loc	1 147 35
	mul_s	$5, $5, $13
	.loc	1 148 13
	c_olt_s	$5, $zero
	bc1t	.trax_main.55
	.loc	1 148 25
	add_s	$5, $10, $5
.trax_main.48:
	.loc	1 148 29
	c_olt_s	$3, $5
	bc1t	.trax_main.55
	nop
.trax_main.50:
	.loc	1 67 19
	mul_s	$5, $f14, $14
	.loc	1 67 33
	mul_s	$4, $f12, $4
	.loc	1 67 47
	mul_s	$f0, $f8, $15
	.loc	1 67 33
	add_s	$4, $5, $4
	.loc	1 67 47
	add_s	$27, $4, $f0
	.loc	1 150 31
	mul_s	$27, $27, $13
	.loc	1 12 15
	c_ole_s	$27, $f9
	bc1t	.trax_main.55
	.loc	1 151 28
	c_ole_s	$f23, $27
.trax_main.52:
	bc1t	.trax_main.55
	c_olt_s	$27, $f23
.trax_main.54:
	FPMIN	$f23, $27, $f23
	movt	$11, $f29, $fcc0
.trax_main.55:
	addiu	$12, $12, 1
	.loc	1 261 29
	bne	$12, $9, .trax_main.40
	addiu	$f29, $f29, 11
.trax_main.59:
	.loc	1 275 23
	beqz	$f25, .trax_main.64
	sll	$9, $f25, 3
.trax_main.61:
	addu	$9, $f24, $9
	.loc	1 278 23
	lw	$10, -4($9)
	.loc	1 278 31
	c_olt_s	$10, $f23
	bc1f	.trax_main.59
	addiu	$f25, $f25, -1
.trax_main.62:
	.loc	1 281 22
	j	.trax_main.16
	lw	$f29, -8($9)
.trax_main.64:
	.loc	1 397 23
	bgez	$11, .trax_main.66
	nop
.trax_main.65:
	lw	$24, 52($sp)
	.loc	1 398 43
	mul_s	$f12, $1, $24
	lw	$f0, 48($sp)
	.loc	1 399 43
	mul_s	$f10, $8, $f0
	lw	$f1, 44($sp)
	.loc	1 400 43
	mul_s	$f14, $19, $f1
	.loc	1 398 43
	add_s	$7, $7, $f12
	.loc	1 399 43
	add_s	$f27, $f27, $f10
	.loc	1 400 43
	add_s	$f13, $f13, $f14
	lw	$9, 60($sp)
	move	$13, $f28
	move	$26, $22
	lw	$27, 56($sp)
	lw	$f8, 12($sp)
	lw	$f15, 64($sp)
	j	.trax_main.112
	lw	$f16, 68($sp)
.trax_main.66:
	.loc	1 47 18
	LOAD	$f14, $11, 4
	LOAD	$f12, $11, 1
	.loc	1 48 18
	LOAD	$f15, $11, 8
	LOAD	$9, $11, 2
	LOAD	$10, $11, 5
	.loc	1 47 18
	LOAD	$12, $11, 7
	.loc	1 46 18
	LOAD	$13, $11, 6
	LOAD	$14, $11, 0
	LOAD	$15, $11, 3
	.loc	1 54 21
	sub_s	$f4, $f14, $f12
	.loc	1 55 21
	sub_s	$f15, $f15, $9
	sub_s	$10, $10, $9
	.loc	1 54 21
	sub_s	$f12, $12, $f12
	.loc	1 53 21
	sub_s	$f14, $13, $14
	sub_s	$9, $15, $14
	.loc	1 60 21
	mul_s	$12, $f4, $f15
	.loc	1 60 35
	mul_s	$13, $10, $f12
	.loc	1 61 21
	mul_s	$f16, $10, $f14
	.loc	1 61 35
	mul_s	$10, $9, $f15
	.loc	1 60 35
	sub_s	$f5, $12, $13
	.loc	1 61 35
	sub_s	$f8, $f16, $10
	.loc	1 62 21
	mul_s	$f12, $9, $f12
	.loc	1 62 35
	mul_s	$f14, $f4, $f14
	.loc	1 67 19
	mul_s	$9, $f5, $f5
	.loc	1 67 33
	mul_s	$10, $f8, $f8
	.loc	1 62 35
	sub_s	$f12, $f12, $f14
	.loc	1 67 33
	add_s	$f14, $9, $10
	.loc	1 67 47
	mul_s	$f16, $f12, $f12
	add_s	$f15, $f14, $f16
	FPINVSQRT	$f14, $f15
	.loc	1 72 13
	mul_s	$f21, $f5, $f14
	.loc	1 73 13
	mul_s	$f20, $f8, $f14
	.loc	1 67 19
	mul_s	$f15, $f21, $fp
	.loc	1 67 33
	mul_s	$9, $f20, $f22
	.loc	1 74 13
	mul_s	$21, $f12, $f14
	.loc	1 67 33
	add_s	$f14, $f15, $9
	.loc	1 67 47
	mul_s	$f16, $21, $23
	add_s	$f15, $f14, $f16
	.loc	1 404 36
	c_olt_s	$zero, $f15
	bc1f	.trax_main.69
	nop
.trax_main.68:
	mul_s	$f21, $f21, $f19
	mul_s	$f20, $f20, $f19
	mul_s	$21, $21, $f19
.trax_main.69:
	.loc	1 406 34
	mul_s	$f14, $f23, $fp
	.loc	1 407 34
	mul_s	$f15, $f23, $f22
	.loc	1 406 34
	add_s	$17, $17, $f14
	.loc	1 407 34
	add_s	$18, $18, $f15
	.loc	1 408 34
	mul_s	$f14, $f23, $23
	lw	$13, 72($sp)
	.loc	1 53 21
	sub_s	$f8, $13, $17
	move	$13, $f28
	.loc	1 54 21
	sub_s	$f12, $13, $18
	.loc	1 408 34
	add_s	$20, $20, $f14
	.loc	1 67 19
	mul_s	$9, $f8, $f8
	.loc	1 67 33
	mul_s	$10, $f12, $f12
	move	$26, $22
	.loc	1 55 21
	sub_s	$f14, $26, $20
	.loc	1 67 33
	add_s	$f16, $9, $10
	.loc	1 67 47
	mul_s	$9, $f14, $f14
	add_s	$9, $f16, $9
	FPINVSQRT	$f15, $9
	.loc	1 413 34
	FPSQRT	$fp, $9
	.loc	1 72 13
	mul_s	$f22, $f8, $f15
	.loc	1 73 13
	mul_s	$f23, $f12, $f15
	.loc	1 67 19
	mul_s	$9, $f21, $f22
	.loc	1 67 33
	mul_s	$10, $f20, $f23
	.loc	1 74 13
	mul_s	$f24, $f14, $f15
	.loc	1 67 33
	add_s	$9, $9, $10
	.loc	1 67 47
	mul_s	$10, $21, $f24
	add_s	$23, $9, $10
	.loc	1 419 19
	c_olt_s	$zero, $23
	bc1t	.trax_main.71.d
	FPINV	$f25, $f22
.trax_main.70:
	lw	$f15, 64($sp)
	j	.trax_main.107
	lw	$f16, 68($sp)
.trax_main.71:
	FPINV	$f25, $f22
.trax_main.71.d:
	FPINV	$f29, $f23
	FPINV	$f30, $f24
	.loc	1 416 46
	mul_s	$9, $f3, $f21
	.loc	1 417 46
	mul_s	$10, $f3, $f20
	.loc	1 418 46
	mul_s	$14, $f3, $21
	.loc	1 416 46
	add_s	$9, $17, $9
	.loc	1 417 46
	add_s	$12, $18, $10
	.loc	1 418 46
	add_s	$22, $20, $14
	.loc	1 295 11
	sw	$zero, 704($sp)
	move	$f28, $f18
.trax_main.72:
	sll	$10, $f28, 2
.trax_main.72.d:
	addu	$27, $25, $10
	.loc	1 297 26
	lw	$10, -4($27)
	sll	$10, $10, 3
	.loc	1 174 29
	addu	$f12, $f11, $10
	.loc	1 178 20
	LOAD	$10, $f12, 0
	.loc	1 179 19
	LOAD	$14, $f12, 3
	.loc	1 178 31
	sub_s	$10, $10, $9
	.loc	1 179 30
	sub_s	$14, $14, $9
	.loc	1 178 43
	mul_s	$10, $10, $f25
	.loc	1 179 42
	mul_s	$15, $14, $f25
	FPMIN	$14, $15, $10
	FPMAX	$15, $10, $15
	FPMAX	$10, $14, $zero
	FPMIN	$14, $15, $fp
	.loc	1 186 14
	c_olt_s	$14, $10
	bc1t	.trax_main.78
	nop
.trax_main.74:
	.loc	1 189 20
	LOAD	$15, $f12, 1
	.loc	1 190 19
	LOAD	$24, $f12, 4
	.loc	1 189 31
	sub_s	$15, $15, $12
	.loc	1 190 30
	sub_s	$24, $24, $12
	.loc	1 189 43
	mul_s	$15, $15, $f29
	.loc	1 190 42
	mul_s	$4, $24, $f29
	FPMIN	$24, $4, $15
	FPMAX	$15, $15, $4
	FPMAX	$10, $24, $10
	FPMIN	$14, $15, $14
	.loc	1 197 14
	c_olt_s	$14, $10
	bc1t	.trax_main.78
	nop
.trax_main.76:
	.loc	1 200 20
	LOAD	$15, $f12, 2
	.loc	1 201 19
	LOAD	$24, $f12, 5
	.loc	1 200 31
	sub_s	$15, $15, $22
	.loc	1 201 30
	sub_s	$24, $24, $22
	.loc	1 200 43
	mul_s	$15, $15, $f30
	.loc	1 201 42
	mul_s	$4, $24, $f30
	FPMIN	$24, $4, $15
	FPMAX	$15, $15, $4
	FPMAX	$10, $24, $10
	FPMIN	$14, $15, $14
	.loc	1 208 14
	c_olt_s	$14, $10
	bc1f	.trax_main.79
	nop
.trax_main.78:
	.loc	1 300 57
	j	.trax_main.103
	addiu	$f28, $f28, -1
.trax_main.79:
	.loc	1 302 23
	LOAD	$f8, $f12, 6
	.loc	1 304 21
	bgez	$f8, .trax_main.81
	LOAD	$f31, $f12, 7
.trax_main.80:
	addiu	$10, $f31, 1
	.loc	1 305 19
	sw	$10, -4($27)
	.loc	1 306 19
	sw	$f31, 0($27)
	j	.trax_main.103
	addiu	$f28, $f28, 1
.trax_main.81:
	.loc	1 309 29
	blez	$f8, .trax_main.102
	nop
.trax_main.82:
	move	$f12, $6
.trax_main.84:
	.loc	1 46 18
	LOAD	$f5, $f31, 0
	.loc	1 48 18
	LOAD	$10, $f31, 8
	LOAD	$f15, $f31, 2
	.loc	1 47 18
	LOAD	$15, $f31, 7
	LOAD	$f4, $f31, 1
	.loc	1 46 18
	LOAD	$5, $f31, 6
	LOAD	$14, $f31, 3
	.loc	1 55 21
	sub_s	$f14, $10, $f15
	.loc	1 54 21
	sub_s	$27, $15, $f4
	.loc	1 47 18
	LOAD	$24, $f31, 4
	.loc	1 53 21
	sub_s	$16, $5, $f5
	.loc	1 60 21
	mul_s	$5, $f23, $f14
	.loc	1 60 35
	mul_s	$10, $f24, $27
	.loc	1 61 21
	mul_s	$f0, $f24, $16
	.loc	1 61 35
	mul_s	$f26, $f22, $f14
	.loc	1 48 18
	LOAD	$f1, $f31, 5
	.loc	1 53 21
	sub_s	$15, $14, $f5
	.loc	1 60 35
	sub_s	$14, $5, $10
	.loc	1 54 21
	sub_s	$5, $24, $f4
	.loc	1 61 35
	sub_s	$f0, $f0, $f26
	.loc	1 62 21
	mul_s	$24, $f22, $27
	.loc	1 62 35
	mul_s	$f16, $f23, $16
	.loc	1 67 19
	mul_s	$f26, $15, $14
	.loc	1 67 33
	mul_s	$4, $5, $f0
	.loc	1 55 21
	sub_s	$10, $f1, $f15
	.loc	1 62 35
	sub_s	$f1, $24, $f16
	.loc	1 67 33
	add_s	$4, $f26, $4
	.loc	1 67 47
	mul_s	$f16, $10, $f1
	add_s	$24, $4, $f16
	and_m	$4, $24, $f2
	.loc	1 11 21
	c_olt_s	$4, $f17
	bc1t	.trax_main.99
	.loc	1 53 21
	sub_s	$f5, $9, $f5
.trax_main.86:
	FPINV	$f26, $24
	.loc	1 54 21
	sub_s	$24, $12, $f4
	.loc	1 67 19
	mul_s	$4, $f5, $14
	.loc	1 67 33
	mul_s	$f0, $24, $f0
	.loc	1 55 21
	sub_s	$14, $22, $f15
	.loc	1 67 33
	add_s	$4, $4, $f0
	.loc	1 67 47
	mul_s	$f0, $14, $f1
	add_s	$4, $4, $f0
	.loc	1 143 33
	mul_s	$f4, $4, $f26
	.loc	1 144 13
	c_olt_s	$f4, $zero
	bc1t	.trax_main.99
	.loc	1 144 25
	c_olt_s	$3, $f4
.trax_main.88:
	bc1t	.trax_main.99
	nop
.trax_main.90:
	.loc	1 60 21
	mul_s	$f0, $24, $10
	.loc	1 60 35
	mul_s	$4, $14, $5
	.loc	1 61 21
	mul_s	$f1, $14, $15
	.loc	1 61 35
	mul_s	$f15, $f5, $10
	.loc	1 60 35
	sub_s	$10, $f0, $4
	.loc	1 61 35
	sub_s	$14, $f1, $f15
	.loc	1 62 21
	mul_s	$5, $f5, $5
	.loc	1 62 35
	mul_s	$15, $24, $15
	.loc	1 67 19
	mul_s	$4, $f22, $10
	.loc	1 67 33
	mul_s	$f0, $f23, $14
	.loc	1 62 35
	sub_s	$15, $5, $15
	.loc	1 67 33
	add_s	$24, $4, $f0
	.loc	1 67 47
	mul_s	$4, $f24, $15
	add_s	$24, $24, $4
	.loc	1 147 35
	mul_s	$24, $24, $f26
	.loc	1 148 13
	c_olt_s	$24, $zero
	bc1t	.trax_main.99
	.loc	1 148 25
	add_s	$24, $f4, $24
.trax_main.92:
	.loc	1 148 29
	c_olt_s	$3, $24
	bc1t	.trax_main.99
	nop
.trax_main.94:
	.loc	1 67 19
	mul_s	$24, $16, $10
	.loc	1 67 33
	mul_s	$14, $27, $14
	.loc	1 67 47
	mul_s	$15, $f14, $15
	.loc	1 67 33
	add_s	$14, $24, $14
	.loc	1 67 47
	add_s	$10, $14, $15
	.loc	1 150 31
	mul_s	$10, $10, $f26
	.loc	1 12 15
	c_ole_s	$10, $f9
	bc1t	.trax_main.99
	.loc	1 151 28
	c_ole_s	$fp, $10
.trax_main.96:
	bc1t	.trax_main.99.d
	addiu	$f12, $f12, 1
.trax_main.98:
	lw	$f15, 64($sp)
	j	.trax_main.107
	lw	$f16, 68($sp)
.trax_main.99:
	addiu	$f12, $f12, 1
.trax_main.99.d:
	.loc	1 309 29
	bne	$f12, $f8, .trax_main.84
	addiu	$f31, $f31, 11
.trax_main.102:
	addiu	$f28, $f28, -1
.trax_main.103:
	.loc	1 296 17
	bgtz	$f28, .trax_main.72.d
	sll	$10, $f28, 2
.trax_main.105:
	.loc	1 409 49
	LOAD	$14, $11, 10
	lw	$f16, 68($sp)
	mul	$14, $14, $f16
	lw	$f15, 64($sp)
	addu	$9, $f15, $14
	.loc	1 46 18
	LOAD	$14, $9, 4
	.loc	1 47 18
	LOAD	$12, $9, 5
	.loc	1 48 18
	LOAD	$9, $9, 6
	.loc	1 422 47
	mul_s	$24, $1, $14
	.loc	1 423 47
	mul_s	$14, $8, $12
	.loc	1 424 47
	mul_s	$10, $19, $9
	.loc	1 422 54
	mul_s	$27, $24, $23
	.loc	1 423 54
	mul_s	$24, $14, $23
	.loc	1 424 54
	mul_s	$12, $10, $23
	.loc	1 422 54
	add_s	$7, $7, $27
	.loc	1 423 54
	add_s	$f27, $f27, $24
	.loc	1 424 54
	add_s	$f13, $f13, $12
.trax_main.107:
	sll	$14, $f10, 13
	.loc	1 338 15
	xor_m	$14, $f10, $14
	srl_m	$15, $14, 17
	.loc	1 339 15
	xor_m	$14, $14, $15
	sll	$15, $14, 5
	.loc	1 340 15
	xor_m	$9, $14, $15
	sll	$12, $9, 13
	.loc	1 338 15
	xor_m	$10, $9, $12
	srl_m	$12, $10, 17
	.loc	1 339 15
	xor_m	$10, $10, $12
	sll	$12, $10, 5
	.loc	1 340 15
	xor_m	$f10, $10, $12
	srl_m	$4, $9, 8
	srl_m	$12, $f10, 8
	.loc	1 342 30
	cvt_s_w	$4, $4
	cvt_s_w	$12, $12
	mul_s	$4, $4, $f7
	mul_s	$14, $12, $f7
	mul_s	$5, $f6, $4
	mul_s	$14, $f6, $14
	sub_s	$f8, $5, $3
	sub_s	$f12, $14, $3
	.loc	1 365 17
	mul_s	$14, $f8, $f8
	.loc	1 365 25
	mul_s	$24, $f12, $f12
	add_s	$f14, $14, $24
	.loc	1 366 19
	c_ole_s	$3, $f14
	bc1t	.trax_main.107
	.loc	1 371 15
	and_m	$10, $f21, $f2
.trax_main.109:
	lw	$9, 60($sp)
	c_olt_s	$9, $10
	move	$10, $6
	movt	$10, $3, $fcc0
	move	$12, $3
	movt	$12, $6, $fcc0
	.loc	1 60 21
	mul_s	$14, $10, $21
	mul_s	$15, $zero, $f20
	mul_s	$24, $zero, $f21
	.loc	1 61 35
	mul_s	$4, $12, $21
	.loc	1 60 35
	sub_s	$27, $14, $15
	.loc	1 61 35
	sub_s	$15, $24, $4
	.loc	1 62 21
	mul_s	$12, $12, $f20
	.loc	1 62 35
	mul_s	$14, $10, $f21
	.loc	1 67 19
	mul_s	$10, $27, $27
	.loc	1 67 33
	mul_s	$24, $15, $15
	.loc	1 62 35
	sub_s	$5, $12, $14
	.loc	1 67 33
	add_s	$10, $10, $24
	.loc	1 67 47
	mul_s	$12, $5, $5
	sub_s	$14, $3, $f14
	add_s	$10, $10, $12
	.loc	1 367 22
	FPSQRT	$12, $14
	FPINVSQRT	$10, $10
	LOAD	$11, $11, 10
	mul_s	$f5, $f3, $f21
	mul_s	$f4, $f3, $f20
	mul_s	$f14, $f3, $21
	mul	$11, $11, $f16
	addu	$24, $f15, $11
	LOAD	$11, $24, 4
	LOAD	$14, $24, 5
	LOAD	$24, $24, 6
	add_s	$17, $17, $f5
	mul_s	$1, $1, $11
	mul_s	$8, $8, $14
	mul_s	$19, $19, $24
	add_s	$18, $18, $f4
	.loc	1 378 41
	mul_s	$11, $f21, $12
	.loc	1 72 13
	mul_s	$14, $27, $10
	.loc	1 74 13
	mul_s	$27, $5, $10
	.loc	1 73 13
	mul_s	$10, $15, $10
	.loc	1 60 21
	mul_s	$5, $f20, $27
	.loc	1 60 35
	mul_s	$4, $21, $10
	.loc	1 61 21
	mul_s	$15, $21, $14
	.loc	1 61 35
	mul_s	$24, $f21, $27
	.loc	1 60 35
	sub_s	$5, $5, $4
	.loc	1 61 35
	sub_s	$24, $15, $24
	.loc	1 62 21
	mul_s	$15, $f21, $10
	.loc	1 62 35
	mul_s	$f1, $f20, $14
	.loc	1 378 20
	mul_s	$f0, $14, $f8
	.loc	1 378 30
	mul_s	$f4, $5, $f12
	.loc	1 379 20
	mul_s	$5, $10, $f8
	.loc	1 379 30
	mul_s	$4, $24, $f12
	.loc	1 62 35
	sub_s	$10, $15, $f1
	.loc	1 378 30
	add_s	$f0, $f0, $f4
	.loc	1 379 30
	add_s	$5, $5, $4
	.loc	1 379 41
	mul_s	$f1, $f20, $12
	.loc	1 380 20
	mul_s	$14, $27, $f8
	.loc	1 380 30
	mul_s	$15, $10, $f12
	.loc	1 378 41
	add_s	$10, $f0, $11
	.loc	1 379 41
	add_s	$11, $5, $f1
	.loc	1 380 30
	add_s	$14, $14, $15
	.loc	1 380 41
	mul_s	$15, $21, $12
	.loc	1 67 19
	mul_s	$f0, $10, $10
	.loc	1 67 33
	mul_s	$f4, $11, $11
	.loc	1 380 41
	add_s	$12, $14, $15
	.loc	1 67 33
	add_s	$15, $f0, $f4
	.loc	1 67 47
	mul_s	$27, $12, $12
	add_s	$20, $20, $f14
	add_s	$27, $15, $27
	addiu	$2, $2, 1
	FPINVSQRT	$24, $27
	.loc	1 72 13
	mul_s	$fp, $10, $24
	.loc	1 73 13
	mul_s	$f22, $11, $24
	lw	$27, 56($sp)
	.loc	1 394 29
	beq	$2, $27, .trax_main.111
	.loc	1 74 13
	mul_s	$23, $12, $24
.trax_main.110:
	move	$22, $26
	move	$f28, $13
	sw	$27, 56($sp)
	sw	$9, 60($sp)
	sw	$f15, 64($sp)
	.loc	1 394 29
	j	.trax_main.9
	sw	$f16, 68($sp)
.trax_main.111:
	lw	$f8, 12($sp)
.trax_main.112:
	.loc	1 467 22
	add_s	$f8, $f8, $7
	lw	$f31, 16($sp)
	.loc	1 468 22
	add_s	$f31, $f31, $f27
	lw	$f28, 20($sp)
	.loc	1 469 22
	add_s	$f28, $f28, $f13
	lw	$f12, 4($sp)
	addiu	$f12, $f12, 1
	lw	$15, 8($sp)
	lw	$12, 40($sp)
	.loc	1 457 25
	beq	$f12, $12, .trax_main.114
	addiu	$15, $15, 6271
.trax_main.113:
	sw	$f16, 68($sp)
	sw	$f15, 64($sp)
	sw	$9, 60($sp)
	sw	$27, 56($sp)
	sw	$f28, 20($sp)
	sw	$f31, 16($sp)
	sw	$f8, 12($sp)
	sw	$f12, 4($sp)
	move	$f28, $13
	j	.trax_main.6
	move	$22, $26
.trax_main.114:
	lw	$8, 28($sp)
.trax_main.115:
	.loc	1 471 34
	div_s	$10, $f8, $8
	.loc	1 85 13
	c_olt_s	$10, $zero
	bc1t	.trax_main.118
	move	$f12, $6
.trax_main.117:
	FPMIN	$f12, $3, $10
.trax_main.118:
	.loc	1 472 34
	div_s	$11, $f31, $8
	lw	$f10, 0($sp)
	lw	$19, 36($sp)
	mul	$10, $f10, $19
	lw	$7, 32($sp)
	.loc	1 439 37
	addu	$10, $7, $10
	.loc	1 85 13
	c_olt_s	$11, $zero
	bc1f	.trax_main.120
	.loc	1 440 33
	STORE	$10, $f12, 0
.trax_main.119:
	.loc	1 85 13
	j	.trax_main.121
	move	$11, $6
.trax_main.120:
	FPMIN	$11, $3, $11
.trax_main.121:
	.loc	1 441 33
	STORE	$10, $11, 1
	.loc	1 473 34
	div_s	$11, $f28, $8
	.loc	1 85 13
	c_olt_s	$11, $zero
	bc1f	.trax_main.123
	nop
.trax_main.122:
	j	.trax_main.124
	move	$11, $6
.trax_main.123:
	FPMIN	$11, $3, $11
.trax_main.124:
	.loc	1 442 33
	STORE	$10, $11, 2
	.loc	1 451 77
	ATOMIC_INC	$f12, $zero
	lw	$11, 24($sp)
	.loc	1 451 49
	slt	$10, $f12, $11
	beqz	$10, .trax_main.127
	sw	$f12, 0($sp)
.trax_main.125:
	lw	$2, 188($sp)
	lw	$f12, 0($sp)
	move	$22, $26
	move	$f28, $13
	sw	$11, 24($sp)
	sw	$8, 28($sp)
	sw	$7, 32($sp)
	sw	$19, 36($sp)
	sw	$27, 56($sp)
	sw	$9, 60($sp)
	sw	$f15, 64($sp)
	j	.trax_main.3
	sw	$f16, 68($sp)
.trax_main.127:
	jr	$ra
	addiu	$sp, $sp, 960
.TRaX_INIT:
