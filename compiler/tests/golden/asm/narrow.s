	.file	1 "tests/golden/asm/narrow.c"
	#@inline	1 length 1 28 17 0
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -8
	.loc	1 24 20
	LOADIMM	$f5, 114
	LOADIMM	$f8, 116
	LOADIMM	$f6, 120
	LOADIMM	$f7, 97
	sb	$f8, 0($sp)
	sb	$f5, 1($sp)
	addiu	$f5, $sp, 0
	sb	$zero, 5($sp)
	sb	$zero, 6($sp)
	sb	$zero, 7($sp)
	sb	$f7, 2($sp)
	sb	$f6, 3($sp)
	sb	$zero, 4($sp)
	.loc	1 26 39
	lb	$f7, 1($sp)
	.loc	1 26 49
	MOV	$f9, 1
	.loc	1 17 12	#@in 1
	lb	$f17, 0($sp)
	bnez	$f17, .trax_main.3
	LOADIMM	$f0, 0
.trax_main.2:
	j	.trax_main.6
	LOADIMM	$f0, 0
.trax_main.3:
	addu	$f19, $f5, $f0
	lb	$f19, 1($f19)
	bnez	$f19, .trax_main.3
	addiu	$f0, $f0, 1
.trax_main.6:
	.loc	1 26 39
	addu	$8, $f7, $f9
	.loc	1 26 23
	andi	$8, $8, 255
	.loc	1 27 5
	LOADIMM	$9, 45875200
	sll	$8, $8, 16
	addu	$8, $8, $9
	sra_m	$8, $8, 16
	LOADIMM	$9, 1065353216
	addu	$8, $f0, $8
	addu	$8, $8, $9
	.loc	1 28 17
	addiu	$8, $8, -3
	.loc	1 28 5
	PRINT	$8
	jr	$ra
	addiu	$sp, $sp, 8
.TRaX_INIT:
