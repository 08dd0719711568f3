/* bcryptprimitives.dll for the wine test prefix only: Rust's std on Windows links ProcessPrng
 * (Windows 10+, bcryptprimitives.dll), which Debian's wine 8.0 lacks, so LoadLibrary of any Rust
 * DLL fails there with error 126. This stand-in answers from RtlGenRandom (advapi32's
 * SystemFunction036, which wine has). It is placed next to the test program, never in an FMU:
 * the FMU's DLL is tested exactly as shipped. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x10000000 ? 0x10000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk)) return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
