	.file	1 "tests/golden/asm/loops.c"
main:
trax_main:
.trax_main.0:
	.loc	1 8 33
	LOAD	$f4, $zero, 9
	.loc	1 8 16
	LOAD	$12, $zero, 8
	.loc	1 11 46
	LOAD	$f9, $zero, 3
	LOADIMM	$5, 3
	.loc	1 10 25
	blez	$f4, .trax_main.2
	LOADIMM	$f13, 1069547520
.trax_main.1:
	LOADIMM	$26, 0
	j	.trax_main.3
	move	$1, $26
.trax_main.2:
	j	.trax_main.6
	LOADIMM	$26, 0
.trax_main.3:
	.loc	1 11 14
	LOAD	$f18, $12, 2
	addiu	$1, $1, 1
	addiu	$12, $12, 7
	mul_s	$f19, $f18, $f13
	add_s	$f19, $f19, $f9
	.loc	1 10 25
	bne	$1, $f4, .trax_main.3
	.loc	1 11 9
	add_s	$26, $26, $f19
.trax_main.6:
	.loc	1 12 5
	PRINT	$26
	LOAD	$f6, $zero, 10
	.loc	1 14 16
	slti	$8, $f6, 2
	beqz	$8, .trax_main.9
	LOADIMM	$f12, 0
.trax_main.8:
	j	.trax_main.15
	LOADIMM	$f12, 0
.trax_main.9:
	andi	$8, $f6, 1
	.loc	1 15 13
	beqz	$8, .trax_main.11
	mul	$8, $f6, $5
.trax_main.10:
	j	.trax_main.12
	addiu	$f6, $8, 1
.trax_main.11:
	sra_m	$f6, $f6, 1
.trax_main.12:
	.loc	1 14 16
	slti	$8, $f6, 2
	beqz	$8, .trax_main.9
	addiu	$f12, $f12, 1
.trax_main.15:
	.loc	1 18 5
	PRINT	$f12
	jr	$ra
	nop
.TRaX_INIT:
