	.file	1 "tests/golden/asm/guards.c"
main:
trax_main:
.trax_main.0:
	.loc	1 19 18
	LOADIMM	$f12, 1000
	.loc	1 16 23
	LOADIMM	$f18, 100
	.loc	1 14 25
	LOADIMM	$11, 0
	move	$3, $11
.trax_main.1:
	.loc	1 15 17
	LOAD	$f17, $11, 0
	.loc	1 16 18
	beqz	$f17, .trax_main.6
	nop
.trax_main.3:
	.loc	1 16 23
	move	$at, $f17
	div	$zero, $f18, $f17
	mflo	$8
	.loc	1 16 33
	slti	$8, $8, 11
	bnez	$8, .trax_main.6
	nop
.trax_main.5:
	addiu	$3, $3, 1
.trax_main.6:
	.loc	1 18 18
	beqz	$f17, .trax_main.9
	nop
.trax_main.8:
	.loc	1 19 18
	div	$zero, $f12, $f17
	mflo	$8
	.loc	1 19 13
	addu	$3, $3, $8
.trax_main.9:
	addiu	$11, $11, 1
	.loc	1 14 25
	slti	$8, $11, 4
	bnez	$8, .trax_main.1
	LOAD	$8, $zero, 41
.trax_main.12:
	LOAD	$9, $zero, 40
	.loc	1 21 25
	blez	$8, .trax_main.18
	LOAD	$10, $zero, 1
.trax_main.13:
	LOADIMM	$f17, 0
.trax_main.15:
	.loc	1 22 14
	LOAD	$11, $9, 5
	addiu	$f17, $f17, 1
	addu	$11, $11, $10
	.loc	1 21 25
	bne	$f17, $8, .trax_main.15
	.loc	1 22 9
	addu	$3, $3, $11
.trax_main.18:
	.loc	1 23 14
	beqz	$9, .trax_main.21
	nop
.trax_main.20:
	.loc	1 24 14
	LOAD	$9, $9, 7
	.loc	1 24 9
	addu	$3, $3, $9
.trax_main.21:
	.loc	1 25 14
	bltz	$8, .trax_main.26
	.loc	1 25 23
	slti	$9, $8, 4
.trax_main.23:
	beqz	$9, .trax_main.26
	.loc	1 26 14
	LOADIMM	$9, table
.trax_main.25:
	sll	$10, $8, 2
	addu	$9, $9, $10
	lw	$9, 0($9)
	.loc	1 26 9
	addu	$3, $3, $9
.trax_main.26:
	.loc	1 27 5
	PRINT	$3
	jr	$ra
	nop
table:
	.4byte	1
	.4byte	2
	.4byte	3
	.4byte	4
.TRaX_INIT:
