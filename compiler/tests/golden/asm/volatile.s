	.file	1 "tests/golden/asm/volatile.c"
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -8
	.loc	1 9 22
	LOADIMM	$2, 1
	.loc	1 11 5
	LOADIMM	$3, 2
	.loc	1 9 22
	sw	$2, 0($sp)
	.loc	1 11 5
	sw	$3, 0($sp)
	.loc	1 13 13
	lw	$24, 0($sp)
	.loc	1 15 13
	addiu	$5, $24, 2
	.loc	1 14 13
	lw	$27, 0($sp)
	.loc	1 15 5
	sw	$5, ticks($zero)
	.loc	1 17 25
	LOADIMM	$25, 0
	.loc	1 16 5
	sw	$27, ticks($zero)
.trax_main.1:
	.loc	1 18 9
	lw	$f1, ticks($zero)
	addiu	$f1, $f1, 1
	addiu	$25, $25, 1
	.loc	1 17 25
	slti	$f3, $25, 3
	bnez	$f3, .trax_main.1
	.loc	1 18 9
	sw	$f1, ticks($zero)
.trax_main.3:
	.loc	1 19 17
	addu	$f2, $24, $27
	addiu	$f2, $f2, 2
	.loc	1 19 5
	PRINT	$f2
	jr	$ra
	addiu	$sp, $sp, 8
ticks:
	.space	4
.TRaX_INIT:
