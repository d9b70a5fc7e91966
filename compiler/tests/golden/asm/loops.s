	.file	1 "tests/golden/asm/loops.c"
main:
trax_main:
.trax_main.0:
	.loc	1 8 39
	LOAD	$f6, $zero, 9
	.loc	1 8 22
	LOAD	$12, $zero, 8
	.loc	1 11 52
	LOAD	$f11, $zero, 3
	.loc	1 14 16
	LOADIMM	$3, 1
	LOADIMM	$7, 3
	.loc	1 10 25
	blez	$f6, .trax_main.2
	LOADIMM	$f16, 1069547520
.trax_main.1:
	LOADIMM	$27, 0
	j	.trax_main.3
	move	$2, $27
.trax_main.2:
	j	.trax_main.6
	LOADIMM	$27, 0
.trax_main.3:
	.loc	1 11 31
	LOAD	$8, $12, 2
	addiu	$2, $2, 1
	addiu	$12, $12, 7
	mul_s	$8, $8, $f16
	.loc	1 11 52
	add_s	$8, $8, $f11
	.loc	1 10 25
	bne	$2, $f6, .trax_main.3
	.loc	1 11 52
	add_s	$27, $27, $8
.trax_main.6:
	.loc	1 12 17
	PRINT	$27
	LOAD	$f7, $zero, 10
	.loc	1 14 16
	LOADIMM	$8, 1
	slt	$8, $8, $f7
	beqz	$8, .trax_main.8
	LOADIMM	$f14, 0
.trax_main.7:
	j	.trax_main.9.d
	andi	$8, $f7, 1
.trax_main.8:
	j	.trax_main.15
	LOADIMM	$f14, 0
.trax_main.9:
	andi	$8, $f7, 1
.trax_main.9.d:
	.loc	1 15 18
	beqz	$8, .trax_main.11
	mul	$8, $f7, $7
.trax_main.10:
	.loc	1 15 31
	j	.trax_main.12
	addiu	$f7, $8, 1
.trax_main.11:
	sra_m	$f7, $f7, 1
.trax_main.12:
	.loc	1 14 16
	slt	$8, $3, $f7
	bnez	$8, .trax_main.9
	addiu	$f14, $f14, 1
.trax_main.15:
	.loc	1 18 17
	PRINT	$f14
	jr	$ra
	nop
.TRaX_INIT:
