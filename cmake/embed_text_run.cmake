# Script mode helper for rummage_embed_text: INPUT, OUTPUT, SYMBOL.
file(READ "${INPUT}" content)
set(delimiter "rummage_embed")
file(WRITE "${OUTPUT}" "// Generated from ${INPUT}; do not edit.\nextern const char* const ${SYMBOL};\nconst char* const ${SYMBOL} = R\"${delimiter}(${content})${delimiter}\";\n")
