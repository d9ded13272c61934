# Tests of sim/speed/.
