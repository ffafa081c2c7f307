# Writes the bad scenes too large to commit into OUT_DIR (run as a test fixture):
#   deep_arrays.json   a contact's "point" holding 10^6 nested arrays
#   deep_objects.json  the scene's "name" holding 10^6 nested objects
#   long_number.json   a coordinate of 1,000,001 digits (one past polycone's limit)
#   cmake -DOUT_DIR=... -P make_generated.cmake
file(MAKE_DIRECTORY ${OUT_DIR})
set(n 1000000)
string(REPEAT "[" ${n} open)
string(REPEAT "]" ${n} close)
file(WRITE ${OUT_DIR}/deep_arrays.json
  "{\"polycone\": 1, \"space\": \"planar\", \"contacts\": [{\"point\": ${open}${close}, \"normal\": [0, 1]}]}\n")
string(REPEAT "{\"a\": " ${n} open)
string(REPEAT "}" ${n} close)
file(WRITE ${OUT_DIR}/deep_objects.json
  "{\"polycone\": 1, \"space\": \"planar\", \"name\": ${open}1${close}, \"contacts\": []}\n")
string(REPEAT "7" 1000001 digits)
file(WRITE ${OUT_DIR}/long_number.json
  "{\"polycone\": 1, \"space\": \"planar\", \"contacts\": [{\"point\": [${digits}, 0], \"normal\": [0, 1]}]}\n")
