maniac-tape 1
-1
