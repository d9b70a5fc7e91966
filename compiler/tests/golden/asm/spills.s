	.file	1 "tests/golden/asm/spills.c"
main:
trax_main:
.trax_main.0:
	addiu	$sp, $sp, -160
	.loc	1 8 13
	LOAD	$8, $zero, 8
	.loc	1 10 25
	LOADIMM	$10, 0
	.loc	1 8 13
	addiu	$12, $sp, 0
.trax_main.1:
	.loc	1 11 16
	addu	$9, $8, $10
	LOAD	$11, $9, 0
	addiu	$10, $10, 1
	.loc	1 10 25
	slti	$13, $10, 40
	.loc	1 11 9
	sw	$11, 0($12)
	.loc	1 10 25
	bnez	$13, .trax_main.1
	addiu	$12, $12, 4
.trax_main.3:
	.loc	1 16 25
	LOADIMM	$12, 0
	.loc	1 12 16
	lw	$5, 0($sp)
	.loc	1 12 27
	lw	$f0, 4($sp)
	.loc	1 12 38
	lw	$f2, 8($sp)
	.loc	1 12 49
	lw	$f4, 12($sp)
	.loc	1 12 60
	lw	$f6, 16($sp)
	.loc	1 12 71
	lw	$f8, 20($sp)
	.loc	1 12 82
	lw	$f10, 24($sp)
	.loc	1 12 93
	lw	$f12, 28($sp)
	.loc	1 12 104
	lw	$f14, 32($sp)
	.loc	1 12 115
	lw	$f16, 36($sp)
	.loc	1 13 16
	lw	$f18, 40($sp)
	.loc	1 13 28
	lw	$6, 44($sp)
	.loc	1 13 40
	lw	$3, 48($sp)
	.loc	1 13 52
	lw	$27, 52($sp)
	.loc	1 13 64
	lw	$14, 56($sp)
	.loc	1 13 76
	lw	$13, 60($sp)
	.loc	1 13 88
	lw	$11, 64($sp)
	.loc	1 13 100
	lw	$10, 68($sp)
	.loc	1 13 112
	lw	$9, 72($sp)
	.loc	1 13 124
	lw	$8, 76($sp)
	.loc	1 14 16
	lw	$f13, 80($sp)
	.loc	1 14 28
	lw	$f15, 84($sp)
	.loc	1 14 40
	lw	$f1, 88($sp)
	.loc	1 14 52
	lw	$7, 92($sp)
	.loc	1 14 64
	lw	$4, 96($sp)
	.loc	1 14 76
	lw	$2, 100($sp)
	.loc	1 14 88
	lw	$25, 104($sp)
	.loc	1 14 100
	lw	$24, 108($sp)
	.loc	1 14 112
	lw	$26, 112($sp)
	.loc	1 14 124
	lw	$1, 116($sp)
	.loc	1 15 16
	lw	$16, 120($sp)
	.loc	1 15 28
	lw	$17, 124($sp)
	.loc	1 15 40
	lw	$f19, 128($sp)
	.loc	1 15 52
	lw	$f17, 132($sp)
	.loc	1 15 64
	lw	$f3, 136($sp)
	.loc	1 15 76
	lw	$f5, 140($sp)
	.loc	1 15 88
	lw	$f7, 144($sp)
	.loc	1 15 100
	lw	$f9, 148($sp)
	.loc	1 15 112
	lw	$f11, 152($sp)
	.loc	1 15 124
	lw	$15, 156($sp)
.trax_main.4:
	.loc	1 17 9
	add_s	$5, $5, $15
	addiu	$12, $12, 1
	.loc	1 17 19
	add_s	$f0, $f0, $5
	.loc	1 16 25
	slti	$f24, $12, 4
	.loc	1 17 29
	add_s	$f2, $f2, $f0
	.loc	1 17 39
	add_s	$f4, $f4, $f2
	.loc	1 17 49
	add_s	$f6, $f6, $f4
	.loc	1 17 59
	add_s	$f8, $f8, $f6
	.loc	1 17 69
	add_s	$f10, $f10, $f8
	.loc	1 17 79
	add_s	$f12, $f12, $f10
	.loc	1 17 89
	add_s	$f14, $f14, $f12
	.loc	1 17 99
	add_s	$f16, $f16, $f14
	.loc	1 18 9
	add_s	$f18, $f18, $f16
	.loc	1 18 19
	add_s	$6, $6, $f18
	.loc	1 18 29
	add_s	$3, $3, $6
	.loc	1 18 39
	add_s	$27, $27, $3
	.loc	1 18 49
	add_s	$14, $14, $27
	.loc	1 18 59
	add_s	$13, $13, $14
	.loc	1 18 69
	add_s	$11, $11, $13
	.loc	1 18 79
	add_s	$10, $10, $11
	.loc	1 18 89
	add_s	$9, $9, $10
	.loc	1 18 99
	add_s	$8, $8, $9
	.loc	1 19 9
	add_s	$f13, $f13, $8
	.loc	1 19 19
	add_s	$f15, $f15, $f13
	.loc	1 19 29
	add_s	$f1, $f1, $f15
	.loc	1 19 39
	add_s	$7, $7, $f1
	.loc	1 19 49
	add_s	$4, $4, $7
	.loc	1 19 59
	add_s	$2, $2, $4
	.loc	1 19 69
	add_s	$25, $25, $2
	.loc	1 19 79
	add_s	$24, $24, $25
	.loc	1 19 89
	add_s	$26, $26, $24
	.loc	1 19 99
	add_s	$1, $1, $26
	.loc	1 20 9
	add_s	$16, $16, $1
	.loc	1 20 19
	add_s	$17, $17, $16
	.loc	1 20 29
	add_s	$f19, $f19, $17
	.loc	1 20 39
	add_s	$f17, $f17, $f19
	.loc	1 20 49
	add_s	$f3, $f3, $f17
	.loc	1 20 59
	add_s	$f5, $f5, $f3
	.loc	1 20 69
	add_s	$f7, $f7, $f5
	.loc	1 20 79
	add_s	$f9, $f9, $f7
	.loc	1 20 89
	add_s	$f11, $f11, $f9
	.loc	1 16 25
	bnez	$f24, .trax_main.4
	.loc	1 20 99
	add_s	$15, $15, $f11
.trax_main.6:
	.loc	1 22 17
	add_s	$12, $5, $f0
	.loc	1 23 17
	add_s	$5, $f18, $6
	.loc	1 22 17
	add_s	$f18, $12, $f2
	.loc	1 24 17
	add_s	$12, $f13, $f15
	.loc	1 23 17
	add_s	$3, $5, $3
	.loc	1 25 17
	add_s	$5, $16, $17
	.loc	1 22 17
	add_s	$f13, $f18, $f4
	.loc	1 24 17
	add_s	$12, $12, $f1
	.loc	1 23 17
	add_s	$27, $3, $27
	.loc	1 25 17
	add_s	$f19, $5, $f19
	.loc	1 22 17
	add_s	$f13, $f13, $f6
	.loc	1 24 17
	add_s	$12, $12, $7
	.loc	1 23 17
	add_s	$3, $27, $14
	.loc	1 25 17
	add_s	$14, $f19, $f17
	.loc	1 22 17
	add_s	$f13, $f13, $f8
	.loc	1 24 17
	add_s	$12, $12, $4
	.loc	1 23 17
	add_s	$3, $3, $13
	.loc	1 25 17
	add_s	$13, $14, $f3
	.loc	1 22 17
	add_s	$f15, $f13, $f10
	.loc	1 24 17
	add_s	$12, $12, $2
	.loc	1 23 17
	add_s	$5, $3, $11
	.loc	1 25 17
	add_s	$13, $13, $f5
	.loc	1 22 17
	add_s	$f17, $f15, $f12
	.loc	1 24 17
	add_s	$11, $12, $25
	.loc	1 23 17
	add_s	$7, $5, $10
	.loc	1 25 17
	add_s	$12, $13, $f7
	.loc	1 22 17
	add_s	$f18, $f17, $f14
	.loc	1 24 17
	add_s	$10, $11, $24
	.loc	1 23 17
	add_s	$f1, $7, $9
	.loc	1 25 17
	add_s	$11, $12, $f9
	.loc	1 22 17
	add_s	$9, $f18, $f16
	.loc	1 24 17
	add_s	$12, $10, $26
	.loc	1 23 17
	add_s	$f4, $f1, $8
	.loc	1 25 17
	add_s	$8, $11, $f11
	.loc	1 22 5
	PRINT	$9
	.loc	1 24 17
	add_s	$24, $12, $1
	.loc	1 23 5
	PRINT	$f4
	.loc	1 25 17
	add_s	$8, $8, $15
	.loc	1 24 5
	PRINT	$24
	.loc	1 25 5
	PRINT	$8
	jr	$ra
	addiu	$sp, $sp, 160
.TRaX_INIT:
