#include "application.h"

int main(int argc, char **argv)
{
    return motiondex::runApplication(argc, argv);
}
