	.file	1 "tests/golden/asm/calls.c"
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -24
	sw	$ra, 16($sp)
	.loc	1 15 19
	LOAD	$18, $zero, 5
	.loc	1 10 111
	LOADIMM	$16, 1082130432
	.loc	1 10 107
	LOADIMM	$17, 1077936128
	.loc	1 10 92
	LOADIMM	$19, 1073741824
	.loc	1 10 88
	LOADIMM	$20, 1065353216
	.loc	1 16 22
	jal	fact
	move	$4, $18
	.loc	1 10 88
	cvt_s_w	$f4, $18
	mul_s	$f2, $20, $f4
	.loc	1 17 46
	addiu	$f3, $18, 1
	.loc	1 10 107
	cvt_s_w	$f3, $f3
	.loc	1 10 92
	add_s	$f0, $f2, $19
	.loc	1 10 107
	mul_s	$f2, $17, $f3
	.loc	1 16 22
	PRINT	$2
	.loc	1 10 107
	sub_s	$f1, $f0, $f2
	.loc	1 10 111
	add_s	$f1, $f1, $16
	.loc	1 17 49
	PRINT	$f1
	.loc	1 11 67
	jal	fact
	move	$4, $18
	move	$16, $2
	.loc	1 11 86
	jal	fact
	addiu	$4, $18, -1
	move	$f0, $2
	move	$2, $16
	.loc	1 11 67
	cvt_s_w	$f2, $2
	.loc	1 19 17
	PRINT	$f2
	move	$2, $f0
	.loc	1 20 17
	PRINT	$2
	lw	$ra, 16($sp)
	jr	$ra
	addiu	$sp, $sp, 24
fact:
.fact.0:
	addiu	$sp, $sp, -24
	sw	$ra, 16($sp)
	sw	$16, 20($sp)
	.loc	1 9 38
	slti	$15, $4, 2
	move	$16, $4
	bnez	$15, .fact.3
	LOADIMM	$2, 1
.fact.2:
	move	$3, $16
	.loc	1 9 59
	jal	fact
	addiu	$4, $3, -1
	move	$4, $16
	mul	$2, $4, $2
.fact.3:
	lw	$ra, 16($sp)
	lw	$16, 20($sp)
	jr	$ra
	addiu	$sp, $sp, 24
.TRaX_INIT:
