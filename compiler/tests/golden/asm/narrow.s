	.file	1 "tests/golden/asm/narrow.c"
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -16
	.loc	1 24 20
	LOADIMM	$f6, 114
	LOADIMM	$f9, 116
	LOADIMM	$f7, 120
	LOADIMM	$f8, 97
	sb	$f9, 0($sp)
	sb	$f6, 1($sp)
	addiu	$f6, $sp, 0
	sb	$zero, 5($sp)
	sb	$zero, 6($sp)
	sb	$zero, 7($sp)
	sb	$f8, 2($sp)
	sb	$f7, 3($sp)
	sb	$zero, 4($sp)
	.loc	1 26 39
	lb	$f7, 1($sp)
	.loc	1 26 60
	MOV	$f9, 1
	.loc	1 17 14
	lb	$f18, 0($sp)
	bnez	$f18, .trax_main.3
	LOADIMM	$f0, 0
.trax_main.2:
	j	.trax_main.6
	LOADIMM	$f0, 0
.trax_main.3:
	addu	$8, $f6, $f0
	lb	$8, 1($8)
	bnez	$8, .trax_main.3
	addiu	$f0, $f0, 1
.trax_main.6:
	.loc	1 26 60
	addu	$8, $f7, $f9
	andi	$9, $8, 255
	.loc	1 27 13
	LOADIMM	$8, 45875200
	sll	$10, $9, 16
	.loc	1 10 11
	LOADIMM	$9, 1065353216
	.loc	1 27 13
	addu	$8, $10, $8
	.loc	1 10 11
	sw	$9, 8($sp)
	.loc	1 27 13
	sra_m	$8, $8, 16
	.loc	1 11 12
	lw	$9, 8($sp)
	addu	$8, $f0, $8
	addu	$8, $8, $9
	.loc	1 28 62
	addiu	$8, $8, -3
	PRINT	$8
	jr	$ra
	addiu	$sp, $sp, 16
.TRaX_INIT:
