	.file	1 "tests/golden/asm/calls.c"
	#@inline	1 mix 1 17 17 0
	#@inline	2 both 1 18 21 0
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -24
	sw	$ra, 16($sp)
	.loc	1 15 13
	LOAD	$18, $zero, 5
	.loc	1 10 77	#@in 1
	LOADIMM	$16, 1082130432
	.loc	1 10 96	#@in 1
	LOADIMM	$17, 1077936128
	.loc	1 10 77	#@in 1
	LOADIMM	$19, 1073741824
	LOADIMM	$20, 1065353216
	.loc	1 16 17
	jal	fact
	move	$4, $18
	.loc	1 10 81	#@in 1
	cvt_s_w	$f4, $18
	.loc	1 10 77	#@in 1
	mul_s	$f2, $20, $f4
	.loc	1 17 42
	addiu	$f3, $18, 1
	.loc	1 10 100	#@in 1
	cvt_s_w	$f3, $f3
	.loc	1 10 77	#@in 1
	add_s	$f0, $f2, $19
	.loc	1 10 96	#@in 1
	mul_s	$f2, $17, $f3
	.loc	1 16 5
	PRINT	$2
	.loc	1 10 77	#@in 1
	sub_s	$f1, $f0, $f2
	add_s	$f1, $f1, $16
	.loc	1 17 5
	PRINT	$f1
	.loc	1 11 62	#@in 2
	jal	fact
	move	$4, $18
	move	$16, $2
	.loc	1 11 77	#@in 2
	jal	fact
	addiu	$4, $18, -1
	move	$f0, $2
	move	$2, $16
	.loc	1 11 55	#@in 2
	cvt_s_w	$f2, $2
	.loc	1 19 5
	PRINT	$f2
	move	$2, $f0
	.loc	1 20 5
	PRINT	$2
	lw	$ra, 16($sp)
	jr	$ra
	addiu	$sp, $sp, 24
fact:
.fact.0:
	addiu	$sp, $sp, -24
	sw	$ra, 16($sp)
	sw	$16, 20($sp)
	.loc	1 9 33
	slti	$15, $4, 2
	move	$16, $4
	bnez	$15, .fact.3
	LOADIMM	$2, 1
.fact.2:
	move	$3, $16
	.loc	1 9 50
	jal	fact
	addiu	$4, $3, -1
	move	$4, $16
	.loc	1 9 46
	mul	$2, $4, $2
.fact.3:
	.loc	1 9 33
	lw	$ra, 16($sp)
	lw	$16, 20($sp)
	jr	$ra
	addiu	$sp, $sp, 24
.TRaX_INIT:
