# Tests of sim/accuracy/.
