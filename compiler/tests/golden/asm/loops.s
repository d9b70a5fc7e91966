	.file	1 "tests/golden/asm/loops.c"
main:
trax_main:
.trax_main.0:
	.loc	1 8 33
	LOAD	$f11, $zero, 9
	.loc	1 8 16
	LOAD	$11, $zero, 8
	LOADIMM	$f16, 7
	.loc	1 11 46
	LOAD	$f8, $zero, 3
	mul	$f17, $f11, $f16
	addu	$f17, $11, $f17
	LOADIMM	$7, 3
	LOADIMM	$f14, 1069547520
	addiu	$f10, $f17, -7
	.loc	1 10 25
	bgtz	$f11, .trax_main.3
	LOADIMM	$2, 0
.trax_main.2:
	j	.trax_main.6
	LOADIMM	$2, 0
.trax_main.3:
	.loc	1 11 14
	LOAD	$8, $11, 2
	mul_s	$8, $8, $f14
	add_s	$8, $8, $f8
	.loc	1 11 9
	add_s	$2, $2, $8
	.loc	1 10 25
	bne	$11, $f10, .trax_main.3
	addiu	$11, $11, 7
.trax_main.6:
	.loc	1 12 5
	PRINT	$2
	LOAD	$f8, $zero, 10
	.loc	1 14 16
	slti	$8, $f8, 2
	beqz	$8, .trax_main.9
	LOADIMM	$f14, 0
.trax_main.8:
	j	.trax_main.15
	LOADIMM	$f14, 0
.trax_main.9:
	andi	$8, $f8, 1
	.loc	1 15 13
	beqz	$8, .trax_main.11
	mul	$8, $f8, $7
.trax_main.10:
	j	.trax_main.12
	addiu	$f8, $8, 1
.trax_main.11:
	sra_m	$f8, $f8, 1
.trax_main.12:
	.loc	1 14 16
	slti	$8, $f8, 2
	beqz	$8, .trax_main.9
	addiu	$f14, $f14, 1
.trax_main.15:
	.loc	1 18 5
	PRINT	$f14
	jr	$ra
	nop
.TRaX_INIT:
