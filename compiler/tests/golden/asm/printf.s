	.file	1 "tests/golden/asm/printf.c"
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -48
	sw	$ra, 40($sp)
	.loc	1 18 9
	LOADIMM	$16, 7
	LOADIMM	$17, 1056964608
	.loc	1 14 25
	LOADIMM	$18, 0
	.loc	1 16 9
	LOADIMM	$19, $.fmt1
.trax_main.1:
	.loc	1 15 19
	cvt_s_w	$f4, $18
	mul_s	$20, $f4, $17
	.loc	1 16 9
	sw	$19, 0($sp)
	.loc	1 16 52
	neg_s	$f5, $20
	.loc	1 16 9
	FTOD	$f3, $f4, $20
	FTOD	$f7, $f8, $f5
	sw	$18, 12($sp)
	sw	$f3, 16($sp)
	sw	$f4, 20($sp)
	sw	$18, 24($sp)
	sw	$f7, 32($sp)
	sw	$f8, 36($sp)
	PRINTF	$sp
	move	$4, $18
	.loc	1 17 9
	jal	leaf
	move	$5, $20
	.loc	1 18 33
	negu	$f6, $18
	.loc	1 18 9
	FTOD	$f9, $f10, $20
	FTOD	$f13, $f14, $20
	sw	$19, 0($sp)
	sw	$f6, 12($sp)
	sw	$f9, 16($sp)
	sw	$f10, 20($sp)
	sw	$16, 24($sp)
	sw	$f13, 32($sp)
	sw	$f14, 36($sp)
	addiu	$18, $18, 1
	PRINTF	$sp
	.loc	1 14 25
	slti	$f16, $18, 3
	bnez	$f16, .trax_main.1
	.loc	1 20 5
	LOADIMM	$f17, $.fmt2
.trax_main.3:
	sw	$f17, 0($sp)
	PRINTF	$sp
	lw	$ra, 40($sp)
	jr	$ra
	addiu	$sp, $sp, 48
leaf:
.leaf.0:
	addiu	$sp, $sp, -24
	.loc	1 9 5
	LOADIMM	$11, $.fmt0
	FTOD	$13, $14, $5
	sw	$11, 0($sp)
	sw	$4, 12($sp)
	sw	$13, 16($sp)
	sw	$14, 20($sp)
	PRINTF	$sp
	jr	$ra
	addiu	$sp, $sp, 24
$.fmt0:
	.asciz	"leaf %d: %.3f\n"
$.fmt1:
	.asciz	"%d %f %u %f\n"
$.fmt2:
	.asciz	"done\n"
.TRaX_INIT:
