	.file	1 "tests/golden/asm/arith.c"
	#@inline	1 ops 1 26 17 0
	#@inline	2 udiv 1 28 22 0
	#@inline	3 divmod 1 27 17 0
	#@inline	4 by_const 1 29 17 0
main:
trax_main:
.trax_main.0:
	.loc	1 26 21
	LOAD	$11, $zero, 1
	.loc	1 26 34
	LOAD	$8, $zero, 2
	.loc	1 16 33	#@in 1
	LOADIMM	$9, 4
	negu	$9, $9
	.loc	1 9 14	#@in 1
	addiu	$2, $11, 100
	.loc	1 9 26	#@in 1
	addiu	$4, $8, -7
	.loc	1 9 13	#@in 1
	subu	$3, $2, $4
	.loc	1 10 10	#@in 1
	andi	$3, $3, 4080
	.loc	1 10 9	#@in 1
	ori	$3, $3, 3
	.loc	1 11 5	#@in 1
	xori	$2, $3, 85
	.loc	1 12 10	#@in 1
	sll	$4, $11, 3
	.loc	1 12 5	#@in 1
	addu	$2, $2, $4
	.loc	1 13 10	#@in 1
	sra_m	$4, $8, 2
	.loc	1 15 16	#@in 1
	andi	$27, $8, 31
	.loc	1 13 5	#@in 1
	subu	$3, $2, $4
	.loc	1 14 16	#@in 1
	srl_m	$5, $11, 5
	.loc	1 15 10	#@in 1
	andi	$4, $27, 31
	.loc	1 14 5	#@in 1
	addu	$2, $3, $5
	.loc	1 15 10	#@in 1
	sllv	$4, $11, $4
	.loc	1 16 17	#@in 1
	slti	$3, $11, 12
	.loc	1 15 5	#@in 1
	addu	$2, $2, $4
	.loc	1 16 17	#@in 1
	move	$4, $3
	.loc	1 16 28	#@in 1
	slt	$27, $9, $8
	.loc	1 16 12	#@in 1
	addu	$26, $2, $4
	.loc	1 16 28	#@in 1
	xori	$1, $27, 1
	.loc	1 16 12	#@in 1
	addu	$27, $26, $1
	.loc	1 26 5
	PRINT	$27
	LOAD	$8, $zero, 4
	.loc	1 20 48	#@in 2
	srl_m	$25, $11, 1
	.loc	1 20 56	#@in 2
	srl_m	$24, $11, 1
	LOADIMM	$15, 1717986919
	.loc	1 19 35	#@in 3
	div	$zero, $11, $8
	LOADIMM	$14, 1431655766
	.loc	1 20 56	#@in 2
	sltu	$10, $11, $8
	xori	$12, $10, 1
	srl_m	$13, $8, 31
	.loc	1 20 48	#@in 2
	sltu	$7, $11, $8
	LOADIMM	$10, 3
	xori	$7, $7, 1
	srl_m	$f0, $8, 31
	LOADIMM	$9, -858993459
	.loc	1 19 35	#@in 3
	mflo	$f6
	.loc	1 19 43	#@in 3
	mfhi	$f8
	.loc	1 19 35	#@in 3
	addu	$f7, $f6, $f8
	.loc	1 27 5
	PRINT	$f7
	.loc	1 20 48	#@in 2
	div	$zero, $25, $8
	mflo	$f1
	.loc	1 20 56	#@in 2
	div	$zero, $24, $8
	.loc	1 20 48	#@in 2
	sll	$f3, $f1, 1
	mul	$f5, $f3, $8
	subu	$f7, $11, $f5
	sltu	$f9, $f7, $8
	addiu	$f14, $f3, 1
	subu	$25, $f14, $f9
	movn	$25, $7, $f0
	.loc	1 20 56	#@in 2
	mflo	$4
	sll	$6, $4, 1
	mul	$f0, $6, $8
	mult	$11, $15
	subu	$f3, $11, $f0
	mfhi	$2
	sltu	$f6, $f3, $8
	addiu	$f11, $6, 1
	mult	$11, $14
	subu	$f15, $f11, $f6
	mfhi	$3
	movn	$f15, $12, $13
	srl_m	$5, $3, 31
	mul	$8, $f15, $8
	sra_m	$f1, $2, 2
	addu	$5, $3, $5
	subu	$f9, $11, $8
	srl_m	$f5, $f1, 31
	mul	$f0, $5, $10
	.loc	1 20 48	#@in 2
	addu	$f10, $25, $f9
	addu	$7, $f1, $f5
	subu	$f1, $11, $f0
	multu	$11, $9
	.loc	1 28 5
	PRINT	$f10
	.loc	1 21 30	#@in 4
	addu	$f2, $7, $f1
	mfhi	$f0
	.loc	1 29 5
	PRINT	$f2
	srl_m	$f1, $f0, 3
	.loc	1 30 5
	PRINT	$f1
	jr	$ra
	nop
.TRaX_INIT:
