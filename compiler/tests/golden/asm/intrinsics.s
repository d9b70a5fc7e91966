	.file	1 "tests/golden/asm/intrinsics.c"
	.file	2 "../runtime/trax.h"
main:
trax_main:
.trax_main.0:
	.loc	1 10 28
	ATOMIC_INC	$9, $zero
	.loc	2 88 55
	LOAD	$24, $zero, 7
	.loc	1 10 36
	slti	$f6, $9, 16
	beqz	$f6, .trax_main.6
	LOADIMM	$f3, 3
.trax_main.3:
	.loc	1 11 16
	RAND	$f7
	mul	$f4, $9, $f3
	.loc	1 11 38
	addu	$f8, $24, $f4
	.loc	1 12 27
	MOV	$f9, 1
	.loc	1 12 43
	MOV	$f10, 2
	addiu	$f5, $f4, 2
	.loc	1 11 41
	STORE	$f8, $f7, 1
	.loc	1 12 43
	addu	$f9, $f9, $f10
	.loc	1 12 59
	addu	$f10, $24, $f5
	STORE	$f10, $f9, 0
	.loc	1 10 54
	ATOMIC_INC	$9, $zero
	.loc	1 10 36
	slti	$f10, $9, 16
	bnez	$f10, .trax_main.3
	nop
.trax_main.6:
	LOAD	$f12, $zero, 6
	.loc	1 16 29
	LOADIMM	$f10, 100
	.loc	1 17 13
	LOADIMM	$f8, 1
	.loc	1 14 29
	move	$at, $f12
	ATOMIC_INC	$f14, $f12
	.loc	1 15 17
	PRINT	$f14
	.loc	1 16 29
	div	$zero, $f10, $24
	mflo	$f14
	PRINT	$f14
	.loc	1 17 13
	INC_RESET	$f15, $f8
	BARRIER	$f8
	.loc	1 18 17
	CLOCK	$f15
	PRINT	$f15
	jr	$ra
	nop
.TRaX_INIT:
