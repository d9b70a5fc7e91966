	.file	1 "tests/golden/asm/compound.c"
	#@inline	1 v3_add 1 28 15 0
main:
trax_main:
.trax_main.0:
	LOADIMM	$4, 1073741824
	.loc	1 26 13
	MOV	$5, 1
	.loc	1 27 25
	blez	$5, .trax_main.2
	LOADIMM	$6, 1065353216
.trax_main.1:
	LOADIMM	$25, 0
	move	$1, $25
	move	$3, $25
	j	.trax_main.3
	move	$7, $25
.trax_main.2:
	LOADIMM	$25, 0
	move	$3, $25
	j	.trax_main.6
	move	$7, $25
.trax_main.3:
	.loc	1 28 42
	cvt_s_w	$f6, $1
	.loc	1 13 27	#@in 1
	add_s	$25, $25, $f6
	add_s	$3, $3, $6
	addiu	$1, $1, 1
	.loc	1 27 25
	bne	$1, $5, .trax_main.3
	add_s	$7, $7, $4
.trax_main.6:
	.loc	1 29 17
	add_s	$f6, $25, $3
	add_s	$f6, $f6, $7
	.loc	1 29 5
	PRINT	$f6
	jr	$ra
	nop
.TRaX_INIT:
