	.file	1 "tests/golden/asm/structs.c"
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -32
	.loc	1 21 13
	LOAD	$7, $zero, 3
	LOADIMM	$f18, 1
	.loc	1 22 25
	blez	$7, .trax_main.2
	.loc	1 20 29
	negu	$f13, $f18
.trax_main.1:
	.loc	1 22 25
	LOADIMM	$13, 0
	LOADIMM	$26, 1900671690
	move	$4, $13
	j	.trax_main.3
	move	$5, $f13
.trax_main.2:
	LOADIMM	$26, 1900671690
	LOADIMM	$4, 0
	j	.trax_main.6
	move	$5, $f13
.trax_main.3:
	.loc	1 23 20
	LOAD	$9, $13, 100
	addiu	$8, $13, 1
	c_olt_s	$9, $26
	FPMIN	$26, $9, $26
	movt	$5, $13, $fcc0
	movt	$4, $f18, $fcc0
	.loc	1 22 25
	bne	$8, $7, .trax_main.3
	move	$13, $8
.trax_main.6:
	.loc	1 24 5
	PRINT	$26
	movn	$f13, $5, $4
	.loc	1 27 25
	LOADIMM	$f10, 0
	.loc	1 25 5
	PRINT	$f13
	addiu	$f17, $sp, 0
	move	$f15, $f17
.trax_main.7:
	addiu	$f10, $f10, 1
	.loc	1 28 9
	sw	$zero, 0($f15)
	.loc	1 27 25
	slti	$8, $f10, 8
	bnez	$8, .trax_main.7
	addiu	$f15, $f15, 4
.trax_main.9:
	.loc	1 29 25
	blez	$7, .trax_main.15.d
	LOAD	$8, $zero, 4
.trax_main.10:
	LOADIMM	$8, 0
.trax_main.12:
	.loc	1 30 14
	LOAD	$9, $8, 200
	addiu	$8, $8, 1
	andi	$9, $9, 7
	sll	$9, $9, 2
	.loc	1 30 9
	addu	$9, $f17, $9
	lw	$10, 0($9)
	addiu	$10, $10, 1
	.loc	1 29 25
	bne	$8, $7, .trax_main.12
	.loc	1 30 9
	sw	$10, 0($9)
.trax_main.15:
	LOAD	$8, $zero, 4
.trax_main.15.d:
	andi	$8, $8, 7
	sll	$8, $8, 2
	.loc	1 31 17
	addu	$8, $f17, $8
	lw	$8, 0($8)
	.loc	1 31 5
	PRINT	$8
	jr	$ra
	addiu	$sp, $sp, 32
.TRaX_INIT:
