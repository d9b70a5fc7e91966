	.file	1 "tests/golden/asm/o0.c"
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -24
	sw	$ra, 16($sp)
	.loc	1 10 25
	LOADIMM	$26, 4
	blez	$26, .trax_main.2
	nop
.trax_main.1:
	LOADIMM	$17, 0
	move	$16, $17
	j	.trax_main.3
	nop
.trax_main.2:
	LOADIMM	$17, 0
	j	.trax_main.7
	nop
.trax_main.3:
	move	$4, $16
	.loc	1 11 14
	jal	sq
	nop
	.loc	1 11 9
	addu	$17, $17, $2
.trax_main.4:
	.loc	1 10 28
	addiu	$16, $16, 1
	.loc	1 10 25
	slti	$5, $16, 4
	bnez	$5, .trax_main.3
	nop
.trax_main.7:
	.loc	1 12 5
	PRINT	$17
	lw	$ra, 16($sp)
	jr	$ra
	addiu	$sp, $sp, 24
sq:
.sq.0:
	.loc	1 5 31
	mul	$2, $4, $4
	jr	$ra
	nop
.TRaX_INIT:
