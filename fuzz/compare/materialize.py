#!/usr/bin/env python3
"""Writes every reader corpus input (fuzz/corpus, fuzz/regressions, build/fuzz/corpus)
as a file with its extension, framed as the binary harnesses frame it
(fuzz/reader_inputs.h), under ./files/<harness>/, for dump_meshes."""
import os, sys, struct
root=os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ext={'read_off':'off','read_obj':'obj','read_ply_ascii':'ply','read_ply_binary':'ply','read_stl_ascii':'stl','read_stl_binary':'stl'}
def frame(h, b):
    if h=='read_ply_binary':
        big = len(b)>0 and (b[0]&1)
        return (b"ply\nformat binary_big_endian 1.0\n" if big else b"ply\nformat binary_little_endian 1.0\n") + b[1:]
    if h=='read_stl_binary':
        head = b"binary STL from fuzz/reader_inputs.h"; head += b"\0"*(80-len(head))
        rec = b[1:]
        if len(b)>0 and (b[0]&1) and len(rec)>=4:
            cnt = rec[:4]; rec = rec[4:]
        else:
            cnt = struct.pack('<I', len(rec)//50)
        return head+cnt+rec
    return b
n=0
for h,e in ext.items():
    for src in [f'{root}/fuzz/corpus/{h}', f'{root}/fuzz/regressions/{h}', f'{root}/build/fuzz/corpus/{h}', f'{root}/build/fuzz/run/{h}']:
        if not os.path.isdir(src): continue
        os.makedirs(f'files/{h}', exist_ok=True)
        for f in sorted(os.listdir(src)):
            try:
                b=open(os.path.join(src,f),'rb').read()
            except FileNotFoundError:  # a running fuzzer replaced it
                continue
            open(f'files/{h}/{os.path.basename(src)}_{f}.{e}','wb').write(frame(h,b)); n+=1
print(n)
