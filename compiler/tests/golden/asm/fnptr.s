	.file	1 "tests/golden/asm/fnptr.c"
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -24
	sw	$ra, 16($sp)
	.loc	1 13 14
	MOV	$3, 1
	andi	$16, $3, 1
	.loc	1 14 15
	LOADIMM	$3, table
	sll	$5, $16, 2
	addu	$4, $3, $5
	LOADIMM	$f12, 1073741824
	lw	$4, 0($4)
	jr	$4
	LOADIMM	$ra, .trax_main.r0
.trax_main.r0:
	move	$17, $f0
	.loc	1 15 19
	bnez	$16, .trax_main.3
	.loc	1 15 24
	LOADIMM	$26, lambert
.trax_main.2:
	.loc	1 15 34
	LOADIMM	$26, mirror
.trax_main.3:
	.loc	1 16 21
	LOADIMM	$f12, 1077936128
	jr	$26
	LOADIMM	$ra, .trax_main.r1
.trax_main.r1:
	move	$f11, $17
	.loc	1 16 17
	add_s	$6, $f11, $f0
	.loc	1 16 5
	PRINT	$6
	lw	$ra, 16($sp)
	jr	$ra
	addiu	$sp, $sp, 24
lambert:
.lambert.0:
	.loc	1 7 40
	LOADIMM	$11, 1056964608
	jr	$ra
	mul_s	$f0, $11, $f12
mirror:
.mirror.0:
	.loc	1 8 39
	jr	$ra
	neg_s	$f0, $f12
table:
	.4byte	lambert
	.4byte	mirror
.TRaX_INIT:
